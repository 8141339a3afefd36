/**
 * @class   vtkHybridVolumeImageDisplay
 * @brief   Hands vtkHybridVolumeMapper's ray-cast image back to the render window.
 *
 * Draws a premultiplied RGBA float image over the renderer's viewport, one texel per pixel (a
 * texelFetch at the pixel centre: no resampling, no stretch) or, for a ray image of another
 * size (ImageSampleDistance), stretched with bilinear filtering, with (ONE, ONE_MINUS_SRC_ALPHA)
 * blending so that it composites over the opaque geometry already drawn. There is no depth test
 * and no depth write: the rays already stopped at that geometry's depth. The OpenGL state the
 * draw changes is restored afterwards.
 *
 * The class owns the image texture and the full-viewport quad with its shader; it does not cast
 * rays, read depth or report errors itself: Display returns the reason it could not draw, which
 * the mapper reports as its own error.
 *
 * Internal to HybridVolume::Rendering (not wrapped, not installed). Display assumes that the
 * window's context is current.
 *
 * @sa vtkHybridVolumeMapper vtkHybridVolumeSlicePass vtkOpenGLRayCastImageDisplayHelper
 */
#ifndef vtkHybridVolumeImageDisplay_h
#define vtkHybridVolumeImageDisplay_h

#include "vtkNew.h" // For vtkNew
#include "vtkObject.h"

#include <memory> // For std::unique_ptr
#include <string> // For the problem returned

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkHybridVolumeImageDisplay : public vtkObject
{
public:
  static vtkHybridVolumeImageDisplay* New();
  vtkTypeMacro(vtkHybridVolumeImageDisplay, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Draws `rgba` (width x height texels, 4 premultiplied floats each, bottom-up) over the current
   * viewport. Unscaled, the viewport must be width x height pixels and each pixel shows its texel;
   * scaled (a ray image coarser or finer than the viewport: ImageSampleDistance), the image is
   * stretched over the viewport with bilinear filtering. Each colour becomes
   * rgb * colorScale + colorBias * alpha (the final colour window / level; 1 and 0 leave it as
   * it is). Returns why it could not, or an empty string.
   */
  std::string Display(vtkOpenGLRenderWindow* window, int width, int height, const float* rgba,
    bool scaled = false, float colorScale = 1.0f, float colorBias = 0.0f);

  /// Frees the texture and the quad; the next Display makes them again.
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkHybridVolumeImageDisplay();
  ~vtkHybridVolumeImageDisplay() override;

private:
  vtkHybridVolumeImageDisplay(const vtkHybridVolumeImageDisplay&) = delete;
  void operator=(const vtkHybridVolumeImageDisplay&) = delete;

  vtkNew<vtkTextureObject> ImageTexture;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
};

#endif

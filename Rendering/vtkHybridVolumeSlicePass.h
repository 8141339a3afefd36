/**
 * @class   vtkHybridVolumeSlicePass
 * @brief   The scalar slices of vtkHybridVolumeMapper: pass 1 in SCALAR_SLICES mode, and the
 * preview.
 *
 * Object-aligned slices through the voxels of the stack most parallel to the view (Westermann and
 * Sevenich 2001, section 2), textured with the trilinearly interpolated scalars and classified
 * through a table of the transfer functions. Two uses:
 * - DrawHits: pass 1 in PassOneMode SCALAR_SLICES. Each fragment whose culling opacity is above
 *   the alpha-test threshold writes its eye depth (red) and its negated eye depth (green) for the
 *   caller's GL_MIN blending into the caller's framebuffer (section 3.1).
 * - RenderPreview: the interactive preview (section 4, Figure 6): the slices composited back to
 *   front with the property's colour and opacity, unshaded, into the window's framebuffer.
 *
 * The class owns the scalar texture, the transfer-function texture, their upload and an empty
 * vertex array for its attribute-less draws; the mapper decides when the voxels or the transfer
 * functions changed (ScalarsModified, SetTransferFunctions), which stack to draw and where the
 * hits go. It does not own the framebuffer of pass 1, cast rays or report errors itself: the
 * methods that can fail return the reason, which the mapper reports as its own error.
 *
 * Internal to HybridVolume::Rendering (not wrapped, not installed). Every method that takes a
 * render window assumes that its context is current.
 *
 * @sa vtkHybridVolumeMapper vtkHybridVolumeImageDisplay
 */
#ifndef vtkHybridVolumeSlicePass_h
#define vtkHybridVolumeSlicePass_h

#include "vtkNew.h" // For vtkNew
#include "vtkObject.h"

#include <string> // For the problems returned
#include <vector> // For the transfer-function table

class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkPiecewiseFunction;
class vtkRenderer;
class vtkTextureObject;
class vtkVolume;
class vtkVolumeProperty;
class vtkWindow;

namespace hv
{
class IndexKeptRegion;
}
namespace hvvtk
{
struct VolumeData;
}

class vtkHybridVolumeSlicePass : public vtkObject
{
public:
  static vtkHybridVolumeSlicePass* New();
  vtkTypeMacro(vtkHybridVolumeSlicePass, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Entries of the transfer-function table over the scalar range.
  static constexpr int TableSize = 1024;

  ///@{
  /**
   * View-independent sampling (paper section 2.1, Figure 2): the slices are spaced so that their
   * distance along the view direction is at most SampleBound voxels; off, one slice per voxel
   * plane. The mapper's ViewIndependentSampling and PassOneSampleBound. Default on, 0.5.
   */
  vtkSetMacro(ViewIndependentSampling, bool);
  vtkGetMacro(ViewIndependentSampling, bool);
  vtkSetMacro(SampleBound, double);
  vtkGetMacro(SampleBound, double);
  ///@}

  ///@{
  /// DrawHits discards fragments whose culling opacity is at or below this value. Default 0.
  vtkSetMacro(AlphaTestThreshold, double);
  vtkGetMacro(AlphaTestThreshold, double);
  ///@}

  /**
   * The kept region of cropping and clipping planes (index space), honoured by both draws: the
   * preview shows only kept fragments; DrawHits keeps a fragment where a kept point lies within
   * `hitMargin` index units of it (the slab a slice stands for), so that pass 1's bounds stay
   * conservative. The first 16 clipping planes are honoured; further ones are left out of the
   * slices (pass 1's bounds only get looser; the preview shows more than the ray cast image).
   */
  void SetKeptRegion(const hv::IndexKeptRegion& region, double hitMargin);

  /// The voxels changed: the scalar texture is made again before the next draw.
  void ScalarsModified() { this->ScalarsUploaded = false; }

  /**
   * Samples the transfer functions over the scalar range [low, high] into the table: row 0 the
   * property's colour and scalar opacity, row 1 `culling`'s opacity (opacities clamped to
   * [0, 1]). The table texture is made again before the next draw.
   */
  void SetTransferFunctions(
    vtkVolumeProperty* property, vtkPiecewiseFunction* culling, double low, double high);

  /**
   * Makes the scalar texture (where the voxels changed) and the table texture (where the transfer
   * functions changed). Returns why it could not, or an empty string.
   */
  std::string UploadTextures(vtkOpenGLRenderWindow* window, const hvvtk::VolumeData& voxels);

  /**
   * The distance between the slices along stack axis `axis`, in voxels, for the view direction
   * `viewIndex` (index space): 1, or less under view-independent sampling.
   */
  double GetSliceSpacing(int axis, const double viewIndex[3]) const;

  /**
   * Pass 1: draws the slices of stack `axis` into the bound framebuffer (the caller sets the
   * viewport and the GL_MIN blending). The textures must be uploaded. Returns why it could not
   * draw, or an empty string.
   */
  std::string DrawHits(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
    const hvvtk::VolumeData& voxels, int axis, const double viewIndex[3]);

  /**
   * The preview: uploads what changed and composites the slices of stack `axis` back to front
   * into the current framebuffer, behind the opaque geometry already drawn and writing no depth;
   * waits for OpenGL to finish. Returns why it could not, or an empty string.
   */
  std::string RenderPreview(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
    const hvvtk::VolumeData& voxels, int axis, const double viewIndex[3]);

  /// Frees the textures and the vertex array; the next draw makes them again.
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkHybridVolumeSlicePass();
  ~vtkHybridVolumeSlicePass() override;

  bool ViewIndependentSampling = true;
  double SampleBound = 0.5;
  double AlphaTestThreshold = 0.0;

private:
  vtkHybridVolumeSlicePass(const vtkHybridVolumeSlicePass&) = delete;
  void operator=(const vtkHybridVolumeSlicePass&) = delete;

  std::string DrawSlices(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
    const hvvtk::VolumeData& voxels, bool preview, int axis, const double viewIndex[3]);

  vtkNew<vtkTextureObject> ScalarTexture;   // the voxels, normalized
  vtkNew<vtkTextureObject> TransferTexture; // row 0: colour + opacity, row 1: culling opacity
  vtkNew<vtkOpenGLVertexArrayObject> SliceArray;
  bool ScalarsUploaded = false;
  bool TransferUploaded = false;
  std::vector<float> Table;                // TableSize x 2 RGBA
  float ScalarToTable[2] = { 0.0f, 1.0f }; // texture value -> table coordinate
  // The kept region's uniforms (vtkHybridVolumeKeptRegion.glsl).
  int ClippingPlaneCount = 0;
  float ClippingPlanes[16][4] = {};
  int Cropping = 0;
  float CroppingAxes[3][4] = {};
  float CroppingLow[3] = {};
  float CroppingHigh[3] = {};
  int CroppingFlags = 0;
  float HitMargin = 0.0f;
};

#endif

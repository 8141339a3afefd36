/**
 * @class   vtkHybridVolumePassOne
 * @brief   Pass 1 of vtkHybridVolumeMapper: first and last hit of visible material per pixel.
 *
 * Renders, through the render window's OpenGL context, into a framebuffer of its own with one
 * RG32F target: red keeps the nearest eye depth, green the farthest (negated), by GL_MIN blending
 * (the paper's section 3.1 in one pass). What is drawn is either the faces that bound the visible
 * bricks (DrawBrickFaces: proxy geometry, a few fragments per pixel) or, through a callback,
 * the paper's classified slices. The depths are read back as eye depths: +infinity (first) and
 * -infinity (last) where nothing was hit.
 *
 * Internal to HybridVolume (not wrapped).
 */
#ifndef vtkHybridVolumePassOne_h
#define vtkHybridVolumePassOne_h

#include "hvRenderingModule.h"
#include "vtkNew.h"
#include "vtkObject.h"

#include <glm/glm.hpp>

#include <functional>
#include <string>
#include <vector>

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkOpenGLVertexBufferObject;
class vtkTextureObject;
class vtkWindow;

class HVRENDERING_NO_EXPORT vtkHybridVolumePassOne : public vtkObject
{
public:
  static vtkHybridVolumePassOne* New();
  vtkTypeMacro(vtkHybridVolumePassOne, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The brick faces to draw: triangles of three index-space vertices (hv::visibleBrickFaces).
  /// Uploaded on the next DrawBrickFaces.
  void SetBrickFaces(std::vector<float> triangles);
  std::size_t GetNumberOfBrickFaceTriangles() const { return this->Faces.size() / 9; }

  /**
   * Renders pass 1 at width x height: binds the target, clears it to "no hit", sets GL_MIN
   * blending with depth test, culling and scissor off, calls draw() (which issues the geometry;
   * false: it failed), and reads the depths back into first and last. On failure returns false
   * with the reason in `error`. drawSeconds and readSeconds: the time of the drawing (finished
   * with glFinish) and of the read-back.
   */
  bool Render(vtkOpenGLRenderWindow* window, int width, int height,
    const std::function<bool()>& draw, std::vector<float>& first, std::vector<float>& last,
    double& drawSeconds, double& readSeconds, std::string& error);

  /// Draws the brick faces (call from Render's draw). eyeDepthPlane: eye depth of index point p
  /// is dot(plane, (p, 1)).
  bool DrawBrickFaces(vtkOpenGLRenderWindow* window, const glm::dmat4& indexToClip,
    const glm::dvec4& eyeDepthPlane, std::string& error);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkHybridVolumePassOne();
  ~vtkHybridVolumePassOne() override;

private:
  vtkHybridVolumePassOne(const vtkHybridVolumePassOne&) = delete;
  void operator=(const vtkHybridVolumePassOne&) = delete;

  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  vtkNew<vtkTextureObject> Target;
  vtkNew<vtkOpenGLVertexBufferObject> FaceBuffer;
  vtkNew<vtkOpenGLVertexArrayObject> FaceArray;
  std::vector<float> Faces;
  bool FacesUploaded = false;
};

#endif

// Private to HybridVolume::Rendering: the OpenGL helpers that vtkHybridVolumeMapper and its GL
// helper classes (vtkHybridVolumeSlicePass, vtkHybridVolumeImageDisplay) share. Every function
// assumes that the render window's context is current. Not wrapped, not installed.
#ifndef vtkHybridVolumeGL_h
#define vtkHybridVolumeGL_h

#include "vtkOpenGLState.h" // For the scoped state of PremultipliedBlending

#include <glm/glm.hpp>

class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;

namespace hvgl
{
/// Drops pending OpenGL errors, so that the next glGetError reports only what follows.
void clearGLErrors();

///@{
/**
 * (Re)creates `texture` in `window`'s context from `data` (width x height or width x height x
 * depth texels of `components` values of VTK type `vtkType`; a 2D texture with null `data` is
 * allocated, its texels undefined). `filter` (vtkTextureObject::Nearest or ::Linear) serves both
 * minification and magnification, and every axis clamps to its edge: the mapper's textures are
 * either sampled at texel centres inside the volume or read with texelFetch, so none repeats.
 * Returns false, with the texture released, where VTK or OpenGL could not make it (an OpenGL
 * error raised by the creation counts: llvmpipe reports GL_OUT_OF_MEMORY that way).
 */
bool createTexture2D(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int filter,
  int width, int height, int components, int vtkType, const void* data);
bool createTexture3D(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int filter,
  int width, int height, int depth, int components, int vtkType, const void* data);
///@}

/// Uploads a GLM matrix (column-major, as GLSL reads it) to a mat4 uniform.
void setMatrixUniform(vtkShaderProgram* program, const char* name, const glm::dmat4& m);

/// The eye-depth plane of the renderer's camera in voxel index space (vec4 uniform eyeDepthPlane).
void setEyeDepthUniform(
  vtkShaderProgram* program, vtkRenderer* ren, const glm::dmat4& indexToWorld);

/**
 * Premultiplied "over" blending (ONE, ONE_MINUS_SRC_ALPHA) with depth writes off, and the depth
 * test on (against opaque geometry) or off; the previous state comes back at the end of scope.
 */
struct PremultipliedBlending
{
  vtkOpenGLState::ScopedglBlendFuncSeparate BlendFunc;
  vtkOpenGLState::ScopedglDepthMask DepthMask;
  vtkOpenGLState::ScopedglDepthFunc DepthFunc;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglEnableDisable DepthTest;

  PremultipliedBlending(vtkOpenGLState* state, bool depthTest);
};
}

#endif

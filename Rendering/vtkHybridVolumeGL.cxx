#include "vtkHybridVolumeGL.h"

#include "vtkHybridVolumeScene.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

namespace hvgl
{
namespace
{
/// Context, filters and clamp-to-edge wrapping, the part of a texture's creation all share.
void setUpTexture(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int filter)
{
  texture->SetContext(window);
  // The format of an earlier creation would stay (vtkTextureObject keeps it): a float volume
  // after an unsigned char one would be stored in 8 bits, clamped to [0, 1].
  texture->ResetFormatAndType();
  texture->SetMinificationFilter(filter);
  texture->SetMagnificationFilter(filter);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  clearGLErrors();
}

/// Whether the creation that `created` reports succeeded; releases the texture where not.
bool checkCreated(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, bool created)
{
  if (created && glGetError() == GL_NO_ERROR)
  {
    return true;
  }
  texture->ReleaseGraphicsResources(window);
  return false;
}
}

//------------------------------------------------------------------------------
void clearGLErrors()
{
  while (glGetError() != GL_NO_ERROR)
  {
  }
}

//------------------------------------------------------------------------------
bool createTexture2D(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int filter,
  int width, int height, int components, int vtkType, const void* data)
{
  setUpTexture(texture, window, filter);
  const bool created = data
    ? texture->Create2DFromRaw(width, height, components, vtkType, const_cast<void*>(data))
    : texture->Allocate2D(width, height, components, vtkType);
  return checkCreated(texture, window, created);
}

//------------------------------------------------------------------------------
bool createTexture3D(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int filter,
  int width, int height, int depth, int components, int vtkType, const void* data)
{
  setUpTexture(texture, window, filter);
  const bool created =
    texture->Create3DFromRaw(width, height, depth, components, vtkType, const_cast<void*>(data));
  return checkCreated(texture, window, created);
}

//------------------------------------------------------------------------------
void setMatrixUniform(vtkShaderProgram* program, const char* name, const glm::dmat4& m)
{
  float values[16];
  for (int i = 0; i < 16; ++i)
  {
    values[i] = static_cast<float>(m[i / 4][i % 4]);
  }
  program->SetUniformMatrix4x4(name, values);
}

//------------------------------------------------------------------------------
void setEyeDepthUniform(vtkShaderProgram* program, vtkRenderer* ren, const glm::dmat4& indexToWorld)
{
  const glm::vec4 plane(hvvtk::eyeDepthPlane(ren) * indexToWorld);
  program->SetUniform4f("eyeDepthPlane", &plane.x);
}

//------------------------------------------------------------------------------
PremultipliedBlending::PremultipliedBlending(vtkOpenGLState* state, bool depthTest)
  : BlendFunc(state)
  , DepthMask(state)
  , DepthFunc(state)
  , Blend(state, GL_BLEND)
  , DepthTest(state, GL_DEPTH_TEST)
{
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDepthMask(GL_FALSE);
  if (depthTest)
  {
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LESS);
  }
  else
  {
    state->vtkglDisable(GL_DEPTH_TEST);
  }
}
}

#include "vtkHybridVolumePassOne.h"

#include "vtkHybridVolumeBrickFacesFS.h"
#include "vtkHybridVolumeBrickFacesVS.h"
#include "vtkHybridVolumeGL.h"
#include "vtkHybridVolumeScene.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <chrono>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkHybridVolumePassOne);

namespace
{
/// Nothing hit: the clear value of the target (GL_MIN blending keeps anything smaller).
constexpr float NoHit = 3.0e38f;
}

//------------------------------------------------------------------------------
vtkHybridVolumePassOne::vtkHybridVolumePassOne() = default;
vtkHybridVolumePassOne::~vtkHybridVolumePassOne() = default;

//------------------------------------------------------------------------------
void vtkHybridVolumePassOne::SetBrickFaces(std::vector<float> triangles)
{
  this->Faces = std::move(triangles);
  this->FacesUploaded = false;
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkHybridVolumePassOne::Render(vtkOpenGLRenderWindow* window, int width, int height,
  const std::function<bool()>& draw, std::vector<float>& first, std::vector<float>& last,
  double& drawSeconds, double& readSeconds, std::string& error)
{
  const hvvtk::Clock::time_point start = hvvtk::Clock::now();
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  this->Framebuffer->SetContext(window);
  this->Framebuffer->Bind();
  if (this->Target->GetWidth() != static_cast<unsigned int>(width) ||
    this->Target->GetHeight() != static_cast<unsigned int>(height) || !this->Target->GetHandle())
  {
    if (!hvgl::createTexture2D(
          this->Target, window, vtkTextureObject::Nearest, width, height, 2, VTK_FLOAT, nullptr))
    {
      state->PopFramebufferBindings();
      std::ostringstream s;
      s << "OpenGL could not allocate pass 1's " << width << " x " << height << " RG32F target ("
        << (8.0 * width * height / (1024.0 * 1024.0))
        << " MiB): render a smaller window, or tile it with vtkRenderLargeImage";
      error = s.str();
      return false;
    }
  }
  this->Framebuffer->AddColorAttachment(0, this->Target);
  this->Framebuffer->ActivateDrawBuffers(1);
  this->Framebuffer->ActivateReadBuffer(0);
  if (!this->Framebuffer->CheckFrameBufferStatus(GL_FRAMEBUFFER))
  {
    state->PopFramebufferBindings();
    std::ostringstream s;
    s << "the pass-1 framebuffer (" << width << " x " << height << ", RG32F) is incomplete";
    error = s.str();
    return false;
  }

  bool drawn = false;
  {
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglClearColor clearColor(state);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglEnableDisable cullFace(state, GL_CULL_FACE);
    state->vtkglViewport(0, 0, width, height);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_CULL_FACE);
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->vtkglClearColor(NoHit, NoHit, 0.0f, 0.0f);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFunc(GL_ONE, GL_ONE);
    state->vtkglBlendEquation(GL_MIN);
    drawn = draw();
    state->vtkglBlendEquation(GL_FUNC_ADD);
    glFinish(); // so that the drawing and the read-back are measured apart
  }
  drawSeconds = hvvtk::secondsSince(start);
  if (!drawn)
  {
    state->PopFramebufferBindings();
    error = "pass 1 could not draw";
    return false;
  }

  const hvvtk::Clock::time_point readStart = hvvtk::Clock::now();
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  first.resize(pixels);
  last.resize(pixels);
  // Each channel straight into its buffer (no interleaved copy of the target: 8 bytes a pixel
  // less at the frame's peak).
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, first.data());
  glReadPixels(0, 0, width, height, GL_GREEN, GL_FLOAT, last.data());
  state->PopFramebufferBindings();
  for (std::size_t p = 0; p < pixels; ++p)
  {
    const bool hit = first[p] < NoHit;
    first[p] = hit ? first[p] : std::numeric_limits<float>::infinity();
    last[p] = hit ? -last[p] : -std::numeric_limits<float>::infinity();
  }
  readSeconds = hvvtk::secondsSince(readStart);
  return true;
}

//------------------------------------------------------------------------------
bool vtkHybridVolumePassOne::DrawBrickFaces(vtkOpenGLRenderWindow* window,
  const glm::dmat4& indexToClip, const glm::dvec4& eyeDepthPlane, std::string& error)
{
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(
    vtkHybridVolumeBrickFacesVS, vtkHybridVolumeBrickFacesFS, "");
  if (!program)
  {
    error = "the pass-1 shaders did not compile";
    return false;
  }
  if (this->Faces.empty())
  {
    return true; // nothing visible: every pixel stays "no hit"
  }
  if (!this->FacesUploaded)
  {
    hvgl::clearGLErrors();
    if (!this->FaceBuffer->Upload(this->Faces, vtkOpenGLBufferObject::ArrayBuffer) ||
      glGetError() != GL_NO_ERROR)
    {
      std::ostringstream s;
      s << "OpenGL could not store the " << this->Faces.size() / 9 << " brick-face triangles ("
        << (4.0 * this->Faces.size() / (1024.0 * 1024.0)) << " MiB) of pass 1";
      error = s.str();
      return false;
    }
    this->FacesUploaded = true;
  }
  this->FaceArray->Bind();
  if (!this->FaceArray->AddAttributeArray(
        program, this->FaceBuffer, "indexPosition", 0, 3 * sizeof(float), VTK_FLOAT, 3, false))
  {
    this->FaceArray->Release();
    error = "the pass-1 vertex array could not be set up";
    return false;
  }
  hvgl::setMatrixUniform(program, "indexToClip", indexToClip);
  const glm::vec4 plane(eyeDepthPlane);
  program->SetUniform4f("eyeDepthPlane", &plane.x);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(this->Faces.size() / 3));
  this->FaceArray->Release();
  return true;
}

//------------------------------------------------------------------------------
void vtkHybridVolumePassOne::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Framebuffer->ReleaseGraphicsResources(window);
  this->Target->ReleaseGraphicsResources(window);
  this->FaceBuffer->ReleaseGraphicsResources();
  this->FaceArray->ReleaseGraphicsResources();
  this->FacesUploaded = false;
}

//------------------------------------------------------------------------------
void vtkHybridVolumePassOne::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BrickFaceTriangles: " << this->Faces.size() / 9 << "\n";
  os << indent << "Target: " << this->Target->GetWidth() << " x " << this->Target->GetHeight()
     << "\n";
}

#include "vtkHybridVolumeMapper.h"

#include "vtkHybridVolumeScene.h"

#include "hvCulling.h"
#include "hvRayCaster.h"
#include "hvTransferTable.h"
#include "hvVolume.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include "vtkHybridVolumeDisplayFS.h"
#include "vtkHybridVolumePassOneFS.h"
#include "vtkHybridVolumePassOneVS.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkHybridVolumeMapper);

namespace
{
/// Entries of the pass-2 classification table over the scalar range.
constexpr int TransferTableSize = 4096;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Everything a frame's image depends on, to recognise a frame that would repeat the last one.
struct FrameKey
{
  vtkMTimeType mapperTime = 0;
  vtkMTimeType volumeTime = 0;
  vtkMTimeType tableTime = 0;
  glm::dmat4 indexToWorld{ 0.0 };
  glm::dmat4 worldToNdc{ 0.0 };
  int width = 0;
  int height = 0;
  hv::ShadingParameters shading;
  std::vector<float> sceneDepth;

  bool operator==(const FrameKey& o) const
  {
    return this->mapperTime == o.mapperTime && this->volumeTime == o.volumeTime &&
      this->tableTime == o.tableTime && this->indexToWorld == o.indexToWorld &&
      this->worldToNdc == o.worldToNdc && this->width == o.width && this->height == o.height &&
      this->shading.enabled == o.shading.enabled && this->shading.ambient == o.shading.ambient &&
      this->shading.diffuse == o.shading.diffuse && this->shading.specular == o.shading.specular &&
      this->shading.specularPower == o.shading.specularPower && this->sceneDepth == o.sceneDepth;
  }
};
}

struct vtkHybridVolumeMapper::vtkInternals
{
  // Voxel storage: a view of the input's scalars, rebuilt when the input changes.
  vtkSmartPointer<vtkDataArray> Scalars;
  vtkMTimeType VolumeBuildTime = 0;
  hvvtk::VolumeData Data;

  // Brick ranges (transfer-function independent), rebuilt with the volume or the slice distance.
  hv::BrickRanges Bricks;
  vtkMTimeType BricksBuildTime = 0;
  bool BricksUploaded = false;

  // Classification, rebuilt when the property or the sample distance change.
  hv::TransferTable Table;
  std::vector<double> IsoValues; // iso-surface mode: the property's iso values
  std::vector<glm::vec3> IsoColors;
  std::vector<float> RangeOpacity;
  vtkMTimeType TableBuildTime = 0;
  double TableSampleDistance = -1.0;
  bool RangeOpacityUploaded = false;

  // OpenGL objects.
  vtkNew<vtkTextureObject> BrickTexture;
  vtkNew<vtkTextureObject> RangeOpacityTexture;
  vtkNew<vtkTextureObject> HitTexture;
  vtkNew<vtkTextureObject> ImageTexture;
  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  vtkNew<vtkOpenGLVertexArrayObject> SliceArray;
  std::unique_ptr<vtkOpenGLQuadHelper> DisplayQuad;

  // The last frame's inputs, to reuse its image when a frame would repeat it.
  FrameKey LastKey;
  bool LastImageValid = false;

  // Per-frame buffers.
  std::vector<float> SceneDepth;
  std::vector<float> HitDepths;
  std::vector<float> FirstHit;
  std::vector<float> LastHit;
  std::vector<float> Image;

  void ReleaseGraphicsResources(vtkWindow* window)
  {
    this->BrickTexture->ReleaseGraphicsResources(window);
    this->RangeOpacityTexture->ReleaseGraphicsResources(window);
    this->HitTexture->ReleaseGraphicsResources(window);
    this->ImageTexture->ReleaseGraphicsResources(window);
    this->Framebuffer->ReleaseGraphicsResources(window);
    this->SliceArray->ReleaseGraphicsResources();
    this->DisplayQuad.reset();
    this->BricksUploaded = false;
    this->RangeOpacityUploaded = false;
  }
};

//------------------------------------------------------------------------------
vtkHybridVolumeMapper::vtkHybridVolumeMapper()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkHybridVolumeMapper::~vtkHybridVolumeMapper()
{
  this->SetCullingFunction(nullptr);
}

//------------------------------------------------------------------------------
vtkCxxSetObjectMacro(vtkHybridVolumeMapper, CullingFunction, vtkPiecewiseFunction);

//------------------------------------------------------------------------------
double vtkHybridVolumeMapper::GetLastSamplesPerRay()
{
  return this->LastRaysCast > 0
    ? static_cast<double>(this->LastSamples) / static_cast<double>(this->LastRaysCast)
    : 0.0;
}

//------------------------------------------------------------------------------
double vtkHybridVolumeMapper::GetLastOracleSamplesPerRay()
{
  return this->LastRaysCast > 0
    ? static_cast<double>(this->LastOracleSamples) / static_cast<double>(this->LastRaysCast)
    : 0.0;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
namespace
{
/// Why `window` cannot run pass 1, or an empty string.
std::string findContextProblem(vtkRenderWindow* window)
{
  auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!glWindow)
  {
    return window ? std::string("the render window is a ") + window->GetClassName() +
        ", not a vtkOpenGLRenderWindow"
                  : std::string("the renderer has no render window");
  }
  int major = 0;
  int minor = 0;
  glWindow->GetOpenGLVersion(major, minor);
  if (major < 3 || (major == 3 && minor < 2))
  {
    std::ostringstream s;
    s << "the render window's OpenGL context is version " << major << "." << minor
      << ": OpenGL 3.2 or later is needed";
    return s.str();
  }
  return std::string();
}
}

//------------------------------------------------------------------------------
namespace
{
/// Warns (once per configuration) when the renderer's lights are not the single white headlight
/// that pass 2 shades with.
bool lightsAreOneHeadlight(vtkRenderer* ren)
{
  vtkLightCollection* lights = ren->GetLights();
  int switchedOn = 0;
  bool headlight = false;
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    ++switchedOn;
    const double* color = light->GetDiffuseColor();
    headlight = light->LightTypeIsHeadlight() && light->GetIntensity() == 1.0 && color[0] == 1.0 &&
      color[1] == 1.0 && color[2] == 1.0;
  }
  return switchedOn == 1 && headlight;
}
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::UpdateVolume(vtkImageData* image, vtkDataArray* scalars)
{
  vtkInternals& in = *this->Internals;
  const vtkMTimeType inputTime = std::max(image->GetMTime(), scalars->GetMTime());
  if (in.Scalars != scalars || inputTime > in.VolumeBuildTime)
  {
    in.Scalars = scalars;
    in.Data = hvvtk::describeVolume(image, scalars);
    in.VolumeBuildTime = inputTime;
    in.BricksBuildTime = 0;
    in.TableBuildTime = 0;
  }
  if (in.BricksBuildTime == 0 || in.Bricks.brickSize != this->SliceDistance)
  {
    in.Bricks = hv::computeBrickRanges(in.Data.view, this->SliceDistance,
      hv::ValueBins(in.Data.scalarRange[0], in.Data.scalarRange[1]), this->NumberOfThreads);
    in.BricksBuildTime = in.VolumeBuildTime;
    in.BricksUploaded = false;
  }
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::UpdateTables(vtkVolumeProperty* property, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  // Default step: half the smallest voxel edge in world space (volume matrix included).
  const double step = this->SampleDistance > 0.0
    ? this->SampleDistance
    : hvvtk::halfSmallestSpacing(hvvtk::indexToWorld(vol, in.Data));
  this->LastSampleDistance = step;

  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  const bool isoSurface = this->BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  vtkContourValues* isoValues = property->GetIsoSurfaceValues();
  vtkPiecewiseFunction* culling = this->CullingFunction ? this->CullingFunction : opacity;
  const vtkMTimeType tableTime = std::max({ property->GetMTime(), hvvtk::colorTime(property),
    opacity->GetMTime(), culling->GetMTime(), isoValues->GetMTime(), this->GetMTime() });
  if (tableTime <= in.TableBuildTime && step == in.TableSampleDistance)
  {
    return;
  }
  const double low = in.Data.scalarRange[0];
  const double high = in.Data.scalarRange[1];
  std::vector<double> rgb(3 * TransferTableSize);
  std::vector<double> alpha(TransferTableSize);
  hvvtk::sampleColor(property, low, high, TransferTableSize, rgb.data());
  opacity->GetTable(low, high, TransferTableSize, alpha.data());
  const std::vector<float> rgbFloat(rgb.begin(), rgb.end());
  const std::vector<float> alphaFloat(alpha.begin(), alpha.end());
  in.Table.build(rgbFloat.data(), alphaFloat.data(), TransferTableSize, low, high, step,
    property->GetScalarOpacityUnitDistance(0));

  // Largest opacity of each value bin of the culling function (the property's scalar opacity
  // unless one is set): the function's values at the bin's ends and at the nodes
  // inside it (each segment of a vtkPiecewiseFunction is monotonic, midpoints and sharpness
  // included), so that pass 1 culls only material that is truly transparent. In iso-surface mode
  // a bin is visible (1) where it holds an iso value, so that pass 1 keeps every cell a surface
  // can cross.
  const hv::ValueBins bins(low, high);
  std::vector<float> binMax(hv::ValueBins::Count, 0.0f);
  in.IsoValues.clear();
  in.IsoColors.clear();
  if (isoSurface)
  {
    for (int i = 0; i < isoValues->GetNumberOfContours(); ++i)
    {
      const double value = isoValues->GetValue(i);
      in.IsoValues.push_back(value);
      double rgbAtIso[3];
      hvvtk::colorAt(property, value, rgbAtIso);
      in.IsoColors.emplace_back(rgbAtIso[0], rgbAtIso[1], rgbAtIso[2]);
      if (value >= low && value <= high)
      {
        binMax[bins.bin(value)] = 1.0f;
      }
    }
  }
  else
  {
    std::vector<double> nodeX(culling->GetSize());
    std::vector<double> nodeY(culling->GetSize());
    for (int i = 0; i < culling->GetSize(); ++i)
    {
      double node[4];
      culling->GetNodeValue(i, node);
      nodeX[i] = node[0];
      nodeY[i] = node[1];
    }
    for (int b = 0; b < hv::ValueBins::Count; ++b)
    {
      const double a = bins.binLow(b);
      const double z = bins.binHigh(b);
      double largest = std::max(culling->GetValue(a), culling->GetValue(z));
      for (std::size_t i = 0; i < nodeX.size(); ++i)
      {
        if (nodeX[i] > a && nodeX[i] < z)
        {
          largest = std::max(largest, nodeY[i]);
        }
      }
      binMax[b] = static_cast<float>(largest);
    }
  }
  in.RangeOpacity = hv::rangeMaxOpacity(binMax);
  in.RangeOpacityUploaded = false;
  in.TableBuildTime = tableTime;
  in.TableSampleDistance = step;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::CheckLights(vtkRenderer* ren)
{
  const bool ok = lightsAreOneHeadlight(ren);
  if (!ok && !this->WarnedAboutLights)
  {
    vtkWarningMacro(<< "Shading uses one white headlight of intensity 1; the renderer's lights "
                       "differ and are not used.");
  }
  this->WarnedAboutLights = !ok;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::ReadSceneDepth(
  vtkOpenGLRenderWindow* renWin, int x, int y, int width, int height)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* state = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  // Read the framebuffer being drawn into (it may be a render pass's own) where it is single-
  // sampled; otherwise let the window resolve its multisampled buffer.
  GLint drawFramebuffer = 0;
  GLint sampleBuffers = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
  glGetIntegerv(GL_SAMPLE_BUFFERS, &sampleBuffers);
  while (glGetError() != GL_NO_ERROR)
  {
  }
  bool ok = false;
  if (sampleBuffers == 0)
  {
    state->PushReadFramebufferBinding();
    state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, drawFramebuffer);
    state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, in.SceneDepth.data());
    state->PopReadFramebufferBinding();
    ok = glGetError() == GL_NO_ERROR;
  }
  else
  {
    ok =
      renWin->GetZbufferData(x, y, x + width - 1, y + height - 1, in.SceneDepth.data()) == VTK_OK;
  }
  if (!ok)
  {
    std::fill(in.SceneDepth.begin(), in.SceneDepth.end(), 1.0f);
  }
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::RenderPassOne(
  vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, vtkVolume* vol, int width, int height)
{
  vtkInternals& in = *this->Internals;
  const Clock::time_point start = Clock::now();
  vtkOpenGLState* state = renWin->GetState();

  // The stack most parallel to the viewing direction, measured in index space.
  const glm::dmat4 indexToWorld = hvvtk::indexToWorld(vol, in.Data);
  vtkCamera* camera = ren->GetActiveCamera();
  glm::dvec3 view;
  if (camera->GetParallelProjection())
  {
    const double* dop = camera->GetDirectionOfProjection();
    view = glm::dvec3(dop[0], dop[1], dop[2]);
  }
  else
  {
    const glm::dvec3 centre(
      indexToWorld * glm::dvec4(0.5 * glm::dvec3(in.Data.view.dims - 1), 1.0));
    const double* position = camera->GetPosition();
    view = centre - glm::dvec3(position[0], position[1], position[2]);
  }
  const glm::dvec3 viewIndex = glm::inverse(glm::dmat3(indexToWorld)) * view;
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(viewIndex[a]) > std::abs(viewIndex[axis]))
    {
      axis = a;
    }
  }
  this->LastStackAxis = axis;

  // Textures: brick ranges (rebuilt with the data) and the range-opacity table (with the TF).
  if (!in.BricksUploaded)
  {
    in.BrickTexture->SetContext(renWin);
    in.BrickTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    in.BrickTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    in.BrickTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.BrickTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.BrickTexture->SetWrapR(vtkTextureObject::ClampToEdge);
    if (!in.BrickTexture->Create3DFromRaw(in.Bricks.bricks.x, in.Bricks.bricks.y,
          in.Bricks.bricks.z, 2, VTK_UNSIGNED_CHAR, in.Bricks.ranges.data()))
    {
      vtkErrorMacro(<< "Cannot render: could not create the " << in.Bricks.bricks.x << " x "
                    << in.Bricks.bricks.y << " x " << in.Bricks.bricks.z
                    << " brick-range texture of pass 1.");
      return false;
    }
    in.BricksUploaded = true;
  }
  if (!in.RangeOpacityUploaded)
  {
    in.RangeOpacityTexture->SetContext(renWin);
    in.RangeOpacityTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    in.RangeOpacityTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    in.RangeOpacityTexture->Create2DFromRaw(
      hv::ValueBins::Count, hv::ValueBins::Count, 1, VTK_FLOAT, in.RangeOpacity.data());
    in.RangeOpacityUploaded = true;
  }

  // A framebuffer of the mapper's own with one RG32F target: red the nearest, green one minus
  // the farthest depth of the slices that pass the alpha test (GL_MIN blending).
  state->PushFramebufferBindings();
  in.Framebuffer->SetContext(renWin);
  in.Framebuffer->Bind();
  if (in.HitTexture->GetWidth() != static_cast<unsigned int>(width) ||
    in.HitTexture->GetHeight() != static_cast<unsigned int>(height) || !in.HitTexture->GetHandle())
  {
    in.HitTexture->SetContext(renWin);
    in.HitTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    in.HitTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    in.HitTexture->Allocate2D(width, height, 2, VTK_FLOAT);
  }
  in.Framebuffer->AddColorAttachment(0, in.HitTexture);
  in.Framebuffer->ActivateDrawBuffers(1);
  in.Framebuffer->ActivateReadBuffer(0);
  if (!in.Framebuffer->CheckFrameBufferStatus(GL_FRAMEBUFFER))
  {
    state->PopFramebufferBindings();
    vtkErrorMacro(<< "Cannot render: the pass-1 framebuffer (" << width << " x " << height
                  << ", RG32F) is incomplete.");
    return false;
  }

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
    state->vtkglClearColor(2.0f, 2.0f, 0.0f, 0.0f);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFunc(GL_ONE, GL_ONE);
    state->vtkglBlendEquation(GL_MIN);

    vtkShaderProgram* program = renWin->GetShaderCache()->ReadyShaderProgram(
      vtkHybridVolumePassOneVS, vtkHybridVolumePassOneFS, "");
    if (!program)
    {
      state->vtkglBlendEquation(GL_FUNC_ADD);
      state->PopFramebufferBindings();
      vtkErrorMacro(<< "Cannot render: the pass-1 shaders did not compile.");
      return false;
    }
    const glm::mat4 indexToClip(hvvtk::worldToNdc(ren) * indexToWorld);
    const glm::vec3 dims(in.Data.view.dims);
    const float textureScale[3] = { 1.0f / (in.Bricks.brickSize * in.Bricks.bricks.x),
      1.0f / (in.Bricks.brickSize * in.Bricks.bricks.y),
      1.0f / (in.Bricks.brickSize * in.Bricks.bricks.z) };
    float matrix[16];
    for (int i = 0; i < 16; ++i)
    {
      matrix[i] = indexToClip[i / 4][i % 4];
    }
    in.BrickTexture->Activate();
    in.RangeOpacityTexture->Activate();
    program->SetUniformMatrix4x4("indexToClip", matrix);
    program->SetUniform3f("dims", &dims.x);
    program->SetUniformi("stackAxis", axis);
    program->SetUniformi("brickSize", in.Bricks.brickSize);
    program->SetUniform3f("textureScale", textureScale);
    program->SetUniformi("brickRanges", in.BrickTexture->GetTextureUnit());
    program->SetUniformi("rangeOpacity", in.RangeOpacityTexture->GetTextureUnit());
    program->SetUniformf("alphaTestThreshold", static_cast<float>(this->AlphaTestThreshold));
    in.SliceArray->Bind();
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, in.Bricks.bricks[axis]);
    in.SliceArray->Release();
    in.BrickTexture->Deactivate();
    in.RangeOpacityTexture->Deactivate();
    state->vtkglBlendEquation(GL_FUNC_ADD);
    glFinish(); // so that TexRnd and ZbOps are measured apart
  }
  this->LastPassOneTime = secondsSince(start);

  const Clock::time_point readStart = Clock::now();
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  in.HitDepths.resize(2 * pixels);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RG, GL_FLOAT, in.HitDepths.data());
  state->PopFramebufferBindings();
  in.FirstHit.resize(pixels);
  in.LastHit.resize(pixels);
  for (std::size_t p = 0; p < pixels; ++p)
  {
    in.FirstHit[p] = in.HitDepths[2 * p];
    in.LastHit[p] = 1.0f - in.HitDepths[2 * p + 1];
  }
  this->LastReadBackTime += secondsSince(readStart);
  return true;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::DisplayImage(vtkOpenGLRenderWindow* renWin, int width, int height)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* state = renWin->GetState();
  in.ImageTexture->SetContext(renWin);
  in.ImageTexture->SetMinificationFilter(vtkTextureObject::Nearest);
  in.ImageTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
  in.ImageTexture->Create2DFromRaw(width, height, 4, VTK_FLOAT, in.Image.data());
  if (!in.DisplayQuad)
  {
    in.DisplayQuad.reset(new vtkOpenGLQuadHelper(renWin, nullptr, vtkHybridVolumeDisplayFS, ""));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(in.DisplayQuad->Program);
  }
  if (!in.DisplayQuad->Program)
  {
    vtkErrorMacro(<< "Cannot display the ray-cast image: its shader did not compile.");
    return;
  }
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  in.ImageTexture->Activate();
  in.DisplayQuad->Program->SetUniformi("image", in.ImageTexture->GetTextureUnit());
  in.DisplayQuad->Render();
  in.ImageTexture->Deactivate();
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  const Clock::time_point frameStart = Clock::now();
  this->LastPassOneTime = this->LastReadBackTime = this->LastRayCastTime = 0.0;
  this->LastDisplayTime = this->LastTotalTime = 0.0;
  this->LastRaysCast = this->LastSamples = this->LastOracleSamples = 0;
  this->LastFrameReused = 0;

  vtkImageData* image = nullptr;
  vtkDataArray* scalars = nullptr;
  std::string problem = findContextProblem(ren ? ren->GetRenderWindow() : nullptr);
  if (problem.empty())
  {
    problem = hvvtk::findInputProblem(this, vol, true, image, scalars);
  }
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot render: " << problem << ".");
    return;
  }
  auto* renWin = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkVolumeProperty* property = vol->GetProperty();
  vtkInternals& in = *this->Internals;

  this->UpdateVolume(image, scalars);
  this->UpdateTables(property, vol);

  int width = 0;
  int height = 0;
  int originX = 0;
  int originY = 0;
  ren->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  if (width <= 0 || height <= 0)
  {
    return;
  }
  const std::size_t pixels = static_cast<std::size_t>(width) * height;

  hv::RayCastFrame frame;
  frame.volume = in.Data.view;
  frame.indexToWorld = hvvtk::indexToWorld(vol, in.Data);
  frame.worldToNdc = hvvtk::worldToNdc(ren);
  frame.width = width;
  frame.height = height;
  frame.table = &in.Table;
  frame.shading.enabled = property->GetShade(0) != 0;
  frame.shading.ambient = static_cast<float>(property->GetAmbient(0));
  frame.shading.diffuse = static_cast<float>(property->GetDiffuse(0));
  frame.shading.specular = static_cast<float>(property->GetSpecular(0));
  frame.shading.specularPower = static_cast<float>(property->GetSpecularPower(0));
  frame.sampleDistance = this->LastSampleDistance;
  frame.earlyTerminationOpacity = static_cast<float>(this->EarlyRayTerminationOpacity);
  frame.refinementThreshold = static_cast<float>(this->RefinementThreshold);
  frame.minimumGradient =
    static_cast<float>(1e-6 * (in.Data.scalarRange[1] - in.Data.scalarRange[0]));
  frame.threads = this->NumberOfThreads;
  frame.isoValues = in.IsoValues.data();
  frame.isoColors = in.IsoColors.data();
  frame.isoCount = static_cast<int>(in.IsoValues.size());
  if (frame.shading.enabled)
  {
    this->CheckLights(ren);
  }

  // Depth of the opaque geometry already in the window: rays end there.
  Clock::time_point start = Clock::now();
  in.SceneDepth.resize(pixels);
  this->ReadSceneDepth(renWin, originX, originY, width, height);
  frame.sceneDepth = in.SceneDepth.data();
  this->LastReadBackTime += secondsSince(start);

  FrameKey key;
  key.mapperTime = this->GetMTime();
  key.volumeTime = in.VolumeBuildTime;
  key.tableTime = in.TableBuildTime;
  key.indexToWorld = frame.indexToWorld;
  key.worldToNdc = frame.worldToNdc;
  key.width = width;
  key.height = height;
  key.shading = frame.shading;
  key.sceneDepth = in.SceneDepth;
  if (this->ReuseUnchangedFrames && in.LastImageValid && key == in.LastKey)
  {
    this->LastFrameReused = 1;
  }
  else
  {
    in.LastImageValid = false;
    if (this->UsePassOneBounds)
    {
      if (!this->RenderPassOne(renWin, ren, vol, width, height))
      {
        return;
      }
      frame.usePassOneBounds = true;
      frame.bounds.firstHitDepth = in.FirstHit.data();
      frame.bounds.lastHitDepth = in.LastHit.data();
      frame.bounds.halfSlabThickness = in.Bricks.halfSlabThickness();
      frame.bounds.stackAxis = this->LastStackAxis;
    }

    start = Clock::now();
    in.Image.resize(4 * pixels);
    const hv::RayCastStatistics stats = hv::castRays(frame, in.Image.data());
    this->LastRayCastTime = secondsSince(start);
    this->LastRaysCast = static_cast<vtkIdType>(stats.raysCast);
    this->LastSamples = static_cast<vtkIdType>(stats.samples);
    this->LastOracleSamples = static_cast<vtkIdType>(stats.oracleSamples);
    in.LastKey = std::move(key);
    in.LastImageValid = true;
  }

  start = Clock::now();
  this->DisplayImage(renWin, width, height);
  this->LastDisplayTime = secondsSince(start);
  this->LastTotalTime = secondsSince(frameStart);
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDistance: " << this->SampleDistance
     << (this->SampleDistance == 0.0 ? " (automatic)" : "") << "\n";
  os << indent << "SliceDistance: " << this->SliceDistance << " voxels\n";
  os << indent << "CullingFunction: " << this->CullingFunction
     << (this->CullingFunction ? "" : " (the property's scalar opacity)") << "\n";
  os << indent << "AlphaTestThreshold: " << this->AlphaTestThreshold << "\n";
  os << indent << "EarlyRayTerminationOpacity: " << this->EarlyRayTerminationOpacity << "\n";
  os << indent << "RefinementThreshold: " << this->RefinementThreshold << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads
     << (this->NumberOfThreads == 0 ? " (all)" : "") << "\n";
  os << indent << "UsePassOneBounds: " << (this->UsePassOneBounds ? "On" : "Off") << "\n";
  os << indent << "ReuseUnchangedFrames: " << (this->ReuseUnchangedFrames ? "On" : "Off") << "\n";
  os << indent << "LastFrameReused: " << (this->LastFrameReused ? "yes" : "no") << "\n";
  os << indent << "LastSampleDistance: " << this->LastSampleDistance << "\n";
  os << indent << "LastPassOneTime: " << this->LastPassOneTime << " s\n";
  os << indent << "LastReadBackTime: " << this->LastReadBackTime << " s\n";
  os << indent << "LastRayCastTime: " << this->LastRayCastTime << " s\n";
  os << indent << "LastDisplayTime: " << this->LastDisplayTime << " s\n";
  os << indent << "LastTotalTime: " << this->LastTotalTime << " s\n";
  os << indent << "LastRaysCast: " << this->LastRaysCast << "\n";
  os << indent << "LastSamples: " << this->LastSamples << "\n";
  os << indent << "LastSamplesPerRay: " << this->GetLastSamplesPerRay() << "\n";
  os << indent << "LastOracleSamples: " << this->LastOracleSamples << "\n";
}

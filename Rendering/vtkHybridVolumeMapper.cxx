#include "vtkHybridVolumeMapper.h"

#include "vtkHybridVolumePassOne.h"
#include "vtkHybridVolumeScene.h"

#include "hvCulling.h"
#include "hvRayCaster.h"
#include "hvTransferTable.h"
#include "hvVolume.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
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
#include "vtkHybridVolumePreviewFS.h"
#include "vtkHybridVolumeSliceHitsFS.h"
#include "vtkHybridVolumeSlicesVS.h"

#include "vtkWeakPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkHybridVolumeMapper);

namespace
{
/// Index units by which pass 1 grows each visible brick: a ray that grazes the visible region
/// within rasterization precision is still covered (the bounds only get looser).
constexpr double FaceMargin = 0.25;
/// Entries of the pass-2 classification table over the scalar range.
constexpr int TransferTableSize = 4096;
/// Entries of the transfer-function texture of the scalar slices (pass 1 SCALAR_SLICES, preview).
constexpr int SliceTableSize = 1024;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Premultiplied "over" blending (ONE, ONE_MINUS_SRC_ALPHA) with depth writes off, and the depth
/// test on (against opaque geometry) or off; the previous state comes back at the end of scope.
struct PremultipliedBlending
{
  vtkOpenGLState::ScopedglBlendFuncSeparate BlendFunc;
  vtkOpenGLState::ScopedglDepthMask DepthMask;
  vtkOpenGLState::ScopedglDepthFunc DepthFunc;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglEnableDisable DepthTest;

  PremultipliedBlending(vtkOpenGLState* state, bool depthTest)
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
};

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
  // The image is compared too: two images may share one scalars array (re-spaced copies).
  vtkWeakPointer<vtkImageData> Input;
  vtkSmartPointer<vtkDataArray> Scalars;
  vtkTimeStamp VolumeBuilt;
  vtkMTimeType VolumeBuildTime = 0;
  hvvtk::VolumeData Data;

  // The brick grid (transfer-function independent), rebuilt with the volume or the brick size;
  // the visibility of its bricks for pass 2 (exactly as the table classifies) and for pass 1
  // (the culling function, the alpha test or the iso values), rebuilt with either, in O(bricks).
  hv::BrickGrid Bricks;
  vtkTimeStamp BricksBuilt;
  vtkMTimeType BricksBuildTime = 0;
  std::vector<std::uint8_t> LeapVisible;    // per range of value bins (hv::rangeVisibility)
  std::vector<std::uint8_t> PassOneVisible; // per coarse brick
  vtkMTimeType VisibilityTableTime = 0;
  vtkMTimeType VisibilityBricksTime = 0;
  vtkNew<vtkHybridVolumePassOne> PassOne;

  // Classification, rebuilt when the property or the sample distance change.
  hv::TransferTable Table;
  std::vector<double> IsoValues; // iso-surface mode: the property's iso values
  std::vector<glm::vec3> IsoColors;
  std::vector<float> RangeOpacity;
  vtkMTimeType TableBuildTime = 0;
  double TableSampleDistance = -1.0;

  // OpenGL objects.
  vtkNew<vtkTextureObject> ImageTexture;
  vtkNew<vtkTextureObject> ScalarTexture;   // the voxels, normalized (scalar slices, preview)
  vtkNew<vtkTextureObject> TransferTexture; // row 0: colour + opacity, row 1: culling opacity
  bool ScalarsUploaded = false;
  bool TransferUploaded = false;
  std::vector<float> SliceTable;           // SliceTableSize x 2 RGBA
  float ScalarToTable[2] = { 0.0f, 1.0f }; // texture value -> table coordinate
  bool HitsValid = false;                  // FirstHit/LastHit hold the last pass 1
  double PassOneMargin = 0.5;              // index units before the first / after the last hit
  vtkNew<vtkOpenGLVertexArrayObject> SliceArray;
  std::unique_ptr<vtkOpenGLQuadHelper> DisplayQuad;

  // The last frame's inputs, to reuse its image when a frame would repeat it.
  FrameKey LastKey;
  bool LastImageValid = false;

  // Per-frame buffers.
  std::vector<float> SceneDepth;
  std::vector<float> FirstHit;
  std::vector<float> LastHit;
  std::vector<float> Image;

  void ReleaseGraphicsResources(vtkWindow* window)
  {
    this->PassOne->ReleaseGraphicsResources(window);
    this->ImageTexture->ReleaseGraphicsResources(window);
    this->ScalarTexture->ReleaseGraphicsResources(window);
    this->TransferTexture->ReleaseGraphicsResources(window);
    this->ScalarsUploaded = false;
    this->TransferUploaded = false;
    this->SliceArray->ReleaseGraphicsResources();
    this->DisplayQuad.reset();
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
/// Drops pending OpenGL errors, so that the next glGetError reports only what follows.
void clearGLErrors()
{
  while (glGetError() != GL_NO_ERROR)
  {
  }
}

/**
 * Whether pass 1's float geometry resolves the view to a fraction of a pixel: the clip
 * coordinates of the volume's corners, where all lie in front of the camera, are at most
 * 2^-8 pixel of float rounding (a float carries 24 bits). A camera near or inside the volume
 * (corners behind it) is clipped by OpenGL in homogeneous coordinates and is fine.
 */
bool passOneResolves(const glm::dmat4& indexToNdc, const glm::ivec3& dims, int pixels)
{
  double largest = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec4 p(corner & 1 ? dims.x - 1 : 0, corner & 2 ? dims.y - 1 : 0,
      corner & 4 ? dims.z - 1 : 0, 1.0);
    const glm::dvec4 clip = indexToNdc * p;
    if (!(clip.w > 0.0))
    {
      return true;
    }
    largest = std::max({ largest, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w) });
  }
  return largest * pixels < std::ldexp(1.0, 24 - 8);
}

/// Why a viewport of width x height pixels cannot be rendered, or an empty string.
std::string findViewportProblem(int width, int height)
{
  GLint maxTexture = 0;
  GLint maxViewport[2] = { 0, 0 };
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  const int limit = std::min<int>(maxTexture, std::min(maxViewport[0], maxViewport[1]));
  if (static_cast<double>(width) * height > vtkHybridVolumeMapper::MaximumViewportPixels)
  {
    std::ostringstream s;
    s << "the viewport is " << width << " x " << height << " pixels; the mapper renders at most "
      << vtkHybridVolumeMapper::MaximumViewportPixels << " (8192 x 8192) per frame, whose float "
      << "buffers take about 3 GiB: render a smaller window, or tile it with vtkRenderLargeImage";
    return s.str();
  }
  if (limit > 0 && (width > limit || height > limit))
  {
    std::ostringstream s;
    s << "the viewport is " << width << " x " << height << " pixels; this OpenGL renders at most "
      << limit << " x " << limit << " (GL_MAX_TEXTURE_SIZE, GL_MAX_VIEWPORT_DIMS): render a "
      << "smaller window, or tile it with vtkRenderLargeImage";
    return s.str();
  }
  return std::string();
}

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
  if (in.Input != image || in.Scalars != scalars || inputTime > in.VolumeBuildTime)
  {
    in.Input = image;
    in.Scalars = scalars;
    in.Data = hvvtk::describeVolume(image, scalars);
    in.ScalarsUploaded = false;
    in.VolumeBuilt.Modified();
    in.VolumeBuildTime = in.VolumeBuilt.GetMTime();
    in.BricksBuildTime = 0;
    in.TableBuildTime = 0;
    if (in.Data.nonFiniteCount > 0)
    {
      vtkWarningMacro(<< "The input's scalars '" << (scalars->GetName() ? scalars->GetName() : "")
                      << "' hold " << in.Data.nonFiniteCount << " non-finite values (NaN or "
                      << "infinite) of " << scalars->GetNumberOfTuples()
                      << ": they are rendered as empty space.");
    }
  }
  if (in.BricksBuildTime == 0 || in.Bricks.coarse.size != this->BrickSize)
  {
    // Fine bricks of two cells inside the coarse ones where the size allows.
    in.Bricks = hv::computeBrickGrid(in.Data.view,
      hv::ValueBins(in.Data.scalarRange[0], in.Data.scalarRange[1]), this->BrickSize,
      this->BrickSize % 2 == 0 ? 2 : this->BrickSize, this->NumberOfThreads);
    in.BricksBuilt.Modified();
    in.BricksBuildTime = in.BricksBuilt.GetMTime();
  }
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::UpdateBrickVisibility()
{
  vtkInternals& in = *this->Internals;
  if (in.VisibilityTableTime == in.TableBuildTime && in.VisibilityBricksTime == in.BricksBuildTime)
  {
    return;
  }
  // Pass 2 leaps over the bricks the table makes transparent; pass 1 bounds the rays by the
  // bricks the culling function keeps (the same bricks unless a culling function or an alpha
  // test asks for more to be culled), or by those that hold an iso value.
  in.LeapVisible = hv::rangeVisibility(in.Bricks.bins, in.Table);
  std::vector<std::uint8_t> passOneRanges;
  if (this->BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    passOneRanges = hv::rangeVisibility(in.Bricks.bins, in.IsoValues);
  }
  else if (this->CullingFunction || this->AlphaTestThreshold > 0.0)
  {
    passOneRanges =
      hv::rangeVisibility(in.RangeOpacity, static_cast<float>(this->AlphaTestThreshold));
  }
  in.PassOneVisible = hv::brickVisibility(
    in.Bricks.coarse, passOneRanges.empty() ? in.LeapVisible : passOneRanges);
  in.PassOne->SetBrickFaces(
    hv::visibleBrickFaces(in.Bricks.coarse, in.Bricks.dims, in.PassOneVisible, FaceMargin));
  in.VisibilityTableTime = in.TableBuildTime;
  in.VisibilityBricksTime = in.BricksBuildTime;
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::UpdateTables(vtkVolumeProperty* property, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  // Default step: half the smallest voxel edge in world space (volume matrix included).
  const glm::dmat4 indexToWorld = hvvtk::indexToWorld(vol, in.Data);
  const double requested =
    this->SampleDistance > 0.0 ? this->SampleDistance : hvvtk::halfSmallestSpacing(indexToWorld);
  // No ray through the volume is longer than its diagonal: a step of diagonal / maximum keeps
  // every ray within MaximumSamplesPerRay.
  const double diagonal =
    glm::length(glm::dmat3(indexToWorld) * glm::dvec3(in.Data.view.dims - 1));
  const double step = std::max(requested, diagonal / this->MaximumSamplesPerRay);
  if (step > requested && requested != this->WarnedSampleDistance)
  {
    vtkWarningMacro(<< "SampleDistance " << requested << " would take more than "
                    << this->MaximumSamplesPerRay << " samples along the volume's diagonal ("
                    << diagonal << "): using " << step
                    << " instead. Raise MaximumSamplesPerRay or the SampleDistance.");
    this->WarnedSampleDistance = requested;
  }
  this->LastSampleDistance = step;

  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  const bool isoSurface = this->BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  vtkContourValues* isoValues = property->GetIsoSurfaceValues();
  vtkPiecewiseFunction* culling = this->CullingFunction ? this->CullingFunction : opacity;
  const vtkMTimeType tableTime = std::max({ property->GetMTime(), hvvtk::colorTime(property),
    opacity->GetMTime(), culling->GetMTime(), isoValues->GetMTime(), this->GetMTime() });
  if (tableTime <= in.TableBuildTime && step == in.TableSampleDistance)
  {
    return false;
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
      binMax[b] = static_cast<float>(std::min(std::max(largest, 0.0), 1.0));
    }
  }
  in.RangeOpacity = hv::rangeMaxOpacity(binMax);

  // The scalar slices' table: colour and opacity of the property, and the culling opacity.
  std::vector<double> sliceRgb(3 * SliceTableSize);
  std::vector<double> sliceOpacity(SliceTableSize);
  std::vector<double> sliceCulling(SliceTableSize);
  hvvtk::sampleColor(property, low, high, SliceTableSize, sliceRgb.data());
  opacity->GetTable(low, high, SliceTableSize, sliceOpacity.data());
  culling->GetTable(low, high, SliceTableSize, sliceCulling.data());
  in.SliceTable.assign(8 * SliceTableSize, 0.0f);
  for (int i = 0; i < SliceTableSize; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      in.SliceTable[4 * i + c] = static_cast<float>(sliceRgb[3 * i + c]);
    }
    // Opacities clamp to [0, 1], as the optical model and the ray caster's table do.
    in.SliceTable[4 * i + 3] = static_cast<float>(std::min(std::max(sliceOpacity[i], 0.0), 1.0));
    in.SliceTable[4 * (SliceTableSize + i)] =
      static_cast<float>(std::min(std::max(sliceCulling[i], 0.0), 1.0));
  }
  in.TransferUploaded = false;
  const bool edited = in.TableBuildTime != 0;
  in.TableBuildTime = tableTime;
  in.TableSampleDistance = step;
  return edited;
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
  clearGLErrors();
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
namespace
{
/// The viewing direction in index space and the stack most parallel to it.
struct StackChoice
{
  int axis = 2;
  double view[3] = { 0.0, 0.0, 1.0 };
};

StackChoice chooseStack(vtkRenderer* ren, vtkVolume* vol, const hvvtk::VolumeData& data)
{
  const glm::dmat4 indexToWorld = hvvtk::indexToWorld(vol, data);
  vtkCamera* camera = ren->GetActiveCamera();
  glm::dvec3 view;
  if (camera->GetParallelProjection())
  {
    const double* dop = camera->GetDirectionOfProjection();
    view = glm::dvec3(dop[0], dop[1], dop[2]);
  }
  else
  {
    const glm::dvec3 centre(indexToWorld * glm::dvec4(0.5 * glm::dvec3(data.view.dims - 1), 1.0));
    const double* position = camera->GetPosition();
    view = centre - glm::dvec3(position[0], position[1], position[2]);
  }
  const glm::dvec3 viewIndex = glm::inverse(glm::dmat3(indexToWorld)) * view;
  StackChoice choice;
  choice.axis = 0;
  for (int a = 0; a < 3; ++a)
  {
    choice.view[a] = viewIndex[a];
    if (std::abs(viewIndex[a]) > std::abs(viewIndex[choice.axis]))
    {
      choice.axis = a;
    }
  }
  return choice;
}

/// Uploads a GLM matrix (column-major, as GLSL reads it) to a mat4 uniform.
void setMatrixUniform(vtkShaderProgram* program, const char* name, const glm::dmat4& m)
{
  float values[16];
  for (int i = 0; i < 16; ++i)
  {
    values[i] = static_cast<float>(m[i / 4][i % 4]);
  }
  program->SetUniformMatrix4x4(name, values);
}

/// The eye-depth plane of the renderer's camera in voxel index space (vec4 uniform).
void setEyeDepthUniform(vtkShaderProgram* program, vtkRenderer* ren, const glm::dmat4& indexToWorld)
{
  const glm::vec4 plane(hvvtk::eyeDepthPlane(ren) * indexToWorld);
  program->SetUniform4f("eyeDepthPlane", &plane.x);
}

}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::UploadScalarTextures(vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  const hv::VolumeView& v = in.Data.view;
  const double low = in.Data.scalarRange[0];
  const double high = in.Data.scalarRange[1];
  if (!in.ScalarsUploaded)
  {
    // 8-bit data as it is; 16-bit data normalized over its range; float as it is. The texture's
    // value t maps back to the scalar offset + scale t.
    double offset = 0.0;
    double scale = 1.0;
    const std::size_t count = static_cast<std::size_t>(v.dims.x) * v.dims.y * v.dims.z;
    std::vector<std::uint16_t> normalized;
    const void* data = v.data;
    int type = VTK_FLOAT;
    if (v.type == hv::ScalarType::UInt8)
    {
      type = VTK_UNSIGNED_CHAR;
      scale = 255.0;
    }
    else if (v.type == hv::ScalarType::Int16 || v.type == hv::ScalarType::UInt16)
    {
      normalized.resize(count);
      const double toUnit = high > low ? 65535.0 / (high - low) : 0.0;
      hv::dispatchField(v,
        [&](const auto& field)
        {
          (void)field;
          for (std::size_t i = 0; i < count; ++i)
          {
            const double value = v.type == hv::ScalarType::Int16
              ? static_cast<const std::int16_t*>(v.data)[i]
              : static_cast<const std::uint16_t*>(v.data)[i];
            normalized[i] = static_cast<std::uint16_t>(std::lround((value - low) * toUnit));
          }
          return 0;
        });
      data = normalized.data();
      type = VTK_UNSIGNED_SHORT;
      offset = low;
      scale = high - low;
    }
    std::vector<float> finite;
    if (v.type == hv::ScalarType::Float32 && in.Data.nonFiniteCount > 0)
    {
      // A texture must not hold NaN or infinities (filtering spreads them): non-finite voxels
      // go far below the range, where the slice shaders discard them.
      const float* values = static_cast<const float*>(v.data);
      const float below = static_cast<float>(low - 2.0 * (high - low) - 1.0);
      finite.resize(count);
      for (std::size_t i = 0; i < count; ++i)
      {
        finite[i] = std::isfinite(values[i]) ? values[i] : below;
      }
      data = finite.data();
    }
    in.ScalarTexture->SetContext(renWin);
    in.ScalarTexture->SetMinificationFilter(vtkTextureObject::Linear);
    in.ScalarTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    in.ScalarTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.ScalarTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.ScalarTexture->SetWrapR(vtkTextureObject::ClampToEdge);
    if (!in.ScalarTexture->Create3DFromRaw(
          v.dims.x, v.dims.y, v.dims.z, 1, type, const_cast<void*>(data)))
    {
      vtkErrorMacro(<< "Cannot render the scalar slices: could not create the " << v.dims.x << " x "
                    << v.dims.y << " x " << v.dims.z << " scalar texture.");
      return false;
    }
    // Table coordinate of the texel holding scalar s: (1/2 + (n - 1) (s - low) / (high - low)) / n.
    const double n = SliceTableSize;
    const double perScalar = high > low ? (n - 1.0) / (high - low) / n : 0.0;
    in.ScalarToTable[0] = static_cast<float>(0.5 / n + (offset - low) * perScalar);
    in.ScalarToTable[1] = static_cast<float>(scale * perScalar);
    in.ScalarsUploaded = true;
  }
  if (!in.TransferUploaded)
  {
    in.TransferTexture->SetContext(renWin);
    in.TransferTexture->SetMinificationFilter(vtkTextureObject::Linear);
    in.TransferTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    in.TransferTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.TransferTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.TransferTexture->Create2DFromRaw(SliceTableSize, 2, 4, VTK_FLOAT, in.SliceTable.data());
    in.TransferUploaded = true;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::DrawScalarSlices(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren,
  vtkVolume* vol, bool preview, int axis, const double viewIndex[3], double& sliceSpacing)
{
  vtkInternals& in = *this->Internals;
  const glm::dvec3 view(viewIndex[0], viewIndex[1], viewIndex[2]);
  // Slices every voxel plane (the plain stack), or closer so that their distance along the view
  // direction stays below the bound (section 2.1): spacing along the axis = bound * cos.
  const double cosine = std::abs(view[axis]) / std::max(glm::length(view), 1e-300);
  sliceSpacing =
    this->ViewIndependentSampling ? std::min(1.0, this->PassOneSampleBound * cosine) : 1.0;
  const int last = in.Data.view.dims[axis] - 1;
  const int count = static_cast<int>(std::floor(last / sliceSpacing + 1e-9)) + 1;
  // Back to front for the preview's "over" blending: start at the far end of the stack.
  const bool towardsHigher = view[axis] > 0.0;
  const double first = (preview && towardsHigher) ? (count - 1) * sliceSpacing : 0.0;
  const double step = (preview && towardsHigher) ? -sliceSpacing : sliceSpacing;

  vtkShaderProgram* program = renWin->GetShaderCache()->ReadyShaderProgram(
    vtkHybridVolumeSlicesVS, preview ? vtkHybridVolumePreviewFS : vtkHybridVolumeSliceHitsFS, "");
  if (!program)
  {
    vtkErrorMacro(<< "Cannot render the scalar slices: their shaders did not compile.");
    return;
  }
  const glm::dmat4 indexToWorld = hvvtk::indexToWorld(vol, in.Data);
  setMatrixUniform(program, "indexToClip", hvvtk::worldToNdc(ren) * indexToWorld);
  setMatrixUniform(program, "indexToWorld", indexToWorld);
  setEyeDepthUniform(program, ren, indexToWorld);
  const glm::vec3 dims(in.Data.view.dims);
  program->SetUniform3f("dims", &dims.x);
  program->SetUniformi("stackAxis", axis);
  program->SetUniformf("firstSlice", static_cast<float>(first));
  program->SetUniformf("sliceStep", static_cast<float>(step));
  in.ScalarTexture->Activate();
  in.TransferTexture->Activate();
  program->SetUniformi("scalars", in.ScalarTexture->GetTextureUnit());
  program->SetUniformi("transfer", in.TransferTexture->GetTextureUnit());
  program->SetUniform2f("scalarToTable", in.ScalarToTable);
  if (preview)
  {
    vtkCamera* camera = ren->GetActiveCamera();
    const glm::mat3 worldToIndex(glm::inverse(glm::dmat3(indexToWorld)));
    float linear[9];
    for (int i = 0; i < 9; ++i)
    {
      linear[i] = worldToIndex[i / 3][i % 3];
    }
    program->SetUniformMatrix3x3("worldToIndex", linear);
    program->SetUniformf("sliceSpacing", static_cast<float>(sliceSpacing));
    program->SetUniformf(
      "unitDistance", static_cast<float>(vol->GetProperty()->GetScalarOpacityUnitDistance(0)));
    program->SetUniformi("parallelProjection", camera->GetParallelProjection() ? 1 : 0);
    const double* dop = camera->GetDirectionOfProjection();
    const double* eye = camera->GetPosition();
    const float direction[3] = { static_cast<float>(dop[0]), static_cast<float>(dop[1]),
      static_cast<float>(dop[2]) };
    const float position[3] = { static_cast<float>(eye[0]), static_cast<float>(eye[1]),
      static_cast<float>(eye[2]) };
    program->SetUniform3f("viewDirection", direction);
    program->SetUniform3f("cameraPosition", position);
  }
  else
  {
    program->SetUniformf("alphaTestThreshold", static_cast<float>(this->AlphaTestThreshold));
  }
  in.SliceArray->Bind();
  glDrawArraysInstanced(GL_TRIANGLES, 0, 6, count);
  in.SliceArray->Release();
  in.ScalarTexture->Deactivate();
  in.TransferTexture->Deactivate();
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::RenderPreview(
  vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, vtkVolume* vol)
{
  const Clock::time_point start = Clock::now();
  if (!this->UploadScalarTextures(renWin))
  {
    return false;
  }
  vtkOpenGLState* state = renWin->GetState();
  // Opaque geometry drawn before hides the slices behind it; the slices write no depth.
  const PremultipliedBlending blending(state, true);
  vtkOpenGLState::ScopedglEnableDisable cullFace(state, GL_CULL_FACE);
  state->vtkglDisable(GL_CULL_FACE);
  const StackChoice stack = chooseStack(ren, vol, this->Internals->Data);
  double spacing = 1.0;
  this->DrawScalarSlices(renWin, ren, vol, true, stack.axis, stack.view, spacing);
  glFinish();
  this->LastPassOneTime = secondsSince(start);
  return true;
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::RenderPassOne(
  vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, vtkVolume* vol, int width, int height)
{
  vtkInternals& in = *this->Internals;
  const StackChoice stack = chooseStack(ren, vol, in.Data);
  this->LastStackAxis = stack.axis;
  const bool slices = this->PassOneMode == SCALAR_SLICES;
  if (slices && !this->UploadScalarTextures(renWin))
  {
    return false;
  }
  const glm::dmat4 indexToWorld = hvvtk::indexToWorld(vol, in.Data);
  std::string error;
  auto draw = [&]()
  {
    if (slices)
    {
      double spacing = 1.0;
      this->DrawScalarSlices(renWin, ren, vol, false, stack.axis, stack.view, spacing);
      in.PassOneMargin = spacing; // a full slice spacing before the first hit, as the paper does
      return true;
    }
    in.PassOneMargin = FaceMargin;
    return in.PassOne->DrawBrickFaces(renWin, hvvtk::worldToNdc(ren) * indexToWorld,
      hvvtk::eyeDepthPlane(ren) * indexToWorld, error);
  };
  double drawSeconds = 0.0;
  double readSeconds = 0.0;
  if (!in.PassOne->Render(
        renWin, width, height, draw, in.FirstHit, in.LastHit, drawSeconds, readSeconds, error))
  {
    vtkErrorMacro(<< "Cannot render: " << error << ".");
    return false;
  }
  this->LastPassOneTime = drawSeconds;
  this->LastReadBackTime += readSeconds;
  this->LastPassOneTriangles =
    slices ? 0 : static_cast<vtkIdType>(in.PassOne->GetNumberOfBrickFaceTriangles());
  in.HitsValid = true;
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
  clearGLErrors();
  if (!in.ImageTexture->Create2DFromRaw(width, height, 4, VTK_FLOAT, in.Image.data()) ||
    glGetError() != GL_NO_ERROR)
  {
    in.ImageTexture->ReleaseGraphicsResources(renWin);
    vtkErrorMacro(<< "Cannot display the ray-cast image: OpenGL could not allocate its " << width
                  << " x " << height << " RGBA32F texture: render a smaller window.");
    return;
  }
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
  // The rays already ended at the opaque geometry: no depth test.
  const PremultipliedBlending blending(state, false);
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
  this->LastBricksLeapt = this->LastPassOneTriangles = 0;
  this->LastFrameReused = 0;

  vtkImageData* image = nullptr;
  vtkDataArray* scalars = nullptr;
  std::string problem = findContextProblem(ren ? ren->GetRenderWindow() : nullptr);
  if (problem.empty())
  {
    problem = hvvtk::findInputProblem(this, vol, true, image, scalars);
  }
  if (problem.empty())
  {
    problem = hvvtk::findViewProblem(ren, vol);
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
  const bool edited = this->UpdateTables(property, vol);
  this->UpdateBrickVisibility();
  this->LastFrameWasPreview = 0;
  in.HitsValid = false;
  if (this->IsPreviewFrame(ren, vol, edited))
  {
    // Interaction (section 4, Figure 6): pass 1's own image, no rays. The next still frame casts
    // them (the image of the last ray-cast frame is not reused after a preview).
    in.LastImageValid = false;
    if (this->RenderPreview(renWin, ren, vol))
    {
      this->LastFrameWasPreview = 1;
    }
    this->LastTotalTime = secondsSince(frameStart);
    this->LastPreviewSeconds = this->LastTotalTime;
    return;
  }

  int width = 0;
  int height = 0;
  int originX = 0;
  int originY = 0;
  ren->GetTiledSizeAndOrigin(&width, &height, &originX, &originY);
  if (width <= 0 || height <= 0)
  {
    return;
  }
  problem = findViewportProblem(width, height);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot render: " << problem << ".");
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
  frame.maxSamplesPerRay = this->MaximumSamplesPerRay;
  frame.threads = this->NumberOfThreads;
  frame.isoValues = in.IsoValues.data();
  frame.isoColors = in.IsoColors.data();
  frame.isoCount = static_cast<int>(in.IsoValues.size());
  if (this->UseEmptySpaceLeaping && frame.isoCount == 0)
  {
    frame.bricks = &in.Bricks;
    frame.rangeVisible = in.LeapVisible.data();
  }
  if (frame.shading.enabled)
  {
    this->CheckLights(ren);
  }

  // Depth of the opaque geometry already in the window: rays end there.
  Clock::time_point start = Clock::now();
  try
  {
    in.SceneDepth.resize(pixels);
    in.Image.resize(4 * pixels);
  }
  catch (const std::bad_alloc&)
  {
    in.SceneDepth.clear();
    in.Image.clear();
    in.LastImageValid = false;
    vtkErrorMacro(<< "Cannot render: not enough memory for the " << width << " x " << height
                  << " frame (" << (20.0 * pixels / (1024.0 * 1024.0))
                  << " MiB of float buffers): render a smaller window.");
    return;
  }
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
    // Where the view magnifies the volume so much that its slices' clip coordinates exceed what
    // float geometry resolves to a pixel, pass 1 is skipped: rays run entry to exit, the same
    // image the bounds would give.
    if (this->UsePassOneBounds && passOneResolves(frame.worldToNdc * frame.indexToWorld,
                                    in.Data.view.dims, std::max(width, height)))
    {
      if (!this->RenderPassOne(renWin, ren, vol, width, height))
      {
        return;
      }
      frame.usePassOneBounds = true;
      frame.bounds.firstHitEyeDepth = in.FirstHit.data();
      frame.bounds.lastHitEyeDepth = in.LastHit.data();
      frame.bounds.eyeDepthPlane = hvvtk::eyeDepthPlane(ren);
      frame.bounds.halfSlabThickness = in.PassOneMargin;
      frame.bounds.faceMargin = FaceMargin;
      frame.bounds.stackAxis = this->PassOneMode == SCALAR_SLICES ? this->LastStackAxis : -1;
    }

    start = Clock::now();
    const hv::RayCastStatistics stats = hv::castRays(frame, in.Image.data());
    this->LastRayCastTime = secondsSince(start);
    this->LastRaysCast = static_cast<vtkIdType>(stats.raysCast);
    this->LastSamples = static_cast<vtkIdType>(stats.samples);
    this->LastOracleSamples = static_cast<vtkIdType>(stats.oracleSamples);
    this->LastBricksLeapt = static_cast<vtkIdType>(stats.bricksLeapt);
    in.LastKey = std::move(key);
    in.LastImageValid = true;
  }

  start = Clock::now();
  this->DisplayImage(renWin, width, height);
  this->LastDisplayTime = secondsSince(start);
  this->LastTotalTime = secondsSince(frameStart);
  if (!this->LastFrameReused)
  {
    this->LastRayCastSeconds = this->LastTotalTime;
  }
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::IsPreviewFrame(
  vtkRenderer* ren, vtkVolume* vol, bool transferFunctionEdited)
{
  switch (this->InteractiveMode)
  {
    case INTERACTIVE_ALWAYS_PREVIEW:
      return true;
    case INTERACTIVE_NEVER_PREVIEW:
      return false;
    default:
      // Interactive: the window asks for interactive frames, or the volume was given less time
      // than an interactive frame (VTK splits 1 / DesiredUpdateRate among the props; level-of-
      // detail applications set it themselves).
      {
        const bool interactive =
          ren->GetRenderWindow()->GetDesiredUpdateRate() >= this->InteractiveUpdateRate ||
          (this->InteractiveUpdateRate > 0.0 &&
            vol->GetAllocatedRenderTime() < 1.0 / this->InteractiveUpdateRate);
        // The preview is there to be faster; where it was measured slower, interaction casts
        // rays. A preview asked for after transfer-function edits is shown regardless.
        const bool previewSlower = this->LastPreviewSeconds > 0.0 &&
          this->LastRayCastSeconds > 0.0 && this->LastPreviewSeconds > this->LastRayCastSeconds;
        return (interactive && !previewSlower) ||
          (this->PreviewAfterTransferFunctionEdit && transferFunctionEdited);
      }
  }
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::GetLastHitDepths(vtkFloatArray* first, vtkFloatArray* last)
{
  const vtkInternals& in = *this->Internals;
  for (vtkFloatArray* array : { first, last })
  {
    if (array)
    {
      array->SetNumberOfComponents(1);
      array->SetNumberOfTuples(0);
    }
  }
  if (!in.HitsValid)
  {
    return;
  }
  const vtkIdType count = static_cast<vtkIdType>(in.FirstHit.size());
  if (first)
  {
    first->SetNumberOfTuples(count);
    std::copy(in.FirstHit.begin(), in.FirstHit.end(), first->GetPointer(0));
  }
  if (last)
  {
    last->SetNumberOfTuples(count);
    std::copy(in.LastHit.begin(), in.LastHit.end(), last->GetPointer(0));
  }
}

//------------------------------------------------------------------------------
double* vtkHybridVolumeMapper::GetBounds()
{
  double* bounds = this->Superclass::GetBounds();
  const bool finite = std::all_of(bounds, bounds + 6, [](double b) { return std::isfinite(b); });
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  if (!finite && image)
  {
    const int* extent = image->GetExtent();
    for (int i = 0; i < 6; ++i)
    {
      this->Bounds[i] = extent[i];
    }
    return this->Bounds;
  }
  return bounds;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::GetLastImage(vtkFloatArray* rgba)
{
  if (!rgba)
  {
    return;
  }
  const vtkInternals& in = *this->Internals;
  rgba->SetNumberOfComponents(4);
  if (!in.LastImageValid)
  {
    rgba->SetNumberOfTuples(0);
    return;
  }
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(in.Image.size() / 4));
  std::copy(in.Image.begin(), in.Image.end(), rgba->GetPointer(0));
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
  os << indent
     << "PassOneMode: " << (this->PassOneMode == SCALAR_SLICES ? "SCALAR_SLICES" : "BRICK_RANGES")
     << "\n";
  os << indent << "ViewIndependentSampling: " << (this->ViewIndependentSampling ? "On" : "Off")
     << "\n";
  os << indent << "PassOneSampleBound: " << this->PassOneSampleBound << " voxels\n";
  os << indent << "InteractiveMode: "
     << (this->InteractiveMode == INTERACTIVE_ALWAYS_PREVIEW
            ? "INTERACTIVE_ALWAYS_PREVIEW"
            : (this->InteractiveMode == INTERACTIVE_NEVER_PREVIEW ? "INTERACTIVE_NEVER_PREVIEW"
                                                                  : "INTERACTIVE_AUTO"))
     << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "PreviewAfterTransferFunctionEdit: "
     << (this->PreviewAfterTransferFunctionEdit ? "On" : "Off") << "\n";
  os << indent << "LastFrameWasPreview: " << (this->LastFrameWasPreview ? "yes" : "no") << "\n";
  os << indent << "AlphaTestThreshold: " << this->AlphaTestThreshold << "\n";
  os << indent << "EarlyRayTerminationOpacity: " << this->EarlyRayTerminationOpacity << "\n";
  os << indent << "RefinementThreshold: " << this->RefinementThreshold << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads
     << (this->NumberOfThreads == 0 ? " (all)" : "") << "\n";
  os << indent << "MaximumSamplesPerRay: " << this->MaximumSamplesPerRay << "\n";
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

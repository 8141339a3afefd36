#include "vtkHybridVolumeMapper.h"

#include "vtkHybridVolumeGL.h"
#include "vtkHybridVolumeImageDisplay.h"
#include "vtkHybridVolumePassOne.h"
#include "vtkHybridVolumeScene.h"
#include "vtkHybridVolumeSlicePass.h"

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
  hv::Lighting lighting;
  std::vector<float> sceneDepth;

  static bool sameLights(const hv::Lighting& a, const hv::Lighting& b)
  {
    return std::equal(a.lights.begin(), a.lights.end(), b.lights.begin(), b.lights.end(),
      [](const hv::Light& x, const hv::Light& y)
      {
        return x.kind == y.kind && x.toLight == y.toLight && x.position == y.position &&
          x.axis == y.axis && x.diffuse == y.diffuse && x.specular == y.specular &&
          x.attenuation == y.attenuation && x.coneCos == y.coneCos && x.exponent == y.exponent;
      });
  }

  bool operator==(const FrameKey& o) const
  {
    return this->mapperTime == o.mapperTime && this->volumeTime == o.volumeTime &&
      this->tableTime == o.tableTime && this->indexToWorld == o.indexToWorld &&
      this->worldToNdc == o.worldToNdc && this->width == o.width && this->height == o.height &&
      this->shading.enabled == o.shading.enabled && this->shading.ambient == o.shading.ambient &&
      this->shading.diffuse == o.shading.diffuse && this->shading.specular == o.shading.specular &&
      this->shading.specularPower == o.shading.specularPower &&
      sameLights(this->lighting, o.lighting) && this->sceneDepth == o.sceneDepth;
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
  hv::SampledFunction GradientOpacity; // empty: none, or a constant folded into the table
  vtkMTimeType TableBuildTime = 0;
  double TableSampleDistance = -1.0;

  // OpenGL objects.
  bool HitsValid = false;     // FirstHit/LastHit hold the last pass 1
  double PassOneMargin = 0.5; // index units before the first / after the last hit

  // The scalar slices (pass 1 SCALAR_SLICES, preview) and the hand-back of the image.
  vtkNew<vtkHybridVolumeSlicePass> SlicePass;
  vtkNew<vtkHybridVolumeImageDisplay> ImageDisplay;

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
    this->SlicePass->ReleaseGraphicsResources(window);
    this->ImageDisplay->ReleaseGraphicsResources(window);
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
void vtkHybridVolumeMapper::UpdateVolume(vtkImageData* image, vtkDataArray* scalars)
{
  vtkInternals& in = *this->Internals;
  const vtkMTimeType inputTime = std::max(image->GetMTime(), scalars->GetMTime());
  if (in.Input != image || in.Scalars != scalars || inputTime > in.VolumeBuildTime)
  {
    in.Input = image;
    in.Scalars = scalars;
    in.Data = hvvtk::describeVolume(image, scalars);
    in.SlicePass->ScalarsModified();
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
  else if (!in.RangeOpacity.empty())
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
  vtkPiecewiseFunction* gradientOpacity = hvvtk::gradientOpacityOf(property);
  const vtkMTimeType tableTime = std::max({ property->GetMTime(), hvvtk::colorTime(property),
    opacity->GetMTime(), culling->GetMTime(), isoValues->GetMTime(), this->GetMTime(),
    gradientOpacity ? gradientOpacity->GetMTime() : vtkMTimeType(0) });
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
  // Gradient opacity: a constant (the identity included) scales the opacity table and costs
  // nothing per sample; any other function is sampled over its nodes, and pass 2 takes the
  // gradient of every visible step to look it up (composite mode).
  in.GradientOpacity = hv::SampledFunction();
  double constantFactor = 1.0;
  if (gradientOpacity && !hvvtk::isConstantFunction(gradientOpacity, constantFactor))
  {
    constexpr int size = 1024;
    const double* range = gradientOpacity->GetRange();
    std::vector<double> values(size);
    gradientOpacity->GetTable(range[0], range[1], size, values.data());
    auto unit = [](double v) { return static_cast<float>(std::min(std::max(v, 0.0), 1.0)); };
    for (double v : values)
    {
      in.GradientOpacity.values.push_back(unit(v));
    }
    in.GradientOpacity.low = static_cast<float>(range[0]);
    in.GradientOpacity.high = static_cast<float>(range[1]);
    const bool clamp = gradientOpacity->GetClamping() != 0;
    in.GradientOpacity.below = clamp ? in.GradientOpacity.values.front() : 0.0f;
    in.GradientOpacity.above = clamp ? in.GradientOpacity.values.back() : 0.0f;
  }
  for (double& a : alpha)
  {
    a *= constantFactor;
  }
  const std::vector<float> rgbFloat(rgb.begin(), rgb.end());
  const std::vector<float> alphaFloat(alpha.begin(), alpha.end());
  in.Table.build(rgbFloat.data(), alphaFloat.data(), TransferTableSize, low, high, step,
    property->GetScalarOpacityUnitDistance(0));

  // The iso values and their colours (iso-surface mode: pass 1 keeps the bricks that hold one).
  in.IsoValues.clear();
  in.IsoColors.clear();
  for (int i = 0; isoSurface && i < isoValues->GetNumberOfContours(); ++i)
  {
    const double value = isoValues->GetValue(i);
    in.IsoValues.push_back(value);
    double rgbAtIso[3];
    hvvtk::colorAt(property, value, rgbAtIso);
    in.IsoColors.emplace_back(rgbAtIso[0], rgbAtIso[1], rgbAtIso[2]);
  }
  // Where a culling function or an alpha test culls more than the table does: the largest
  // opacity of each value bin of the culling function (the property's scalar opacity unless one
  // is set), its values at the bin's ends and at the nodes inside it (each segment of a
  // vtkPiecewiseFunction is monotonic, midpoints and sharpness included), and over every range of
  // bins. Without either, pass 1 culls exactly what the table makes transparent.
  in.RangeOpacity.clear();
  if (!isoSurface && (this->CullingFunction || this->AlphaTestThreshold > 0.0))
  {
    const hv::ValueBins bins(low, high);
    std::vector<float> binMax(hv::ValueBins::Count, 0.0f);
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
    in.RangeOpacity = hv::rangeMaxOpacity(binMax);
  }

  // The scalar slices' table: colour and opacity of the property, and the culling opacity.
  in.SlicePass->SetTransferFunctions(property, culling, low, high);
  const bool edited = in.TableBuildTime != 0;
  in.TableBuildTime = tableTime;
  in.TableSampleDistance = step;
  return edited;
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
  hvgl::clearGLErrors();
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


/// Reports `problem` (a sentence without its full stop) as the mapper's error; whether there was
/// one. The GL helpers return their problems, so that the mapper's observers see every error.
bool reportProblem(vtkHybridVolumeMapper* self, const std::string& problem)
{
  if (problem.empty())
  {
    return false;
  }
  vtkErrorWithObjectMacro(self, << problem << ".");
  return true;
}
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::RenderPreview(
  vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  const hvvtk::Clock::time_point start = hvvtk::Clock::now();
  const StackChoice stack = chooseStack(ren, vol, in.Data);
  if (reportProblem(
        this, in.SlicePass->RenderPreview(renWin, ren, vol, in.Data, stack.axis, stack.view)))
  {
    return false;
  }
  this->LastPassOneTime = hvvtk::secondsSince(start);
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
  if (slices && reportProblem(this, in.SlicePass->UploadTextures(renWin, in.Data)))
  {
    return false;
  }
  const glm::dmat4 indexToWorld = hvvtk::indexToWorld(vol, in.Data);
  std::string error;
  auto draw = [&]()
  {
    if (slices)
    {
      error = in.SlicePass->DrawHits(renWin, ren, vol, in.Data, stack.axis, stack.view);
      // A full slice spacing before the first hit, as the paper does.
      in.PassOneMargin = in.SlicePass->GetSliceSpacing(stack.axis, stack.view);
      return error.empty();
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
void vtkHybridVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  const hvvtk::Clock::time_point frameStart = hvvtk::Clock::now();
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
  in.SlicePass->SetViewIndependentSampling(this->ViewIndependentSampling != 0);
  in.SlicePass->SetSampleBound(this->PassOneSampleBound);
  in.SlicePass->SetAlphaTestThreshold(this->AlphaTestThreshold);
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
    this->LastTotalTime = hvvtk::secondsSince(frameStart);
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
  // Every switched-on light of the renderer (one white headlight: the fast headlight shading).
  const hv::BasicLighting<double> lights = hvvtk::lightsOf(ren);
  hv::Lighting lighting;
  lighting.lights.clear();
  for (const hv::BasicLight<double>& l : lights.lights)
  {
    hv::Light f;
    f.kind = static_cast<hv::Light::Kind>(l.kind);
    f.toLight = glm::vec3(l.toLight);
    f.position = glm::vec3(l.position);
    f.axis = glm::vec3(l.axis);
    f.diffuse = glm::vec3(l.diffuse);
    f.specular = glm::vec3(l.specular);
    f.attenuation = glm::vec3(l.attenuation);
    f.coneCos = static_cast<float>(l.coneCos);
    f.exponent = static_cast<float>(l.exponent);
    lighting.lights.push_back(f);
  }
  frame.lighting = &lighting;
  frame.gradientOpacity = in.GradientOpacity.empty() ? nullptr : &in.GradientOpacity;
  frame.unitDistance = property->GetScalarOpacityUnitDistance(0);
  // One piece of a larger data set: its own box, the whole one's sample lattice.
  {
    const int* input = image->GetExtent();
    auto valid = [](const int* e) { return e[0] <= e[1] && e[2] <= e[3] && e[4] <= e[5]; };
    auto same = [&](const int* e) { return std::equal(e, e + 6, input); };
    const bool piece = valid(this->PieceExtent) && !same(this->PieceExtent);
    const bool whole = valid(this->WholeExtent) && !same(this->WholeExtent);
    if (piece || whole)
    {
      frame.piece.enabled = true;
      const int* owned = piece ? this->PieceExtent : input;
      const int* all = whole ? this->WholeExtent : input;
      for (int a = 0; a < 3; ++a)
      {
        const double last = static_cast<double>(input[2 * a + 1] - input[2 * a]);
        frame.piece.ownedLow[a] = std::min(std::max(double(owned[2 * a] - input[2 * a]), 0.0), last);
        frame.piece.ownedHigh[a] =
          std::min(std::max(double(owned[2 * a + 1] - input[2 * a]), 0.0), last);
        frame.piece.wholeLow[a] = double(all[2 * a] - input[2 * a]);
        frame.piece.wholeHigh[a] = double(all[2 * a + 1] - input[2 * a]);
      }
    }
  }

  // Depth of the opaque geometry already in the window: rays end there.
  hvvtk::Clock::time_point start = hvvtk::Clock::now();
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
  this->LastReadBackTime += hvvtk::secondsSince(start);

  FrameKey key;
  key.mapperTime = this->GetMTime();
  key.volumeTime = in.VolumeBuildTime;
  key.tableTime = in.TableBuildTime;
  key.indexToWorld = frame.indexToWorld;
  key.worldToNdc = frame.worldToNdc;
  key.width = width;
  key.height = height;
  key.shading = frame.shading;
  key.lighting = lighting;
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

    start = hvvtk::Clock::now();
    const hv::RayCastStatistics stats = hv::castRays(frame, in.Image.data());
    this->LastRayCastTime = hvvtk::secondsSince(start);
    this->LastRaysCast = static_cast<vtkIdType>(stats.raysCast);
    this->LastSamples = static_cast<vtkIdType>(stats.samples);
    this->LastOracleSamples = static_cast<vtkIdType>(stats.oracleSamples);
    this->LastBricksLeapt = static_cast<vtkIdType>(stats.bricksLeapt);
    in.LastKey = std::move(key);
    in.LastImageValid = true;
  }

  start = hvvtk::Clock::now();
  reportProblem(this, in.ImageDisplay->Display(renWin, width, height, in.Image.data()));
  this->LastDisplayTime = hvvtk::secondsSince(start);
  this->LastTotalTime = hvvtk::secondsSince(frameStart);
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
  os << indent << "BrickSize: " << this->BrickSize << " cells\n";
  os << indent << "UseEmptySpaceLeaping: " << (this->UseEmptySpaceLeaping ? "On" : "Off") << "\n";
  os << indent << "CullingFunction: " << this->CullingFunction
     << (this->CullingFunction ? "" : " (the property's scalar opacity)") << "\n";
  os << indent
     << "PassOneMode: " << (this->PassOneMode == SCALAR_SLICES ? "SCALAR_SLICES" : "BRICK_FACES")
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
  auto printExtent = [&](const char* name, const int* e)
  {
    os << indent << name << ": " << e[0] << " " << e[1] << " " << e[2] << " " << e[3] << " "
       << e[4] << " " << e[5]
       << (e[0] > e[1] || e[2] > e[3] || e[4] > e[5] ? " (empty: the input's)" : "") << "\n";
  };
  printExtent("PieceExtent", this->PieceExtent);
  printExtent("WholeExtent", this->WholeExtent);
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

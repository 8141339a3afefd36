#include "vtkHybridVolumeMapper.h"

#include "vtkHybridVolumeGL.h"
#include "vtkHybridVolumeImageDisplay.h"
#include "vtkHybridVolumePassOne.h"
#include "vtkHybridVolumeScene.h"
#include "vtkHybridVolumeSlicePass.h"

#include "hvCulling.h"
#include "hvIntensity.h"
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
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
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
#include <set>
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
  int rayWidth = 0; // the ray image (ImageSampleDistance)
  int rayHeight = 0;
  double sampleDistance = 0.0;
  hv::ShadingParameters shading;
  hv::Lighting lighting;
  /// Cropping and clipping planes (keptRegionKey): a plane's own edits do not modify the mapper.
  std::vector<double> kept;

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
      this->kept == o.kept &&
      this->tableTime == o.tableTime && this->indexToWorld == o.indexToWorld &&
      this->worldToNdc == o.worldToNdc && this->width == o.width && this->height == o.height &&
      this->rayWidth == o.rayWidth && this->rayHeight == o.rayHeight &&
      this->sampleDistance == o.sampleDistance &&
      this->shading.enabled == o.shading.enabled && this->shading.ambient == o.shading.ambient &&
      this->shading.diffuse == o.shading.diffuse && this->shading.specular == o.shading.specular &&
      this->shading.specularPower == o.shading.specularPower &&
      sameLights(this->lighting, o.lighting);
  }
};

/// Every number the kept region of a frame depends on (in index space: the region and the
/// index-to-world matrix), to tell when it changed.
std::vector<double> keptRegionKey(const hv::KeptRegion& region, const glm::dmat4& indexToWorld)
{
  std::vector<double> key;
  if (region.keepsEverything())
  {
    return key;
  }
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      key.push_back(indexToWorld[c][r]);
      key.push_back(region.cropping ? region.indexToCropping[c][r] : 0.0);
    }
  }
  key.push_back(region.cropping ? 1.0 : 0.0);
  key.push_back(region.cropping ? static_cast<double>(region.croppingFlags) : 0.0);
  for (int i = 0; i < 6; ++i)
  {
    key.push_back(region.cropping ? region.croppingPlanes[i] : 0.0);
  }
  for (const glm::dvec4& plane : region.clippingPlanes)
  {
    key.insert(key.end(), { plane.x, plane.y, plane.z, plane.w });
  }
  return key;
}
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
  std::vector<hv::BrickGrid> ComponentBricks; // independent components 1, 2, 3
  std::vector<std::vector<std::uint8_t>> ComponentLeapVisible; // per component, as LeapVisible
  vtkTimeStamp BricksBuilt;
  vtkMTimeType BricksBuildTime = 0;
  bool BricksWithCells = false; ///< whether Bricks has its cell level
  std::vector<std::uint8_t> LeapVisible;    // per range of value bins (hv::rangeVisibility)
  // The fine bricks LeapVisible makes visible (composite leaping), made when a frame first
  // leaps with them after LeapVisible changed (LeapOccupancyStale).
  hv::FineOccupancy LeapOccupancy;
  bool LeapOccupancyStale = true;
  std::vector<std::uint8_t> PassOneVisible; // per coarse brick
  // Intensity modes: whether any fine brick could ever be leapt (where none can, the checks
  // along the rays would only cost time).
  bool IntensityLeapUseful = true;
  vtkMTimeType VisibilityTableTime = 0;
  vtkMTimeType VisibilityBricksTime = 0;
  std::vector<double> VisibilityKept; // keptRegionKey of the kept region pass 1 was built for
  vtkNew<vtkHybridVolumePassOne> PassOne;

  // Classification, rebuilt when the property or the sample distance change.
  hv::TransferTable Table;
  hv::IntensityTable Intensity; // the intensity blend modes' c(v), a(v) and f' a(v)
  hv::TransferTable ColorTable; // dependent 2-component data: the colour of component 0
  std::vector<hv::TransferTable> ComponentTables; // independent components: one each
  std::vector<hv::IntensityTable> ComponentIntensity; // and their intensity tables
  hvvtk::DerivedScalars VectorScalars;           // VectorMode's one-component scalars
  std::vector<double> IsoValues; // iso-surface mode: the property's iso values
  std::vector<glm::vec3> IsoColors;
  std::vector<float> IsoOpacities; // the scalar opacity at each iso value, in [0, 1]
  std::vector<float> RangeOpacity;
  hv::SampledFunction GradientOpacity; // empty: none, or a constant folded into the table
  hv::SampledFunction ComponentGradientOpacity[4]; // independent components', likewise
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
  std::vector<float> LastSceneDepth; ///< the SceneDepth of the frame LastKey describes
  bool LastImageValid = false;

  // Per-frame buffers: the scene's depth at full resolution (only where the ray image is
  // coarser or finer than the viewport) and at the rays' resolution.
  std::vector<float> ViewportDepth;
  std::vector<float> SceneDepth;
  std::vector<float> FirstHit;
  std::vector<float> LastHit;
  std::vector<float> Image;
  int ImageWidth = 0; // the size of Image
  int ImageHeight = 0;

  // The settings that have no effect, warned about once each; the shader property warned about.
  std::set<std::string> WarnedSettings;
  vtkWeakPointer<vtkShaderProperty> WarnedShaderProperty;
  vtkNew<vtkContourValues> DepthPassContourValues;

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
void vtkHybridVolumeMapper::UpdateVolume(
  vtkImageData* image, vtkDataArray* scalars, int mainComponent)
{
  vtkInternals& in = *this->Internals;
  const vtkMTimeType inputTime = std::max(image->GetMTime(), scalars->GetMTime());
  if (in.Input != image || in.Scalars != scalars || inputTime > in.VolumeBuildTime ||
    in.Data.mainComponent != mainComponent)
  {
    in.Input = image;
    in.Scalars = scalars;
    in.Data = hvvtk::describeVolume(image, scalars, mainComponent);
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
  // The cell level (UseCellLeaping): built with the bricks, dropped with the setting.
  const bool withCells = this->UseCellLeaping != 0;
  if (in.BricksBuildTime == 0 || in.Bricks.coarse.size != this->BrickSize ||
    withCells != in.BricksWithCells)
  {
    // Fine bricks of two cells inside the coarse ones where the size allows, and the cells.
    in.Bricks = hv::computeBrickGrid(in.Data.view,
      hv::ValueBins(in.Data.scalarRange[0], in.Data.scalarRange[1]), this->BrickSize,
      this->BrickSize % 2 == 0 ? 2 : this->BrickSize, this->NumberOfThreads, withCells);
    in.BricksWithCells = withCells;
    // Independent components (component 0 is the view): the others' bricks, for pass 1.
    in.ComponentBricks.clear();
    for (int c = 1; in.Data.mainComponent == 0 && c < in.Data.components; ++c)
    {
      const double* range = in.Data.componentRanges[c];
      in.ComponentBricks.push_back(hv::computeBrickGrid(in.Data.componentViews[c],
        hv::ValueBins(range[0], range[1]), this->BrickSize,
        this->BrickSize % 2 == 0 ? 2 : this->BrickSize, this->NumberOfThreads));
    }
    in.BricksBuilt.Modified();
    in.BricksBuildTime = in.BricksBuilt.GetMTime();
  }
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::UpdateBrickVisibility(vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  const hv::KeptRegion kept = hvvtk::keptRegion(this, in.Data);
  const glm::dmat4 indexToWorld = hvvtk::indexToWorld(vol, in.Data);
  std::vector<double> keptKey = keptRegionKey(kept, indexToWorld);
  if (in.VisibilityTableTime == in.TableBuildTime &&
    in.VisibilityBricksTime == in.BricksBuildTime && in.VisibilityKept == keptKey)
  {
    return;
  }
  // Pass 2 leaps over the bricks the table makes transparent; pass 1 bounds the rays by the
  // bricks the culling function keeps (the same bricks unless a culling function or an alpha
  // test asks for more to be culled), or by those that hold an iso value.
  // Intensity modes: average intensity leaps over (and bounds the rays by) the bricks that meet
  // its AverageIPScalarRange; additive over those the table makes transparent, as composite;
  // maximum / minimum intensity leap by the ray's extremum (in the ray caster) and bound the rays
  // by the bricks that may hold a value with opacity above (below) every left-out value.
  hv::BlendMode mode;
  hvvtk::blendModeOf(this->BlendMode, mode);
  in.LeapVisible = mode == hv::BlendMode::AverageIntensity
    ? hv::averageRangeVisibility(in.Bricks.bins, in.Intensity)
    : hv::rangeVisibility(in.Bricks.bins, in.Table);
  in.LeapOccupancyStale = true;
  in.IntensityLeapUseful = true;
  if (mode != hv::BlendMode::Composite)
  {
    const hv::BrickLevel& fine = in.Bricks.fine;
    const std::vector<std::uint8_t> fineVisible = hv::brickVisibility(fine, in.LeapVisible);
    bool useful = false;
    for (std::size_t b = 0; b < fine.count() && !useful; ++b)
    {
      const std::uint8_t low = fine.ranges[2 * b];
      const std::uint8_t high = fine.ranges[2 * b + 1];
      // Maximum (minimum) intensity leaps a brick only below (above) the extremum so far: never
      // one that holds the top (bottom) bin. The others leap the invisible bricks.
      useful = low > high ||
        (mode == hv::BlendMode::MaximumIntensity
            ? high < hv::ValueBins::Count - 1
            : (mode == hv::BlendMode::MinimumIntensity ? low > 0 : !fineVisible[b]));
    }
    in.IntensityLeapUseful = useful;
  }
  std::vector<std::uint8_t> passOneRanges;
  if (this->BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    passOneRanges = hv::rangeVisibility(in.Bricks.bins, in.IsoValues);
  }
  else if (mode == hv::BlendMode::MaximumIntensity || mode == hv::BlendMode::MinimumIntensity)
  {
    passOneRanges = hv::extremumRangeVisibility(
      in.Bricks.bins, in.Intensity, mode == hv::BlendMode::MaximumIntensity);
  }
  else if (!in.RangeOpacity.empty())
  {
    passOneRanges =
      hv::rangeVisibility(in.RangeOpacity, static_cast<float>(this->AlphaTestThreshold));
  }
  in.PassOneVisible = hv::brickVisibility(
    in.Bricks.coarse, passOneRanges.empty() ? in.LeapVisible : passOneRanges);
  if (in.ComponentTables.size() > 1 && in.ComponentBricks.size() + 1 == in.ComponentTables.size())
  {
    // Independent components: a brick is visible where any component's table makes it so
    // (the culling function and the alpha test apply to one component only); in maximum /
    // minimum intensity where it may hold any component's extremum (extremumRangeVisibility:
    // within the union each component's extremum is its whole ray's).
    const bool extremum = mode == hv::BlendMode::MaximumIntensity ||
      mode == hv::BlendMode::MinimumIntensity;
    in.ComponentLeapVisible.resize(in.ComponentTables.size());
    in.PassOneVisible.assign(in.Bricks.coarse.count(), 0);
    for (std::size_t c = 0; c < in.ComponentTables.size(); ++c)
    {
      const hv::BrickGrid& grid = c == 0 ? in.Bricks : in.ComponentBricks[c - 1];
      in.ComponentLeapVisible[c] = hv::rangeVisibility(grid.bins, in.ComponentTables[c]);
      const std::vector<std::uint8_t> visible = hv::brickVisibility(grid.coarse,
        extremum && c < in.ComponentIntensity.size()
          ? hv::extremumRangeVisibility(
              grid.bins, in.ComponentIntensity[c], mode == hv::BlendMode::MaximumIntensity)
          : in.ComponentLeapVisible[c]);
      for (std::size_t b = 0; b < visible.size() && b < in.PassOneVisible.size(); ++b)
      {
        in.PassOneVisible[b] = in.PassOneVisible[b] || visible[b] ? 1 : 0;
      }
    }
  }
  // Cropping and clipping planes: a brick with no kept point adds nothing (its faces are not
  // drawn); one partly kept stays visible, so that the faces still bound the kept material. The
  // box tested is the drawn one, grown by the faces' margin.
  if (!kept.keepsEverything())
  {
    const hv::IndexKeptRegion region(kept, indexToWorld);
    const hv::BrickLevel& level = in.Bricks.coarse;
    for (int k = 0; k < level.bricks.z; ++k)
    {
      for (int j = 0; j < level.bricks.y; ++j)
      {
        for (int i = 0; i < level.bricks.x; ++i)
        {
          const std::size_t b = level.index(glm::ivec3(i, j, k));
          glm::dvec3 lo;
          glm::dvec3 hi;
          level.box(glm::ivec3(i, j, k), in.Bricks.dims, lo, hi);
          if (in.PassOneVisible[b] && !region.mayKeep(lo - FaceMargin, hi + FaceMargin))
          {
            in.PassOneVisible[b] = 0;
          }
        }
      }
    }
  }
  in.PassOne->SetBrickFaces(
    hv::visibleBrickFaces(in.Bricks.coarse, in.Bricks.dims, in.PassOneVisible, FaceMargin,
      in.Data.view.boxMargin));
  in.VisibilityTableTime = in.TableBuildTime;
  in.VisibilityBricksTime = in.BricksBuildTime;
  in.VisibilityKept = std::move(keptKey);
}

//------------------------------------------------------------------------------
namespace
{
/**
 * Gradient opacity for pass 2: a constant (the identity included) is returned, to scale the
 * opacity table, and costs nothing per sample; any other function is sampled over its nodes
 * into `table` (values clamped into [0, 1], the ends beyond them as its clamping says), and pass
 * 2 takes the gradient of every visible step to look it up. No function: 1, `table` empty.
 */
double sampleGradientOpacity(vtkPiecewiseFunction* f, hv::SampledFunction& table)
{
  table = hv::SampledFunction();
  double constant = 1.0;
  if (!f || hvvtk::isConstantFunction(f, constant))
  {
    return constant;
  }
  constexpr int size = 1024;
  const double* range = f->GetRange();
  std::vector<double> values(size);
  f->GetTable(range[0], range[1], size, values.data());
  for (double v : values)
  {
    table.values.push_back(static_cast<float>(std::min(std::max(v, 0.0), 1.0)));
  }
  table.low = static_cast<float>(range[0]);
  table.high = static_cast<float>(range[1]);
  const bool clamp = f->GetClamping() != 0;
  table.below = clamp ? table.values.front() : 0.0f;
  table.above = clamp ? table.values.back() : 0.0f;
  return 1.0;
}
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::IsPieceOfWhole()
{
  vtkImageData* image = this->Internals->Input;
  if (!image)
  {
    return false;
  }
  const int* input = image->GetExtent();
  auto valid = [](const int* e) { return e[0] <= e[1] && e[2] <= e[3] && e[4] <= e[5]; };
  auto same = [&](const int* e) { return std::equal(e, e + 6, input); };
  return (valid(this->PieceExtent) && !same(this->PieceExtent)) ||
    (valid(this->WholeExtent) && !same(this->WholeExtent));
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::UpdateTables(
  vtkVolumeProperty* property, vtkVolume* vol, bool interactiveStep)
{
  vtkInternals& in = *this->Internals;
  // Default step: half the smallest voxel edge in world space (volume matrix included).
  const glm::dmat4 indexToWorld = hvvtk::indexToWorld(vol, in.Data);
  double still =
    this->SampleDistance > 0.0 ? this->SampleDistance : hvvtk::halfSmallestSpacing(indexToWorld);
  if (this->LockSampleDistanceToInputSpacing)
  {
    // vtkVolumeMapper's rule, from the voxel edges in world space.
    double spacing[3];
    int extent[6];
    for (int axis = 0; axis < 3; ++axis)
    {
      spacing[axis] = glm::length(glm::dvec3(indexToWorld[axis]));
      extent[2 * axis] = 0;
      extent[2 * axis + 1] = in.Data.view.dims[axis] - 1;
    }
    const double locked = this->SpacingAdjustedSampleDistance(spacing, extent);
    still = locked > 0.0 && std::isfinite(locked) ? locked : still;
  }
  // Interactive frames that adjust: InteractiveSampleDistance, or twice the still distance (and
  // always twice the locked one, as vtkFixedPointVolumeRayCastMapper does).
  const double requested = !interactiveStep ? still
    : (this->InteractiveSampleDistance > 0.0 && !this->LockSampleDistanceToInputSpacing)
    ? this->InteractiveSampleDistance
    : 2.0 * still;
  // No ray through the volume is longer than its diagonal: a step of diagonal / maximum keeps
  // every ray within MaximumSamplesPerRay.
  const double diagonal =
    glm::length(glm::dmat3(indexToWorld) * (in.Data.view.boxHigh() - in.Data.view.boxLow()));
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
  double low = in.Data.scalarRange[0];
  double high = in.Data.scalarRange[1];
  if (this->IsPieceOfWhole())
  {
    // One piece of a larger data set: its own scalar range would give each piece other tables
    // (entries, the gradients' normalisation, the flat-shading threshold), and seams where the
    // pieces meet. The transfer functions' range is the same for every piece (values beyond it
    // clamp to their ends, as the functions themselves do).
    double range[2];
    opacity->GetRange(range);
    double colorRange[2] = { range[0], range[1] };
    if (property->GetColorChannels(0) == 3)
    {
      property->GetRGBTransferFunction(0)->GetRange(colorRange);
    }
    const double lo = std::min(range[0], colorRange[0]);
    const double hi = std::max(range[1], colorRange[1]);
    if (std::isfinite(lo) && std::isfinite(hi) && hi > lo)
    {
      low = lo;
      high = hi;
    }
  }
  std::vector<double> rgb(3 * TransferTableSize);
  std::vector<double> alpha(TransferTableSize);
  hvvtk::sampleColor(property, low, high, TransferTableSize, rgb.data());
  opacity->GetTable(low, high, TransferTableSize, alpha.data());
  // Gradient opacity (composite mode; sampleGradientOpacity).
  const double constantFactor = sampleGradientOpacity(gradientOpacity, in.GradientOpacity);
  for (double& a : alpha)
  {
    a *= constantFactor;
  }
  const std::vector<float> rgbFloat(rgb.begin(), rgb.end());
  const std::vector<float> alphaFloat(alpha.begin(), alpha.end());
  in.Table.build(rgbFloat.data(), alphaFloat.data(), TransferTableSize, low, high, step,
    property->GetScalarOpacityUnitDistance(0));
  // The intensity modes read c(v) and a(v) at single values, a as the property gives it (no
  // step correction), and f' a(v) for the average and additive integrals.
  in.Intensity.build(rgbFloat.data(), alphaFloat.data(), TransferTableSize, low, high,
    property->GetScalarOpacityUnitDistance(0), this->AverageIPScalarRange[0],
    this->AverageIPScalarRange[1]);
  const bool independent = in.Data.components > 1 && property->GetIndependentComponents();
  const char* independentBounds = "with independent components pass 1 bounds the bricks where "
                                  "any component's own opacity is not zero";
  if (independent && this->CullingFunction)
  {
    this->WarnNoEffect("CullingFunction", independentBounds);
  }
  if (independent && this->AlphaTestThreshold > 0.0)
  {
    this->WarnNoEffect("AlphaTestThreshold", independentBounds);
  }
  in.ComponentTables.resize(independent ? in.Data.components : 0);
  in.ComponentIntensity.resize(in.ComponentTables.size());
  for (int c = 0; c < static_cast<int>(in.ComponentTables.size()); ++c)
  {
    // Independent components: each its own colour and opacity over its own range.
    const double* range = in.Data.componentRanges[c];
    hvvtk::sampleColor(property, range[0], range[1], TransferTableSize, rgb.data(), c);
    property->GetScalarOpacity(c)->GetTable(range[0], range[1], TransferTableSize, alpha.data());
    const double factor =
      sampleGradientOpacity(hvvtk::gradientOpacityOf(property, c), in.ComponentGradientOpacity[c]);
    for (double& a : alpha)
    {
      a *= factor;
    }
    const std::vector<float> colorFloat(rgb.begin(), rgb.end());
    const std::vector<float> opacityFloat(alpha.begin(), alpha.end());
    in.ComponentTables[c].build(colorFloat.data(), opacityFloat.data(), TransferTableSize,
      range[0], range[1], step, property->GetScalarOpacityUnitDistance(c));
    in.ComponentIntensity[c].build(colorFloat.data(), opacityFloat.data(), TransferTableSize,
      range[0], range[1], property->GetScalarOpacityUnitDistance(c),
      this->AverageIPScalarRange[0], this->AverageIPScalarRange[1]);
  }
  if (in.Data.components == 2 && !independent)
  {
    // Dependent components: the colour function over component 0's range (the table above gives
    // the opacity of component 1; its colour is not used).
    const double* range = in.Data.componentRanges[0];
    hvvtk::sampleColor(property, range[0], range[1], TransferTableSize, rgb.data());
    const std::vector<float> colorFloat(rgb.begin(), rgb.end());
    const std::vector<float> none(TransferTableSize, 0.0f);
    in.ColorTable.build(colorFloat.data(), none.data(), TransferTableSize, range[0], range[1],
      step, property->GetScalarOpacityUnitDistance(0));
  }

  // The iso values, their colours and opacities (iso-surface mode: pass 1 keeps the bricks that
  // hold one).
  in.IsoValues.clear();
  in.IsoColors.clear();
  in.IsoOpacities.clear();
  for (int i = 0; isoSurface && i < isoValues->GetNumberOfContours(); ++i)
  {
    const double value = isoValues->GetValue(i);
    in.IsoValues.push_back(value);
    double rgbAtIso[3];
    hvvtk::colorAt(property, value, rgbAtIso);
    in.IsoColors.emplace_back(rgbAtIso[0], rgbAtIso[1], rgbAtIso[2]);
    const double alpha = opacity->GetValue(value);
    in.IsoOpacities.push_back(alpha > 0.0 ? static_cast<float>(std::min(alpha, 1.0)) : 0.0f);
  }
  // Where a culling function or an alpha test culls more than the table does: the largest
  // opacity of each value bin of the culling function (the property's scalar opacity unless one
  // is set), its values at the bin's ends and at the nodes inside it (each segment of a
  // vtkPiecewiseFunction is monotonic, midpoints and sharpness included), and over every range of
  // bins. Without either, pass 1 culls exactly what the table makes transparent.
  in.RangeOpacity.clear();
  // (Composite and additive modes: in the others, whether a brick matters is not a question of
  // its opacity, and pass 1 keeps what their exact rules keep.)
  const bool opacityCulls = this->BlendMode == vtkVolumeMapper::COMPOSITE_BLEND ||
    this->BlendMode == vtkVolumeMapper::ADDITIVE_BLEND;
  if (opacityCulls && (this->CullingFunction || this->AlphaTestThreshold > 0.0))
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
  // An edit is a change of the property or the settings, not of the step alone (an interactive
  // frame's step).
  const bool edited = in.TableBuildTime != 0 && tableTime > in.TableBuildTime;
  in.TableBuildTime = tableTime;
  in.TableSampleDistance = step;
  in.VisibilityTableTime = 0; // the step-corrected table changed: classify the bricks again
  return edited;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::ReadSceneDepth(
  vtkOpenGLRenderWindow* renWin, int x, int y, int width, int height, float* depth)
{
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
    glReadPixels(x, y, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    state->PopReadFramebufferBinding();
    ok = glGetError() == GL_NO_ERROR;
  }
  else
  {
    ok = renWin->GetZbufferData(x, y, x + width - 1, y + height - 1, depth) == VTK_OK;
  }
  if (!ok)
  {
    std::fill(depth, depth + static_cast<std::size_t>(width) * height, 1.0f);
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


/**
 * The pixels [first, last] of a viewport axis of `size` pixels whose colour texel `cell` of a ray
 * image of `cells` texels along it reaches when the image is drawn over the viewport with
 * bilinear filtering: texel centres lie at (cell + 1/2) size / cells, and a texel weighs on the
 * pixels whose centres lie within one texel of its own.
 */
void texelSupport(int cell, int cells, int size, int& first, int& last)
{
  const double pixelsPerCell = static_cast<double>(size) / cells;
  first = std::max(0, static_cast<int>(std::floor((cell - 0.5) * pixelsPerCell)));
  last = std::min(size - 1, static_cast<int>(std::ceil((cell + 1.5) * pixelsPerCell)) - 1);
  last = std::max(first, last);
}

/**
 * The scene's depth for a ray image of rayWidth x rayHeight over a viewport of width x height
 * (depth, window depths, bottom-up): each ray takes the nearest depth of the pixels its texel
 * reaches when drawn (texelSupport). A ray therefore never passes behind opaque geometry that
 * covers its centre, and no pixel of that geometry receives colour from behind it through the
 * filtering: near the silhouette of geometry in front of the volume the coarse image holds less
 * of the volume rather than painting it over the geometry. Separable (rows, then columns).
 */
void downsampleSceneDepth(const std::vector<float>& depth, int width, int height, int rayWidth,
  int rayHeight, std::vector<float>& rows, std::vector<float>& out)
{
  rows.resize(static_cast<std::size_t>(rayWidth) * height);
  out.resize(static_cast<std::size_t>(rayWidth) * rayHeight);
  std::vector<int> first(std::max(rayWidth, rayHeight));
  std::vector<int> last(first.size());
  for (int i = 0; i < rayWidth; ++i)
  {
    texelSupport(i, rayWidth, width, first[i], last[i]);
  }
  for (int y = 0; y < height; ++y)
  {
    const float* row = depth.data() + static_cast<std::size_t>(y) * width;
    for (int i = 0; i < rayWidth; ++i)
    {
      rows[static_cast<std::size_t>(y) * rayWidth + i] =
        *std::min_element(row + first[i], row + last[i] + 1);
    }
  }
  for (int j = 0; j < rayHeight; ++j)
  {
    texelSupport(j, rayHeight, height, first[j], last[j]);
  }
  for (int j = 0; j < rayHeight; ++j)
  {
    float* target = out.data() + static_cast<std::size_t>(j) * rayWidth;
    std::copy_n(rows.data() + static_cast<std::size_t>(first[j]) * rayWidth, rayWidth, target);
    for (int y = first[j] + 1; y <= last[j]; ++y)
    {
      const float* source = rows.data() + static_cast<std::size_t>(y) * rayWidth;
      for (int i = 0; i < rayWidth; ++i)
      {
        target[i] = std::min(target[i], source[i]);
      }
    }
  }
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
  // The preview shows the kept region of cropping and clipping planes only.
  in.SlicePass->SetKeptRegion(
    hv::IndexKeptRegion(hvvtk::keptRegion(this, in.Data), hvvtk::indexToWorld(vol, in.Data)), 0.0);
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
      // A slice fragment stands for the ray's slab around it: within the bounds' margin (a
      // slice spacing) along the stack axis and, for the rays the bounds apply to (slope at
      // most 2), twice that across each other axis, at most 3 margins away; it counts where a
      // kept point lies that near (plus a margin for the shader's float rounding).
      const double spacing = in.SlicePass->GetSliceSpacing(stack.axis, stack.view);
      in.SlicePass->SetKeptRegion(
        hv::IndexKeptRegion(hvvtk::keptRegion(this, in.Data), indexToWorld), 3.0 * spacing + 0.01);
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
  this->LastUsedRenderMode = UndefinedRenderMode;
  this->TimeToDraw = 0.0;

  vtkImageData* image = nullptr;
  vtkDataArray* scalars = nullptr;
  std::string problem = findContextProblem(ren ? ren->GetRenderWindow() : nullptr);
  if (problem.empty())
  {
    problem =
      hvvtk::findInputProblem(this, vol, true, image, scalars, this->Internals->VectorScalars);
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

  this->UpdateVolume(image, scalars, hvvtk::opacityComponent(scalars, property));
  double largest = 0.0;
  for (int c = 0; c < in.Data.components; ++c)
  {
    const double* range = in.Data.componentRanges[c];
    largest = std::max({ largest, std::abs(range[0]), std::abs(range[1]) });
  }
  if (!(largest <= std::numeric_limits<float>::max()))
  {
    // The ray caster samples in float: such values would read as infinite.
    vtkErrorMacro(<< "Cannot render: the scalars '"
                  << (scalars->GetName() ? scalars->GetName() : "") << "' reach " << largest
                  << ", beyond the range of float ("
                  << std::numeric_limits<float>::max()
                  << ") in which the ray caster samples: rescale them.");
    return;
  }
  this->CheckShaderProperty(vol);
  // Interactive frames (InteractiveUpdateRate) that adjust their sample distances take the
  // interactive sample distance and an image sample distance fitted to their allocated time.
  const bool interactive = this->IsInteractiveFrame(ren, vol);
  const bool adjust =
    this->InteractiveAdjustSampleDistances ? interactive : this->AutoAdjustSampleDistances != 0;
  const bool edited = this->UpdateTables(property, vol, adjust && interactive);
  this->UpdateBrickVisibility(vol);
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
      this->LastUsedRenderMode = GPURenderMode;
    }
    this->LastTotalTime = hvvtk::secondsSince(frameStart);
    this->LastPreviewSeconds = this->LastTotalTime;
    this->TimeToDraw = this->LastTotalTime;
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
  // The ray image: one ray per imageSampleDistance pixels each way, over the same viewport.
  const double imageSampleDistance = this->ChooseImageSampleDistance(vol, adjust, interactive);
  const int rayWidth = std::max(1, static_cast<int>(width / imageSampleDistance));
  const int rayHeight = std::max(1, static_cast<int>(height / imageSampleDistance));
  const bool scaled = rayWidth != width || rayHeight != height;
  if (problem.empty() && (rayWidth > width || rayHeight > height))
  {
    problem = findViewportProblem(rayWidth, rayHeight);
    if (!problem.empty())
    {
      std::ostringstream s;
      s << "with ImageSampleDistance " << imageSampleDistance << " the ray image is " << rayWidth
        << " x " << rayHeight << " pixels: " << problem;
      problem = s.str();
    }
  }
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot render: " << problem << ".");
    return;
  }
  const std::size_t pixels = static_cast<std::size_t>(rayWidth) * rayHeight;

  hv::RayCastFrame frame;
  frame.volume = in.Data.view;
  frame.indexToWorld = hvvtk::indexToWorld(vol, in.Data);
  frame.worldToNdc = hvvtk::worldToNdc(ren);
  frame.width = rayWidth;
  frame.height = rayHeight;
  frame.table = &in.Table;
  const bool independent = in.Data.components > 1 && property->GetIndependentComponents();
  if (independent)
  {
    frame.componentCount = in.Data.components;
    for (int c = 0; c < in.Data.components; ++c)
    {
      frame.componentVolumes[c] = in.Data.componentViews[c];
      frame.componentTables[c] = &in.ComponentTables[c];
      frame.componentWeights[c] = static_cast<float>(property->GetComponentWeight(c));
      frame.componentGradientOpacity[c] =
        in.ComponentGradientOpacity[c].empty() ? nullptr : &in.ComponentGradientOpacity[c];
      frame.componentUnitDistance[c] = property->GetScalarOpacityUnitDistance(c);
      hv::ShadingParameters& shading = frame.componentShading[c];
      shading.enabled = property->GetShade(c) != 0;
      shading.ambient = static_cast<float>(property->GetAmbient(c));
      shading.diffuse = static_cast<float>(property->GetDiffuse(c));
      shading.specular = static_cast<float>(property->GetSpecular(c));
      shading.specularPower = static_cast<float>(property->GetSpecularPower(c));
      frame.shading.enabled = frame.shading.enabled || shading.enabled; // for the light check
    }
  }
  else if (in.Data.components == 2)
  {
    frame.colorComponents = 1;
    frame.colorVolumes[0] = in.Data.componentViews[0];
    frame.colorTable = &in.ColorTable;
  }
  else if (in.Data.components == 4)
  {
    frame.colorComponents = 3;
    for (int c = 0; c < 3; ++c)
    {
      frame.colorVolumes[c] = in.Data.componentViews[c];
    }
    frame.colorScale = 1.0f / 255.0f;
  }
  frame.shading.enabled = property->GetShade(0) != 0;
  frame.shading.ambient = static_cast<float>(property->GetAmbient(0));
  frame.shading.diffuse = static_cast<float>(property->GetDiffuse(0));
  frame.shading.specular = static_cast<float>(property->GetSpecular(0));
  frame.shading.specularPower = static_cast<float>(property->GetSpecularPower(0));
  frame.sampleDistance = this->LastSampleDistance;
  frame.earlyTerminationOpacity = static_cast<float>(this->EarlyRayTerminationOpacity);
  frame.refinementThreshold = static_cast<float>(this->RefinementThreshold);
  frame.shadingPoints = this->ShadingPointsPerStep;
  frame.tailOpacity = static_cast<float>(this->TailOpacity);
  frame.maxSamplesPerRay = this->MaximumSamplesPerRay;
  frame.threads = this->NumberOfThreads;
  frame.jitter = this->UseJittering != 0;
  frame.isoValues = in.IsoValues.data();
  frame.isoColors = in.IsoColors.data();
  frame.isoOpacities = in.IsoOpacities.data();
  frame.isoCount = static_cast<int>(in.IsoValues.size());
  frame.kept = hvvtk::keptRegion(this, in.Data);
  hvvtk::blendModeOf(this->BlendMode, frame.blendMode);
  frame.intensity = &in.Intensity;
  for (int c = 0; c < static_cast<int>(in.ComponentIntensity.size()) && c < 4; ++c)
  {
    frame.componentIntensity[c] = &in.ComponentIntensity[c];
  }
  if (this->UseEmptySpaceLeaping && independent &&
    in.ComponentLeapVisible.size() == static_cast<std::size_t>(in.Data.components) &&
    in.ComponentBricks.size() + 1 == in.ComponentLeapVisible.size())
  {
    for (int c = 0; c < in.Data.components; ++c)
    {
      frame.componentBricks[c] = c == 0 ? &in.Bricks : &in.ComponentBricks[c - 1];
      frame.componentRangeVisible[c] = in.ComponentLeapVisible[c].data();
    }
  }
  if (this->UseEmptySpaceLeaping && frame.isoCount == 0 && !independent &&
    in.IntensityLeapUseful)
  {
    frame.bricks = &in.Bricks;
    frame.rangeVisible = in.LeapVisible.data();
    if (frame.blendMode == hv::BlendMode::Composite)
    {
      if (in.LeapOccupancyStale)
      {
        in.LeapOccupancy =
          hv::computeFineOccupancy(in.Bricks, in.LeapVisible, this->NumberOfThreads);
        in.LeapOccupancyStale = false;
      }
      frame.fineOccupancy = in.LeapOccupancy.empty() ? nullptr : &in.LeapOccupancy;
    }
  }
  // Every switched-on light of the renderer (one white headlight: the fast headlight shading).
  const hv::Lighting lighting(hvvtk::lightsOf(ren));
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
      // Point extents in the volume's index space: points for point data; for cell data, whose
      // index i is the centre of cell i, point p lies at p - 1/2 (the box's margin).
      const double margin = in.Data.view.boxMargin;
      for (int a = 0; a < 3; ++a)
      {
        const double last = static_cast<double>(input[2 * a + 1] - input[2 * a]);
        auto index = [&](int p) { return double(p - input[2 * a]) - margin; };
        frame.piece.ownedLow[a] = std::min(std::max(index(owned[2 * a]), -margin), last - margin);
        frame.piece.ownedHigh[a] =
          std::min(std::max(index(owned[2 * a + 1]), -margin), last - margin);
        frame.piece.wholeLow[a] = index(all[2 * a]);
        frame.piece.wholeHigh[a] = index(all[2 * a + 1]);
      }
    }
  }

  // Depth of the opaque geometry already in the window: rays end there.
  hvvtk::Clock::time_point start = hvvtk::Clock::now();
  const bool intermix = this->IntermixIntersectingGeometry != 0;
  try
  {
    in.SceneDepth.resize(intermix ? pixels : 0);
    in.ViewportDepth.resize(
      intermix && scaled ? static_cast<std::size_t>(width) * height : 0);
    in.Image.resize(4 * pixels);
  }
  catch (const std::bad_alloc&)
  {
    in.SceneDepth.clear();
    in.ViewportDepth.clear();
    in.Image.clear();
    in.LastImageValid = false;
    vtkErrorMacro(<< "Cannot render: not enough memory for the " << rayWidth << " x "
                  << rayHeight << " frame (" << (20.0 * pixels / (1024.0 * 1024.0))
                  << " MiB of float buffers): render a smaller window.");
    return;
  }
  if (intermix && scaled)
  {
    // At the rays' resolution: each ray stops at the nearest geometry its texel reaches.
    this->ReadSceneDepth(renWin, originX, originY, width, height, in.ViewportDepth.data());
    std::vector<float> rows;
    downsampleSceneDepth(
      in.ViewportDepth, width, height, rayWidth, rayHeight, rows, in.SceneDepth);
  }
  else if (intermix)
  {
    this->ReadSceneDepth(renWin, originX, originY, width, height, in.SceneDepth.data());
  }
  frame.sceneDepth = intermix ? in.SceneDepth.data() : nullptr;
  this->LastReadBackTime += hvvtk::secondsSince(start);

  FrameKey key;
  key.mapperTime = this->GetMTime();
  key.volumeTime = in.VolumeBuildTime;
  key.tableTime = in.TableBuildTime;
  key.indexToWorld = frame.indexToWorld;
  key.worldToNdc = frame.worldToNdc;
  key.width = width;
  key.height = height;
  key.rayWidth = rayWidth;
  key.rayHeight = rayHeight;
  key.sampleDistance = frame.sampleDistance;
  key.shading = frame.shading;
  key.lighting = lighting;
  key.kept = keptRegionKey(frame.kept, frame.indexToWorld);
  // The scene's depth is compared in place (a copy in the key would be a third buffer of it).
  if (this->ReuseUnchangedFrames && in.LastImageValid && key == in.LastKey &&
    in.SceneDepth == in.LastSceneDepth)
  {
    this->LastFrameReused = 1;
  }
  else
  {
    in.LastImageValid = false;
    // Where the view magnifies the volume so much that its slices' clip coordinates exceed what
    // float geometry resolves to a pixel, pass 1 is skipped: rays run entry to exit, the same
    // image the bounds would give.
    // The scalar slices classify by opacity: exact bounds for composite and additive only; for
    // independent components they know component 0 only, and are skipped (pass 1's brick faces
    // bound every component's bricks).
    const bool slicesExact = this->PassOneMode != SCALAR_SLICES ||
      ((frame.blendMode == hv::BlendMode::Composite || frame.blendMode == hv::BlendMode::Additive) &&
        !independent);
    if (this->UsePassOneBounds && slicesExact &&
      passOneResolves(
        frame.worldToNdc * frame.indexToWorld, in.Data.view.dims, std::max(rayWidth, rayHeight)))
    {
      if (!this->RenderPassOne(renWin, ren, vol, rayWidth, rayHeight))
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
    in.LastSceneDepth.assign(in.SceneDepth.begin(), in.SceneDepth.end());
    in.LastImageValid = true;
    in.ImageWidth = rayWidth;
    in.ImageHeight = rayHeight;
  }
  this->LastImageSampleDistance = imageSampleDistance;
  this->LastImageSize[0] = rayWidth;
  this->LastImageSize[1] = rayHeight;

  start = hvvtk::Clock::now();
  const float window = std::abs(this->FinalColorWindow) < 1e-5f
    ? (this->FinalColorWindow < 0.0f ? -1e-5f : 1e-5f)
    : this->FinalColorWindow;
  const float colorScale = 1.0f / window;
  const float colorBias = 0.5f - this->FinalColorLevel / window;
  reportProblem(this,
    in.ImageDisplay->Display(
      renWin, rayWidth, rayHeight, in.Image.data(), scaled, colorScale, colorBias));
  this->LastDisplayTime = hvvtk::secondsSince(start);
  this->LastTotalTime = hvvtk::secondsSince(frameStart);
  this->TimeToDraw = this->LastTotalTime;
  this->LastUsedRenderMode = RayCastRenderMode;
  if (!this->LastFrameReused)
  {
    this->LastRayCastSeconds = this->LastTotalTime;
    this->FullResolutionSeconds[adjust && interactive ? 1 : 0] =
      this->LastTotalTime * imageSampleDistance * imageSampleDistance;
  }
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::IsInteractiveFrame(vtkRenderer* ren, vtkVolume* vol)
{
  // The window asks for interactive frames, or the volume was given less time than an
  // interactive frame (VTK splits 1 / DesiredUpdateRate among the props; level-of-detail
  // applications set it themselves).
  return ren->GetRenderWindow()->GetDesiredUpdateRate() >= this->InteractiveUpdateRate ||
    (this->InteractiveUpdateRate > 0.0 &&
      vol->GetAllocatedRenderTime() < 1.0 / this->InteractiveUpdateRate);
}

//------------------------------------------------------------------------------
double vtkHybridVolumeMapper::ChooseImageSampleDistance(
  vtkVolume* vol, bool adjust, bool interactive)
{
  if (!adjust)
  {
    return this->ImageSampleDistance;
  }
  // vtkFixedPointVolumeRayCastMapper's rule: the time scales with the number of rays, so the
  // frame that fits its allocated time casts full-resolution time / allocated time fewer.
  double required = this->ImageSampleDistance;
  const double fullSeconds = this->FullResolutionSeconds[interactive ? 1 : 0] > 0.0
    ? this->FullResolutionSeconds[interactive ? 1 : 0]
    : this->FullResolutionSeconds[interactive ? 0 : 1];
  const double allocated = vol->GetAllocatedRenderTime();
  if (fullSeconds > 0.0 && allocated > 0.0 && std::isfinite(allocated))
  {
    required = std::max(required, std::sqrt(fullSeconds / allocated));
  }
  return std::min(
    std::max(required, this->MinimumImageSampleDistance), this->MaximumImageSampleDistance);
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::CheckShaderProperty(vtkVolume* vol)
{
  vtkShaderProperty* shaders = vol->GetShaderProperty();
  const bool custom = shaders &&
    (shaders->HasVertexShaderCode() || shaders->HasFragmentShaderCode() ||
      shaders->HasGeometryShaderCode() || shaders->GetNumberOfShaderReplacements() > 0);
  vtkInternals& in = *this->Internals;
  if (custom && in.WarnedShaderProperty != shaders)
  {
    vtkWarningMacro(<< "The volume's vtkShaderProperty holds user shader code or replacements: "
                       "they are not used (this mapper casts its rays on the CPU, and its "
                       "OpenGL passes take no user shaders).");
    in.WarnedShaderProperty = shaders;
  }
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::WarnNoEffect(const char* setting, const char* why)
{
  if (this->Internals->WarnedSettings.insert(setting).second)
  {
    vtkWarningMacro(<< setting << " has no effect on vtkHybridVolumeMapper: " << why << ".");
  }
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::SetRequestedRenderMode(int mode)
{
  if (mode < DefaultRenderMode || mode >= UndefinedRenderMode)
  {
    vtkErrorMacro(<< "SetRequestedRenderMode: " << mode << " is not a render mode of "
                  << "vtkSmartVolumeMapper (0 to 3).");
    return;
  }
  if (mode != DefaultRenderMode)
  {
    this->WarnNoEffect("RequestedRenderMode",
      "it has one method (pass 1 in OpenGL, rays on the CPU), which every mode uses");
  }
  if (this->RequestedRenderMode != mode)
  {
    this->RequestedRenderMode = mode;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
// The accepted settings that have no effect: stored and printed, a warning once if set to a value
// other than the default.
#define hvNoEffectSetter(name, type, defaultValue, why)                                           \
  void vtkHybridVolumeMapper::Set##name(type value)                                               \
  {                                                                                               \
    if (value != (defaultValue))                                                                  \
    {                                                                                             \
      this->WarnNoEffect(#name, why);                                                             \
    }                                                                                             \
    if (this->name != value)                                                                      \
    {                                                                                             \
      this->name = value;                                                                         \
      this->Modified();                                                                           \
    }                                                                                             \
  }
hvNoEffectSetter(MaxMemoryInBytes, vtkIdType, 0,
  "the volume stays in main memory, where the rays read it");
hvNoEffectSetter(MaxMemoryFraction, float, 0.75f,
  "the volume stays in main memory, where the rays read it");
hvNoEffectSetter(UseDepthPass, vtkTypeBool, 0,
  "pass 1 always bounds the rays, losslessly, whatever the depth-pass contour values");
hvNoEffectSetter(GlobalIlluminationReach, float, 0.0f,
  "its optical model is emission-absorption, without scattering");
hvNoEffectSetter(VolumetricScatteringBlending, float, 0.0f,
  "its optical model is emission-absorption, without scattering");
hvNoEffectSetter(InterpolationMode, int, 2,
  "it never resamples the volume (vtkSmartVolumeMapper's low-resolution mode)");
hvNoEffectSetter(LowResMode, int, 0,
  "it never resamples the volume (vtkSmartVolumeMapper's low-resolution mode)");
#undef hvNoEffectSetter

//------------------------------------------------------------------------------
vtkContourValues* vtkHybridVolumeMapper::GetDepthPassContourValues()
{
  return this->Internals->DepthPassContourValues;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeMapper::SetPartitions(unsigned short x, unsigned short y, unsigned short z)
{
  if (x != 1 || y != 1 || z != 1)
  {
    this->WarnNoEffect("Partitions", "the volume is not split into textures");
  }
  if (this->Partitions[0] != x || this->Partitions[1] != y || this->Partitions[2] != z)
  {
    this->Partitions[0] = x;
    this->Partitions[1] = y;
    this->Partitions[2] = z;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkHybridVolumeMapper::IsRenderSupported(
  vtkRenderWindow* window, vtkVolumeProperty* vtkNotUsed(property))
{
  auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!glWindow)
  {
    return 0;
  }
  // A window whose context is not made yet reports OpenGL 2.1: probe it instead.
  int major = 0;
  int minor = 0;
  glWindow->GetOpenGLVersion(major, minor);
  if (major < 3)
  {
    return glWindow->SupportsOpenGL() ? 1 : 0;
  }
  return findContextProblem(window).empty() ? 1 : 0;
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeMapper::IsPreviewFrame(
  vtkRenderer* ren, vtkVolume* vol, bool transferFunctionEdited)
{
  // The preview draws composite slices: the intensity modes always cast rays.
  if (this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND &&
    this->BlendMode != vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    return false;
  }
  switch (this->InteractiveMode)
  {
    case INTERACTIVE_ALWAYS_PREVIEW:
      return true;
    case INTERACTIVE_NEVER_PREVIEW:
      return false;
    default:
      {
        const bool interactive = this->IsInteractiveFrame(ren, vol);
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
  auto onOff = [](vtkTypeBool b) { return b ? "On" : "Off"; };
  os << indent << "InteractiveSampleDistance: " << this->InteractiveSampleDistance
     << (this->InteractiveSampleDistance == 0.0 ? " (twice the still distance)" : "") << "\n";
  os << indent << "LockSampleDistanceToInputSpacing: "
     << onOff(this->LockSampleDistanceToInputSpacing) << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "MinimumImageSampleDistance: " << this->MinimumImageSampleDistance << "\n";
  os << indent << "MaximumImageSampleDistance: " << this->MaximumImageSampleDistance << "\n";
  os << indent << "AutoAdjustSampleDistances: " << onOff(this->AutoAdjustSampleDistances) << "\n";
  os << indent << "InteractiveAdjustSampleDistances: "
     << onOff(this->InteractiveAdjustSampleDistances) << "\n";
  os << indent << "UseJittering: " << onOff(this->UseJittering) << "\n";
  os << indent << "IntermixIntersectingGeometry: " << onOff(this->IntermixIntersectingGeometry)
     << "\n";
  os << indent << "FinalColorWindow: " << this->FinalColorWindow << "\n";
  os << indent << "FinalColorLevel: " << this->FinalColorLevel << "\n";
  os << indent << "RequestedRenderMode: " << this->RequestedRenderMode << " (no effect)\n";
  os << indent << "VectorMode: "
     << (this->VectorMode == DISABLED ? "DISABLED"
                                      : this->VectorMode == MAGNITUDE ? "MAGNITUDE" : "COMPONENT")
     << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "LastUsedRenderMode: " << this->LastUsedRenderMode << "\n";
  os << indent << "MaxMemoryInBytes: " << this->MaxMemoryInBytes << " (no effect)\n";
  os << indent << "MaxMemoryFraction: " << this->MaxMemoryFraction << " (no effect)\n";
  os << indent << "UseDepthPass: " << onOff(this->UseDepthPass) << " (no effect)\n";
  os << indent << "GlobalIlluminationReach: " << this->GlobalIlluminationReach
     << " (no effect)\n";
  os << indent << "VolumetricScatteringBlending: " << this->VolumetricScatteringBlending
     << " (no effect)\n";
  os << indent << "InterpolationMode: " << this->InterpolationMode << " (no effect)\n";
  os << indent << "LowResMode: " << this->LowResMode << " (no effect)\n";
  os << indent << "Partitions: " << this->Partitions[0] << " " << this->Partitions[1] << " "
     << this->Partitions[2] << " (no effect)\n";
  os << indent << "LastImageSampleDistance: " << this->LastImageSampleDistance << "\n";
  os << indent << "LastImageSize: " << this->LastImageSize[0] << " x " << this->LastImageSize[1]
     << "\n";
  os << indent << "SliceDistance: " << this->SliceDistance << " voxels\n";
  os << indent << "BrickSize: " << this->BrickSize << " cells\n";
  os << indent << "UseEmptySpaceLeaping: " << (this->UseEmptySpaceLeaping ? "On" : "Off") << "\n";
  os << indent << "UseCellLeaping: " << (this->UseCellLeaping ? "On" : "Off") << "\n";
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
  os << indent << "ShadingPointsPerStep: " << this->ShadingPointsPerStep << "\n";
  os << indent << "TailOpacity: " << this->TailOpacity << "\n";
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
  os << indent << "RayCastKernel: " << this->GetRayCastKernel() << "\n";
}

const char* vtkHybridVolumeMapper::GetRayCastKernel()
{
  return hv::rayCastKernelName(hv::resolveRayCastKernel(hv::RayCastKernel::Automatic));
}

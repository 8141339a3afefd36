// Private to HybridVolume::Rendering: what the mapper and the reference integrator both read from
// a VTK scene (input checks, voxel views, matrices). Not wrapped, not installed.
#ifndef vtkHybridVolumeScene_h
#define vtkHybridVolumeScene_h

#include "hvIntensity.h"
#include "hvKeptRegion.h"
#include "hvLighting.h"
#include "hvVolume.h"

#include <glm/glm.hpp>

#include "vtkDataArray.h"    // For the component copies
#include "vtkSmartPointer.h" // For the component copies

#include <chrono>
#include <string>
#include <vector>

class vtkImageData;
class vtkMatrix4x4;
class vtkPiecewiseFunction;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;
class vtkVolumeProperty;

#include "vtkType.h" // For vtkMTimeType

namespace hvvtk
{
/// VTK's row-major 4x4 matrix as GLM's column-major one.
glm::dmat4 toGlm(const vtkMatrix4x4* m);

/// The core's scalar type of a VTK data type; false where the core cannot read it.
bool scalarTypeOf(int vtkType, hv::ScalarType& type);

/**
 * The one-component scalars of a vector mode (vtkSmartVolumeMapper's VectorMode, which
 * vtkHybridVolumeMapper has too): kept with what they were made from, remade where that changed.
 */
struct DerivedScalars
{
  vtkSmartPointer<vtkDataArray> array;
  vtkDataArray* source = nullptr;
  vtkMTimeType sourceTime = 0;
  int mode = -2;
  int component = -1;
};

/**
 * The scalars rendered for `scalars` under vector mode `mode` (-1 disabled, 0 magnitude,
 * 1 component, as vtkSmartVolumeMapper numbers them): where they have several components, their
 * magnitude (mode 0: the Euclidean norm over the components, in float, double for double data;
 * not finite where a component is not) or, for independent components (mode 1), component
 * `component` alone (clamped to the components), each a one-component array kept in `derived`;
 * `scalars` themselves otherwise (one component, the mode disabled, dependent components in
 * mode 1: VTK renders those as they are).
 */
vtkDataArray* vectorModeScalars(vtkDataArray* scalars, bool independent, int mode, int component,
  DerivedScalars& derived);

/**
 * The first reason why `mapper`'s input cannot be rendered with `volume`'s property, or an empty
 * string; updates the input and returns the image and its scalars. Supported: vtkImageData with
 * finite, non-zero spacing, a finite origin and an invertible direction matrix, and
 * one-component point or cell scalars of any numeric type (scalarTypeOf; the mapper's scalar mode
 * and array selection pick them; cell data needs 2 cells per axis), or 2 to 4 components
 * (dependent or independent, composite blending), composite, maximum, minimum and average
 * intensity and additive blending (and iso-surface blending with at least one iso value, where
 * `allowIsoSurface`; SLICE_BLEND is not supported), finite cropping planes and clipping planes
 * with finite, non-zero normals, 1D transfer functions (RGB or gray colour), gradient opacity
 * (any component) in composite blending, a constant one in the other modes. A
 * vtkHybridVolumeMapper's vector mode applies first (vectorModeScalars, kept in `derived`): the
 * scalars returned are those rendered.
 */
std::string findInputProblem(vtkVolumeMapper* mapper, vtkVolume* volume, bool allowIsoSurface,
  vtkImageData*& image, vtkDataArray*& scalars, DerivedScalars& derived);

/// The core's blend mode of a vtkVolumeMapper blend mode; false for ISOSURFACE_BLEND (the core
/// selects it by its iso values), SLICE_BLEND and unknown modes.
bool blendModeOf(int vtkBlendMode, hv::BlendMode& mode);

/// The voxels of `image` as the core sees them, and where they are.
struct VolumeData
{
  hv::VolumeView view;
  double scalarRange[2] = { 0.0, 1.0 };
  /// Voxel (i, j, k) of the array to data coordinates: origin + D (spacing * (extent start + ijk)),
  /// plus half a cell for cell data (its samples sit at the cell centres).
  glm::dmat4 indexToData{ 1.0 };
  /// The scalars are cell data: view.dims are the image's cells, view.boxMargin 1/2.
  bool cellData = false;
  /// Voxels whose value is NaN or infinite (float and double data, all components);
  /// scalarRange is that of the others.
  long long nonFiniteCount = 0;
  /// Multi-component scalars: each component as a volume of its own (a contiguous copy; the
  /// scalars themselves where there is one component) and its range (of the finite values).
  /// `view` and `scalarRange` are those of mainComponent: the component that gives the opacity,
  /// the gradients and the skipping (the last one of dependent components).
  int components = 1;
  int mainComponent = 0;
  hv::VolumeView componentViews[4];
  double componentRanges[4][2] = { { 0.0, 1.0 }, { 0.0, 1.0 }, { 0.0, 1.0 }, { 0.0, 1.0 } };
  std::vector<vtkSmartPointer<vtkDataArray>> componentCopies;
};
/// The voxels of `image`'s `scalars` (1 to 4 components), `mainComponent` as `view`.
VolumeData describeVolume(vtkImageData* image, vtkDataArray* scalars, int mainComponent = 0);

/// The component that gives the opacity: the last one of dependent components (VTK's
/// definition: 2 components colour by the first, opacity by the second; 4 components RGB and
/// opacity), else the first.
int opacityComponent(vtkDataArray* scalars, vtkVolumeProperty* property);

/// Whether `scalars` (found by findInputProblem) are cell data of `image`: one per cell.
bool isCellData(vtkImageData* image, vtkDataArray* scalars);

/**
 * The mapper's cropping (CroppingRegionPlanes in the image's data coordinates, before the
 * vtkVolume's matrix, and the 27 CroppingRegionFlags) and clipping planes (world coordinates,
 * kept on the side their normal points to) as the core's kept region.
 */
hv::KeptRegion keptRegion(vtkVolumeMapper* mapper, const VolumeData& data);

/// Voxel index space to world (the volume's matrix included).
glm::dmat4 indexToWorld(vtkVolume* volume, const VolumeData& data);

/// World to NDC for the renderer's active camera and tiled aspect (optical model, "Geometry").
glm::dmat4 worldToNdc(vtkRenderer* renderer);

/// The eye depth of world point p, dot(plane, (p, 1)): minus row 2 of the camera's view matrix.
glm::dvec4 eyeDepthPlane(vtkRenderer* renderer);

/**
 * Why the renderer's view or the volume's placement cannot give a meaningful image (a camera or
 * volume matrix that is not finite or not invertible), or an empty string.
 */
std::string findViewProblem(vtkRenderer* renderer, vtkVolume* volume);

/**
 * The property's colour (of `component`) as RGB samples: 3 * count values over [low, high],
 * from its vtkColorTransferFunction or, for a gray property, its gray vtkPiecewiseFunction.
 */
void sampleColor(vtkVolumeProperty* property, double low, double high, int count, double* rgb,
  int component = 0);

/// The colour of the property at one scalar value (RGB or gray).
void colorAt(vtkVolumeProperty* property, double value, double rgb[3]);

/// Modification time of the property's colour function (RGB or gray).
vtkMTimeType colorTime(vtkVolumeProperty* property);

/**
 * The renderer's switched-on lights in world space (optical model, "Lights"): headlights, camera
 * lights (moved with the camera) and scene lights, directional or positional, with their colours
 * times their intensities; positional ones with attenuation, cone and exponent. None switched on:
 * an empty list (only the ambient term remains).
 */
hv::BasicLighting<double> lightsOf(vtkRenderer* renderer);

/// The gradient-opacity function that applies to `component` of the property (set and not
/// disabled), or nullptr.
vtkPiecewiseFunction* gradientOpacityOf(vtkVolumeProperty* property, int component = 0);

/**
 * Whether the gradient-opacity function `f` is the same value everywhere (clamped into [0, 1],
 * returned in `value`): then it only scales the scalar opacity, and no gradient need be taken.
 */
bool isConstantFunction(vtkPiecewiseFunction* f, double& value);

/// Half the smallest voxel edge in world space: the default sample distance.
double halfSmallestSpacing(const glm::dmat4& indexToWorld);

/// The mapper's frame clock, and the seconds since a time point of it.
using Clock = std::chrono::steady_clock;
inline double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}
}

#endif

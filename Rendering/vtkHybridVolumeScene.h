// Private to HybridVolume::Rendering: what the mapper and the reference integrator both read from
// a VTK scene (input checks, voxel views, matrices). Not wrapped, not installed.
#ifndef vtkHybridVolumeScene_h
#define vtkHybridVolumeScene_h

#include "hvKeptRegion.h"
#include "hvLighting.h"
#include "hvVolume.h"

#include <glm/glm.hpp>

#include <chrono>
#include <string>

class vtkDataArray;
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
 * The first reason why `mapper`'s input cannot be rendered with `volume`'s property, or an empty
 * string; updates the input and returns the image and its scalars. Supported: vtkImageData with
 * finite, non-zero spacing, a finite origin and an invertible direction matrix, and
 * one-component point scalars (unsigned char, short, unsigned short, float), composite blending
 * (and iso-surface blending with at least one iso value, where `allowIsoSurface`), finite
 * cropping planes and clipping planes with finite, non-zero normals, 1D transfer functions (RGB
 * or gray colour).
 */
std::string findInputProblem(vtkVolumeMapper* mapper, vtkVolume* volume, bool allowIsoSurface,
  vtkImageData*& image, vtkDataArray*& scalars);

/// The voxels of `image` as the core sees them, and where they are.
struct VolumeData
{
  hv::VolumeView view;
  double scalarRange[2] = { 0.0, 1.0 };
  /// Voxel (i, j, k) of the array to data coordinates: origin + D (spacing * (extent start + ijk)).
  glm::dmat4 indexToData{ 1.0 };
  /// Voxels whose value is NaN or infinite (float data); scalarRange is that of the others.
  long long nonFiniteCount = 0;
};
VolumeData describeVolume(vtkImageData* image, vtkDataArray* scalars);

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
 * The property's colour as RGB samples: 3 * count values over [low, high], from its
 * vtkColorTransferFunction or, for a gray property, its gray vtkPiecewiseFunction.
 */
void sampleColor(vtkVolumeProperty* property, double low, double high, int count, double* rgb);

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

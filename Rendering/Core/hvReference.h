// The reference integrator: the emission-absorption image of ../shared/docs/optical-model.md,
// evaluated so finely that its own discretisation error is negligible.
#ifndef hvReference_h
#define hvReference_h

#include "hvIntensity.h"
#include "hvKeptRegion.h"
#include "hvRenderingCoreModule.h"
#include "hvLighting.h"
#include "hvTransferTable.h"
#include "hvVolume.h"

#include <glm/glm.hpp>

#include <limits>
#include <vector>

namespace hv
{
/// A piecewise-linear function of the scalar value (nodes x ascending), exactly as VTK's
/// transfer functions evaluate with default midpoints and sharpness. Outside the nodes it clamps
/// to the end values, or is 0 where clamping is off.
struct HVRENDERINGCORE_EXPORT PiecewiseLinear
{
  std::vector<double> x;
  std::vector<double> y;
  bool clamp = true;

  double operator()(double v) const;
};

/// One of several independent components: its volume, functions, weight and shading.
struct ReferenceComponent
{
  VolumeView volume;
  PiecewiseLinear red, green, blue, opacity;
  double unitDistance = 1.0;
  double weight = 1.0;
  BasicShading<double> shading;
  double scalarRange[2] = { 0.0, 1.0 };
};

/// Everything one reference image depends on. Pixels are bottom-up, x fastest.
struct ReferenceFrame
{
  VolumeView volume;
  glm::dmat4 indexToWorld{ 1.0 };
  glm::dmat4 worldToNdc{ 1.0 };
  int width = 0;
  int height = 0;
  PiecewiseLinear red, green, blue;     ///< colour transfer function (RGB)
  PiecewiseLinear opacity;              ///< scalar opacity per unitDistance
  double unitDistance = 1.0;            ///< ScalarOpacityUnitDistance, world units
  BasicShading<double> shading;         ///< the property's Shade, Ambient, Diffuse, Specular, power
  BasicLighting<double> lighting;       ///< the renderer's lights (default: a white headlight)
  /// Gradient opacity over |grad f| (scalar units per world unit), clamped to [0, 1], multiplies
  /// the opacity where useGradientOpacity is set.
  PiecewiseLinear gradientOpacity;
  bool useGradientOpacity = false;
  double scalarRange[2] = { 0.0, 1.0 }; ///< for the flat-shading threshold on |grad f|
  glm::dvec3 background{ 0.0 };
  double stepFraction = 1.0 / 16.0; ///< step = smallest world spacing * stepFraction
  int threads = 0;
  const float* sceneDepth = nullptr; ///< window depth of opaque geometry (nullptr: none)
  KeptRegion kept; ///< cropping and clipping planes: the field exists only inside
  /// Blend mode (optical model, "Blend modes"); the intensity modes take no shading. f' (average,
  /// additive) is the scalar normalised by scalarRange.
  BlendMode blendMode = BlendMode::Composite;
  /// AverageIPScalarRange: average mode averages over the part of the ray where f lies in it.
  double averageRange[2] = { -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  /// Dependent components: `volume` is the opacity component; the colour is red, green, blue at
  /// colorVolumes[0] (colorComponents 1: 2 components), or colorVolumes[0..2] times colorScale,
  /// clamped to [0, 1] (3: RGBA data); 0: red, green, blue at `volume`.
  int colorComponents = 0;
  VolumeView colorVolumes[3];
  double colorScale = 1.0 / 255.0;
  /// Independent components (2 to 4; empty: one component, the fields above): at each sample
  /// their extinctions sigma_i = -ln(1 - a_i(v_i)) / u_i and emissions sigma_i c_i (shaded with
  /// their own gradients) add, weighted; `volume` must be component 0's.
  std::vector<ReferenceComponent> components;
};

/**
 * Renders the reference image into `rgb` (3 floats per pixel, linear in [0, 1]): per pixel one ray
 * through its centre from the near to the far plane; samples at t0 + (m + 1/2) d from the entry t0
 * into the bounds, d = stepFraction * smallest spacing (the last, partial step sampled at its own
 * midpoint and weighted by its length; likewise the segments cut by the boundary of the kept
 * region, outside which nothing is sampled); double precision; exact transfer-function evaluation;
 * sample opacity 1 - (1 - a g)^(length / u), g the gradient opacity (1 without); Blinn-Phong
 * under the frame's lights, two-sided, with central differences of one voxel; front-to-back
 * compositing with no early termination and no skipping; C + (1 - A) background. Intensity
 * modes, on the same segments: maximum / minimum intensity take the extremum over the segments'
 * midpoints and the kept pieces' ends, v, and give c(v) a(v) with opacity a(v); additive
 * g = min(1, (1/u) sum of f' a(f) length), average the sum of f' a(f) length over the segments
 * whose midpoint lies in averageRange divided by their total length (none: empty), each grey g
 * with opacity g; then C + (1 - A) background likewise. Returns the step used.
 */
HVRENDERINGCORE_EXPORT double renderReference(const ReferenceFrame& frame, float* rgb);
}

#endif

// The reference integrator: the emission-absorption image of ../shared/docs/optical-model.md,
// evaluated so finely that its own discretisation error is negligible.
#ifndef hvReference_h
#define hvReference_h

#include "hvKeptRegion.h"
#include "hvRenderingCoreModule.h"
#include "hvLighting.h"
#include "hvTransferTable.h"
#include "hvVolume.h"

#include <glm/glm.hpp>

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
};

/**
 * Renders the reference image into `rgb` (3 floats per pixel, linear in [0, 1]): per pixel one ray
 * through its centre from the near to the far plane; samples at t0 + (m + 1/2) d from the entry t0
 * into the bounds, d = stepFraction * smallest spacing (the last, partial step sampled at its own
 * midpoint and weighted by its length; likewise the segments cut by the boundary of the kept
 * region, outside which nothing is sampled); double precision; exact transfer-function evaluation;
 * sample opacity 1 - (1 - a g)^(length / u), g the gradient opacity (1 without); Blinn-Phong
 * under the frame's lights, two-sided, with central differences of one voxel; front-to-back
 * compositing with no early termination and no skipping;
 * C + (1 - A) background. Returns the step used.
 */
HVRENDERINGCORE_EXPORT double renderReference(const ReferenceFrame& frame, float* rgb);
}

#endif

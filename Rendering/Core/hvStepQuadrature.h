// Where a step of the ray is shaded, and how its colour is weighted, given its self-attenuation.
#ifndef hvStepQuadrature_h
#define hvStepQuadrature_h

#include "hvInline.h"
#include "hvRenderingCoreModule.h"

#include <algorithm>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hv
{

/**
 * The light that leaves a step of optical depth tau (opacity alpha = 1 - exp(-tau)) comes from
 * its front more than from its back: a point at fraction u of the step (0 its front, 1 its back)
 * is seen through the material before it, with weight W(u) = tau exp(-tau u) / alpha over [0, 1]
 * (the extinction taken as constant over the step). Pre-integration gives the step's mean colour
 * (each point weighted by its extinction only), so a colour that changes along an opaque step is
 * too much its back's; and shading at the step's middle (or at Gauss points symmetric about it)
 * weighs the back's light as much as the front's.
 *
 * StepNodes holds, for one tau, what W gives: `mean`, its first moment (1/2 for a transparent
 * step, 1/tau for an opaque one), where a step is shaded at one point and what a linear colour
 * is weighted by: c0 + (c1 - c0) mean; and the two-point Gauss rule of W (nodes `front` < `back`,
 * weights `frontWeight` and 1 - frontWeight), exact for a cubic along the step: 1/2 -+ 1/(2
 * sqrt(3)), equal weights, for a transparent step (Gauss-Legendre), and (2 -+ sqrt(2)) / tau,
 * weights (2 +- sqrt(2)) / 4, for an opaque one (Gauss-Laguerre).
 */
struct alignas(16) StepNodes
{
  float mean = 0.5f;
  float front = 0.21132487f; ///< 1/2 - 1/(2 sqrt 3)
  float back = 0.78867513f;  ///< 1/2 + 1/(2 sqrt 3)
  float frontWeight = 0.5f;

  /// The rule for the weight W of optical depth tau >= 0, computed in double precision (the
  /// moments of W by their series below tau = 2, by recursion above).
  HVRENDERINGCORE_EXPORT static StepNodes exact(double tau);
};

/// StepNodes for any optical depth in a few operations: a table over tau in [0, Range] (linear
/// interpolation; within 2e-5 of StepNodes::exact) and Gauss-Laguerre's nodes beyond (W then
/// ends where exp(-Range) is below a float's resolution).
class HVRENDERINGCORE_EXPORT StepQuadrature
{
public:
  static constexpr int PerUnit = 16;
  static constexpr int Range = 32;
  /// Below this depth a step may be taken as transparent (StepNodes()): its weighing would move
  /// what it adds to the pixel by about tau^2 / 12 of its colour's change along it, below 1e-7.
  static constexpr double Negligible = 1e-3;

  /// The one table (built at the first call; thread-safe).
  static const StepQuadrature& instance();

  /// StepNodes for optical depth tau (a depth that is not a number, or not above 0, gives the
  /// transparent step's rule).
  HV_ALWAYS_INLINE StepNodes operator()(double tau) const
  {
    if (!(tau > 0.0))
    {
      return StepNodes();
    }
    if (tau < Range)
    {
      const double x = tau * PerUnit;
      const int i = std::min(static_cast<int>(x), Range * PerUnit - 1);
      const float w = static_cast<float>(x - i);
      const StepNodes& a = this->Nodes[i];
      const StepNodes& b = this->Nodes[i + 1];
#if defined(__SSE2__)
      // The four members at once (StepNodes is four floats).
      const __m128 p = _mm_loadu_ps(&a.mean);
      const __m128 q = _mm_loadu_ps(&b.mean);
      StepNodes r;
      _mm_storeu_ps(&r.mean, _mm_add_ps(p, _mm_mul_ps(_mm_set1_ps(w), _mm_sub_ps(q, p))));
      return r;
#else
      auto lerp = [w](float p, float q) HV_ALWAYS_INLINE { return p + w * (q - p); };
      return { lerp(a.mean, b.mean), lerp(a.front, b.front), lerp(a.back, b.back),
        lerp(a.frontWeight, b.frontWeight) };
#endif
    }
    const float inverse = static_cast<float>(1.0 / tau);
    return { inverse, 0.58578644f * inverse, 3.41421356f * inverse, 0.85355339f };
  }

private:
  StepQuadrature();
  StepNodes Nodes[Range * PerUnit + 1];
};

} // namespace hv

#endif

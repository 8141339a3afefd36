// Transfer-function tables, shading and front-to-back compositing (paper section 3.2).
#ifndef hvTransferTable_h
#define hvTransferTable_h

#include "hvInline.h"
#include "hvRenderingCoreModule.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

// SSE2 (every x86-64 CPU) for the colour correction; the x86-64-v3 kernel's AVX2 helpers where
// hvInline.h says they are compiled.
#if defined(__SSE2__) || defined(_M_X64)
#define HV_TRANSFER_TABLE_SSE2 1
#include <emmintrin.h>
#else
#define HV_TRANSFER_TABLE_SSE2 0
#endif
#if HV_AVX2 && HV_TRANSFER_TABLE_SSE2
#define HV_TRANSFER_TABLE_AVX2 1
#include <immintrin.h>
#else
#define HV_TRANSFER_TABLE_AVX2 0
#endif

namespace hv
{
/// Opacity of a step of length `step` for a material whose slab of thickness `unitDistance` has
/// opacity `opacity`: 1 - (1 - a)^(step / unit), exact for constant extinction over the step.
HVRENDERINGCORE_EXPORT double correctOpacity(double opacity, double step, double unitDistance);

/**
 * The opacity 1 - exp(-d) of an optical depth d >= 0 (NaN stays NaN), within about 1e-9 relative
 * of -std::expm1(-d): enough for the float opacity it becomes, and inline (no libm call: this is
 * once per visible step). -d = k ln 2 + r with |r| <= ln(2) / 2; expm1(r) by its Taylor series to
 * r^9 (remainder below 3e-10 relative); exp(-d) - 1 = 2^k expm1(r) + (2^k - 1), without
 * cancellation for k < 0 (the result is then beyond 0.29 in magnitude). The series is summed in
 * Estrin's order (pairs of terms, combined by r^2, r^4, r^8): four dependent products deep
 * instead of Horner's nine.
 */
HV_ALWAYS_INLINE inline double opacityOfDepth(double d)
{
  if (!(d < 40.0))
  {
    return d >= 40.0 ? 1.0 : d; // exp(-40) is below half a double ulp of 1; NaN stays NaN
  }
  const double y = -d;
  // k = round(y / ln 2) by the 1.5 * 2^52 trick (|y / ln 2| < 58: exact).
  const double magic = 6755399441055744.0;
  const double k = (y * 1.4426950408889634 + magic) - magic;
  const double r = (y - k * 6.93147180369123816490e-01) - k * 1.90821492927058770002e-10;
  // expm1(r) / r = sum of r^i / (i + 1)!, i = 0..8.
  const double r2 = r * r;
  const double r4 = r2 * r2;
  const double low = (1.0 + r * 0.5) + r2 * (1.0 / 6 + r * (1.0 / 24));
  const double high = (1.0 / 120 + r * (1.0 / 720)) + r2 * (1.0 / 5040 + r * (1.0 / 40320));
  const double p = r * ((low + r4 * high) + (r4 * r4) * (1.0 / 362880));
  if (k == 0.0)
  {
    return -p;
  }
  // 2^k from its exponent bits (k in [-58, 0]).
  const long long bits = static_cast<long long>(k + 1023.0) << 52;
  double scale;
  static_assert(sizeof(scale) == sizeof(bits), "double is 64 bits");
  std::memcpy(&scale, &bits, sizeof(scale));
  return -(scale * p + (scale - 1.0));
}

/**
 * Post-classification table: colour and step-corrected opacity sampled uniformly over the scalar
 * range [low, high], linearly interpolated between entries. Values outside the range clamp, as
 * VTK's transfer functions do by default; a value that is not finite (NaN, +-Inf) is transparent
 * (optical model, "Non-finite voxels").
 *
 * It also holds the running integrals of the extinction over the scalar value, from which a step
 * whose scalar varies linearly between two samples is integrated exactly (pre-integrated
 * classification, Engel et al. 2001, without self-attenuation inside the step): thin features of
 * the transfer function between two samples are not lost.
 */
class HVRENDERINGCORE_EXPORT TransferTable
{
public:
  /// rgb: 3 * size values, opacity: size values (per unitDistance, clamped to [0, 1 - 1e-6]),
  /// both sampled at low + i (high - low) / (size - 1). `step` is the sample distance in the same
  /// units as unitDistance. A size below 1 or a range that is not finite leaves the table empty
  /// (castRays then draws nothing); NaN entries are transparent and black.
  void build(const float* rgb, const float* opacity, int size, double low, double high, double step,
    double unitDistance);

  bool empty() const { return this->Entries.empty(); }
  double low() const { return this->Low; }
  double high() const { return this->High; }
  double step() const { return this->Step; }

  /// Table coordinate of scalar v in [0, size - 1] (clamped), or -1 where v is not finite.
  HV_ALWAYS_INLINE float coordinate(float v) const
  {
    if (!(std::abs(v) <= std::numeric_limits<float>::max()))
    {
      return -1.0f;
    }
    return std::min(std::max((v - this->Offset) * this->Scale, 0.0f), this->LastIndex);
  }

  /// rgb colour and step opacity at table coordinate x (>= 0).
  HV_ALWAYS_INLINE glm::vec4 entry(float x) const
  {
    const int i = std::min(static_cast<int>(x), this->LastCell);
    const float w = x - static_cast<float>(i);
    return this->Entries[i] + w * (this->Entries[i + 1] - this->Entries[i]);
  }

  /// The step opacity of entry(x) alone (the same bits as entry(x).a), for the tests that need
  /// no colour.
  HV_ALWAYS_INLINE float opacity(float x) const
  {
    const int i = std::min(static_cast<int>(x), this->LastCell);
    const float w = x - static_cast<float>(i);
    const float a0 = this->Entries[i].a;
    return a0 + w * (this->Entries[i + 1].a - a0);
  }

  /// rgb colour and step opacity at scalar value v; zero where v is not finite.
  glm::vec4 lookup(float v) const
  {
    const float x = this->coordinate(v);
    return x < 0.0f ? glm::vec4(0.0f) : this->entry(x);
  }

  /// The run of extinction-free cells that holds table coordinate x >= 0 (a cell: [i, i + 1]
  /// between two entries, both without extinction; a run: consecutive such cells), -1 where x's
  /// cell has extinction. The extinction integral is constant over a run and no step between
  /// two values of one run adds anything: equal runs (>= 0) say a step is transparent.
  HV_ALWAYS_INLINE int transparentRun(float x) const
  {
    return this->Runs[std::min(static_cast<int>(x), this->LastCell)];
  }

  /// extinctionIntegral(x) (x >= 0), bit for bit, where transparentRun(x) is `run`: over a
  /// run it is the run's constant (the formula adds exactly zero to its first term there).
  HV_ALWAYS_INLINE double extinctionIntegral(float x, int run) const
  {
    if (run >= 0)
    {
      return this->ExtinctionNodes[std::min(static_cast<int>(x), this->LastCell)].sum;
    }
    return this->extinctionIntegral(x);
  }

  /// Integral of the extinction (per world unit) over the table coordinate, from 0 to x >= 0.
  HV_ALWAYS_INLINE double extinctionIntegral(float x) const
  {
    const int i = std::min(static_cast<int>(x), this->LastCell);
    const double w = static_cast<double>(x) - i;
    const ExtinctionNode& n = this->ExtinctionNodes[i];
    return n.sum + w * (n.sigma + 0.5 * w * n.dSigma);
  }

  /**
   * A step of world length `length` whose scalar runs linearly from table coordinate x0 to x1
   * (both >= 0), given their extinction integrals e0 and e1: its colour (the extinction-weighted
   * mean over the step, not premultiplied) and opacity 1 - exp(-integral of the extinction).
   * Exact for a piecewise-linear extinction (up to the table's resolution).
   */
  HV_ALWAYS_INLINE glm::vec4 integrate(
    float x0, float x1, double e0, double e1, double length) const
  {
    double depth;
    return this->integrate(x0, x1, e0, e1, length, depth);
  }

  /// integrate(), also giving the step's optical depth (0 where its opacity is 0).
  HV_ALWAYS_INLINE glm::vec4 integrate(
    float x0, float x1, double e0, double e1, double length, double& depth) const
  {
    float alpha;
    if (!this->integrateOpacity(x0, x1, e0, e1, length, alpha, depth))
    {
      return glm::vec4(0.0f);
    }
    return glm::vec4(this->meanColor(x0, x1, e0, e1), alpha);
  }

  /// integrate()'s opacity alone: false where the step has no extinction (integrate() gives 0:
  /// depth 0), else its opacity (alpha, as integrate()'s) and optical depth. meanColor gives the
  /// rest, so that a caller skips the colour of a step whose opacity rounds to 0.
  HV_ALWAYS_INLINE bool integrateOpacity(float x0, float x1, double e0, double e1, double length,
    float& alpha, double& depth) const
  {
    depth = 0.0;
    alpha = 0.0f;
    const double dx = static_cast<double>(x1) - x0;
    if (nearlyConstant(dx))
    {
      // Nearly constant over the step: the value in its middle.
      const float xm = 0.5f * (x0 + x1);
      const int i = std::min(static_cast<int>(xm), this->LastCell);
      const double w = static_cast<double>(xm) - i;
      const ExtinctionNode& n = this->ExtinctionNodes[i];
      const double sigma = n.sigma + w * n.dSigma;
      if (!(sigma > 0.0))
      {
        return false;
      }
      depth = sigma * length;
      alpha = static_cast<float>(opacityOfDepth(depth));
      return true;
    }
    const double extinction = e1 - e0; // same sign as dx
    const double opticalDepth = extinction / dx * length;
    if (!(opticalDepth > 0.0))
    {
      return false;
    }
    depth = opticalDepth;
    alpha = static_cast<float>(opacityOfDepth(opticalDepth));
    return true;
  }

  /// integrate()'s colour of a step that integrateOpacity says has extinction: the emission over
  /// the extinction, channel by channel with one reciprocal (GCC calls glm's operators out of line
  /// from the ray caster's loop), or the colour in its middle where it is nearly constant.
  HV_ALWAYS_INLINE glm::vec3 meanColor(float x0, float x1, double e0, double e1) const
  {
    if (nearlyConstant(static_cast<double>(x1) - x0))
    {
      return glm::vec3(this->entry(0.5f * (x0 + x1)));
    }
    const double inverse = 1.0 / (e1 - e0);
    const glm::dvec3 e0Emission = this->emissionIntegral(x0);
    const glm::dvec3 e1Emission = this->emissionIntegral(x1);
    auto channel = [inverse](double from, double to) HV_ALWAYS_INLINE
    { return static_cast<float>(std::min(std::max((to - from) * inverse, 0.0), 1.0)); };
    return glm::vec3(channel(e0Emission.x, e1Emission.x), channel(e0Emission.y, e1Emission.y),
      channel(e0Emission.z, e1Emission.z));
  }

#if HV_TRANSFER_TABLE_AVX2
  /// meanColor with AVX2 and FMA (the x86-64-v3 kernel's; callers compiled for AVX2 only): the
  /// two emission integrals' three channels in the lanes of one register each, within a double
  /// rounding of meanColor's (FMA rounds once where meanColor may round twice). The node loads
  /// are masked: nothing past a node is read.
  HV_ALWAYS_INLINE HV_TARGET_AVX2 glm::vec3 meanColorAvx2(
    float x0, float x1, double e0, double e1) const
  {
    if (nearlyConstant(static_cast<double>(x1) - x0))
    {
      return glm::vec3(this->entry(0.5f * (x0 + x1)));
    }
    const __m256d inverse = _mm256_set1_pd(1.0 / (e1 - e0));
    const __m256d from = this->emissionIntegralAvx2(x0);
    const __m256d to = this->emissionIntegralAvx2(x1);
    const __m256d mean = _mm256_min_pd(_mm256_set1_pd(1.0),
      _mm256_max_pd(_mm256_setzero_pd(), _mm256_mul_pd(_mm256_sub_pd(to, from), inverse)));
    float rgb[4];
    _mm_storeu_ps(rgb, _mm256_cvtpd_ps(mean));
    return glm::vec3(rgb[0], rgb[1], rgb[2]);
  }
#endif

#if HV_TRANSFER_TABLE_SSE2
  /// clamp(mean + shift (entry(x1) - entry(x0)), 0, 1) channel by channel: a step's colour
  /// corrected for its self-attenuation (the ray caster's). Both entries' interpolations and the
  /// correction in the lanes of one register, with the scalar formula's operations.
  HV_ALWAYS_INLINE glm::vec3 shiftedColor(
    float x0, float x1, const glm::vec3& mean, float shift) const
  {
    const __m128 c0 = this->entrySse2(x0);
    const __m128 c1 = this->entrySse2(x1);
    const __m128 shifted = _mm_add_ps(_mm_set_ps(0.0f, mean.z, mean.y, mean.x),
      _mm_mul_ps(_mm_set1_ps(shift), _mm_sub_ps(c1, c0)));
    // _mm_max_ps(0, v) and _mm_min_ps(1, v): std::max(v, 0) and std::min(v, 1) exactly.
    float rgb[4];
    _mm_storeu_ps(
      rgb, _mm_min_ps(_mm_set1_ps(1.0f), _mm_max_ps(_mm_setzero_ps(), shifted)));
    return glm::vec3(rgb[0], rgb[1], rgb[2]);
  }
#else
  HV_ALWAYS_INLINE glm::vec3 shiftedColor(
    float x0, float x1, const glm::vec3& mean, float shift) const
  {
    const glm::vec4 c0 = this->entry(x0);
    const glm::vec4 c1 = this->entry(x1);
    auto channel = [shift](float m, float from, float to) HV_ALWAYS_INLINE
    { return std::min(std::max(m + shift * (to - from), 0.0f), 1.0f); };
    return glm::vec3(
      channel(mean.x, c0.r, c1.r), channel(mean.y, c0.g, c1.g), channel(mean.z, c0.b, c1.b));
  }
#endif

  /// True where no table coordinate between x0 and x1 (clamped to the table) has any
  /// extinction: a step whose two end values lie there adds nothing, however it is integrated.
  /// O(1) (a running count of the entries with extinction).
  bool transparentBetween(float x0, float x1) const;

private:
  /// What the extinction integral reads at entry i, in one place: the running integral up to i,
  /// the extinction at i and its change to entry i + 1 (zero at the last entry).
  struct alignas(32) ExtinctionNode // 32 bytes, aligned: a node never straddles two cache lines
  {
    double sum = 0.0;
    double sigma = 0.0; ///< per world unit
    double dSigma = 0.0;
  };
  /// What integrate() reads of the emission (extinction times colour) at entry i: its running
  /// integral up to i, its value at i and its change to entry i + 1.
  struct EmissionNode
  {
    glm::dvec3 sum{ 0.0 };
    glm::dvec3 q{ 0.0 };
    glm::dvec3 dq{ 0.0 };
  };
  static_assert(sizeof(EmissionNode) == 9 * sizeof(double) && sizeof(glm::vec4) == 4 * sizeof(float),
    "the SIMD loads read a node's nine doubles and an entry's four floats in a row");

  /// Where integrate() takes a step's scalar as constant (the value in its middle).
  HV_ALWAYS_INLINE static bool nearlyConstant(double dx) { return std::abs(dx) < 1e-3; }

#if HV_TRANSFER_TABLE_SSE2
  /// entry(x) in the lanes of one register: the same operations, the same bits.
  HV_ALWAYS_INLINE __m128 entrySse2(float x) const
  {
    const int i = std::min(static_cast<int>(x), this->LastCell);
    const __m128 w = _mm_set1_ps(x - static_cast<float>(i));
    const float* e = &this->Entries[i].r;
    const __m128 a = _mm_loadu_ps(e);
    return _mm_add_ps(a, _mm_mul_ps(w, _mm_sub_ps(_mm_loadu_ps(e + 4), a)));
  }
#endif

#if HV_TRANSFER_TABLE_AVX2
  /// emissionIntegral(x) in lanes 0-2 (lane 3 zero), with FMA: sum + w (q + (0.5 w) dq).
  HV_ALWAYS_INLINE HV_TARGET_AVX2 __m256d emissionIntegralAvx2(float x) const
  {
    const int i = std::min(static_cast<int>(x), this->LastCell);
    const double w = static_cast<double>(x) - i;
    const double* n = &this->EmissionNodes[i].sum.x;
    const __m256i three = _mm256_set_epi64x(0, -1, -1, -1);
    const __m256d sum = _mm256_maskload_pd(n, three);
    const __m256d q = _mm256_maskload_pd(n + 3, three);
    const __m256d dq = _mm256_maskload_pd(n + 6, three);
    const __m256d wv = _mm256_set1_pd(w);
    return _mm256_fmadd_pd(wv, _mm256_fmadd_pd(_mm256_set1_pd(0.5 * w), dq, q), sum);
  }
#endif

  /// Integral of the emission from entry 0 to table coordinate x >= 0 (channel by channel:
  /// GCC calls glm's operators out of line from the ray caster's loop).
  HV_ALWAYS_INLINE glm::dvec3 emissionIntegral(float x) const
  {
    const int i = std::min(static_cast<int>(x), this->LastCell);
    const double w = static_cast<double>(x) - i;
    const EmissionNode& n = this->EmissionNodes[i];
    auto channel = [w](double sum, double q, double dq) HV_ALWAYS_INLINE
    { return sum + w * (q + 0.5 * w * dq); };
    return glm::dvec3(channel(n.sum.x, n.q.x, n.dq.x), channel(n.sum.y, n.q.y, n.dq.y),
      channel(n.sum.z, n.q.z, n.dq.z));
  }

  std::vector<glm::vec4> Entries;
  std::vector<ExtinctionNode> ExtinctionNodes;
  std::vector<EmissionNode> EmissionNodes;
  std::vector<int> ExtinctCount; ///< entries with extinction > 0 among [0, i)
  std::vector<int> Runs;         ///< per cell: its run of extinction-free cells, or -1
  double Low = 0.0;
  double High = 1.0;
  double Step = 1.0;
  float Offset = 0.0f;
  float Scale = 1.0f;
  float LastIndex = 1.0f;
  int LastCell = 0;
};

/// Phong parameters of a vtkVolumeProperty, in the precision of the renderer that uses them
/// (float for the ray caster, double for the reference integrator).
template <typename Real>
struct BasicShading
{
  bool enabled = false;
  Real ambient = Real(0.1);
  Real diffuse = Real(0.7);
  Real specular = Real(0.2);
  Real specularPower = Real(10);
  /// Where specularPower is a whole number in [0, 64], it (set by the ray caster: see
  /// integerSpecularPower); -1 otherwise. shadeHeadlight then raises to it by repeated squaring,
  /// within a few float roundings of std::pow and several times as fast.
  int integerPower = -1;
};

/// specularPower as a whole number in [0, 64], or -1.
template <typename Real>
int integerSpecularPower(Real specularPower)
{
  return specularPower >= Real(0) && specularPower <= Real(64) &&
      std::floor(specularPower) == specularPower
    ? static_cast<int>(specularPower)
    : -1;
}

/// x^n for a whole n >= 0 by repeated squaring.
template <typename Real>
HV_ALWAYS_INLINE inline Real integerPow(Real x, int n)
{
  Real result = Real(1);
  while (n > 0)
  {
    if (n & 1)
    {
      result *= x;
    }
    x *= x;
    n >>= 1;
  }
  return result;
}
using ShadingParameters = BasicShading<float>;

/// |v|, glm::length's bits (the same sum, then the root), written out so that it inlines.
template <typename Real>
HV_ALWAYS_INLINE inline Real lengthOf(const glm::vec<3, Real>& v)
{
  return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

/// a . b, glm::dot's bits (the same sum), written out so that it inlines.
template <typename Real>
HV_ALWAYS_INLINE inline Real dotOf(const glm::vec<3, Real>& a, const glm::vec<3, Real>& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

/// Each channel of v clamped to [0, 1] (glm::clamp's bits, written out so that it inlines).
template <typename Real>
HV_ALWAYS_INLINE inline glm::vec<3, Real> clampUnit(const glm::vec<3, Real>& v)
{
  return glm::vec<3, Real>(std::min(std::max(v.x, Real(0)), Real(1)),
    std::min(std::max(v.y, Real(0)), Real(1)), std::min(std::max(v.z, Real(0)), Real(1)));
}

/**
 * Shaded colour under a white headlight: light, eye and halfway vectors all point back along the
 * ray, so |n.l| = |n.h| = nDotL (two-sided). c (ka + kd |n.l|) + ks |n.h|^p, clamped to [0,1].
 */
template <typename Real>
HV_ALWAYS_INLINE inline glm::vec<3, Real> shadeHeadlight(
  const glm::vec<3, Real>& color, Real nDotL, const BasicShading<Real>& s)
{
  const Real specular = s.specular > Real(0)
    ? s.specular *
      (s.integerPower >= 0 ? integerPow(nDotL, s.integerPower) : std::pow(nDotL, s.specularPower))
    : Real(0);
  // (Channel by channel, glm's bits: GCC calls glm's operators out of line from the ray caster.)
  const Real factor = s.ambient + s.diffuse * nDotL;
  return clampUnit(glm::vec<3, Real>(
    color.x * factor + specular, color.y * factor + specular, color.z * factor + specular));
}

/// The mean of shadeHeadlight at nDotL0 and at nDotL1 weighted by weight0 and 1 - weight0: both
/// powers in one loop (the two shading points of a step; their chains of products overlap).
template <typename Real>
HV_ALWAYS_INLINE inline glm::vec<3, Real> shadeHeadlightMean(const glm::vec<3, Real>& color,
  Real nDotL0, Real nDotL1, Real weight0, const BasicShading<Real>& s)
{
  Real specular0 = Real(0);
  Real specular1 = Real(0);
  if (s.specular > Real(0))
  {
    if (s.integerPower >= 0)
    {
      Real x0 = nDotL0;
      Real x1 = nDotL1;
      Real power0 = Real(1);
      Real power1 = Real(1);
      for (int n = s.integerPower; n > 0; n >>= 1)
      {
        if (n & 1)
        {
          power0 *= x0;
          power1 *= x1;
        }
        x0 *= x0;
        x1 *= x1;
      }
      specular0 = s.specular * power0;
      specular1 = s.specular * power1;
    }
    else
    {
      specular0 = s.specular * std::pow(nDotL0, s.specularPower);
      specular1 = s.specular * std::pow(nDotL1, s.specularPower);
    }
  }
  // Channel by channel, the operations of shadeHeadlight's glm expression (GCC calls glm's
  // operators out of line from the large loop).
  const Real light0 = s.ambient + s.diffuse * nDotL0;
  const Real light1 = s.ambient + s.diffuse * nDotL1;
  auto unit = [](Real v) HV_ALWAYS_INLINE { return std::min(std::max(v, Real(0)), Real(1)); };
  const Real weight1 = Real(1) - weight0;
  auto channel = [&](Real c) HV_ALWAYS_INLINE
  { return weight0 * unit(c * light0 + specular0) + weight1 * unit(c * light1 + specular1); };
  return glm::vec<3, Real>(channel(color.x), channel(color.y), channel(color.z));
}

/// Colour of a sample where the gradient vanishes: ambient plus full diffuse, no specular.
template <typename Real>
HV_ALWAYS_INLINE inline glm::vec<3, Real> shadeFlat(
  const glm::vec<3, Real>& color, const BasicShading<Real>& s)
{
  return clampUnit(color * (s.ambient + s.diffuse));
}

/// Front-to-back compositing of opacity-weighted colours (section 3.2):
/// C += (1 - A) alpha c, A += (1 - A) alpha.
template <typename Real>
struct BasicAccumulator
{
  glm::vec<3, Real> color{ Real(0) };
  Real alpha = Real(0);

  HV_ALWAYS_INLINE void add(const glm::vec<3, Real>& sampleColor, Real sampleAlpha)
  {
    const Real weight = (Real(1) - this->alpha) * sampleAlpha;
    // (Channel by channel: GCC calls glm's operators out of line from the ray caster's loop.)
    this->color.x += weight * sampleColor.x;
    this->color.y += weight * sampleColor.y;
    this->color.z += weight * sampleColor.z;
    this->alpha += weight;
  }
};
using Accumulator = BasicAccumulator<float>;
}

#endif

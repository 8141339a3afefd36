// The renderer's lights and the gradient-opacity function: what shading and opacity read besides
// the transfer functions (optical model, "Lights" and "Classification").
#ifndef hvLighting_h
#define hvLighting_h

#include "hvTransferTable.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hv
{
/**
 * One switched-on light of the scene in world space, as vtkLight defines it: a headlight (at the
 * camera: the light and eye vectors are the same), a directional light (from its position towards
 * its focal point, at infinity) or a positional light (at its position, attenuated by
 * 1 / (a0 + a1 d + a2 d^2) over the distance d, and inside its cone of half-angle acos(coneCos),
 * where coneCos > -1, weighted by cos(angle to the axis)^exponent).
 */
template <typename Real>
struct BasicLight
{
  using Vec = glm::vec<3, Real>;
  enum class Kind
  {
    Headlight,
    Directional,
    Positional
  };
  Kind kind = Kind::Headlight;
  Vec toLight{ Real(0), Real(0), Real(1) }; ///< directional: unit vector towards the light
  Vec position{ Real(0) };                  ///< positional
  Vec axis{ Real(0), Real(0), Real(-1) };   ///< positional: unit direction it shines along
  Vec diffuse{ Real(1) };                   ///< diffuse colour times intensity
  Vec specular{ Real(1) };                  ///< specular colour times intensity
  Vec attenuation{ Real(1), Real(0), Real(0) };
  Real coneCos = Real(-1); ///< cosine of the cone's half-angle; -1: no cone (>= 90 degrees)
  Real exponent = Real(1);

  BasicLight() = default;
  /// The same light in another precision.
  template <typename Other>
  explicit BasicLight(const BasicLight<Other>& o)
    : kind(static_cast<Kind>(o.kind))
    , toLight(o.toLight)
    , position(o.position)
    , axis(o.axis)
    , diffuse(o.diffuse)
    , specular(o.specular)
    , attenuation(o.attenuation)
    , coneCos(static_cast<Real>(o.coneCos))
    , exponent(static_cast<Real>(o.exponent))
  {
  }

  /**
   * Whether this light reaches world point x, the unit vector l from x towards it (e the unit
   * vector to the eye, the headlight's), and its attenuation there (distance and cone, for a
   * positional light; 1 otherwise).
   */
  bool reaches(const Vec& x, const Vec& e, Vec& l, Real& attenuation) const
  {
    l = e;
    attenuation = Real(1);
    if (this->kind == Kind::Directional)
    {
      l = this->toLight;
    }
    else if (this->kind == Kind::Positional)
    {
      const Vec d = this->position - x;
      const Real distance = glm::length(d);
      if (!(distance > Real(0)))
      {
        return false;
      }
      l = d / distance;
      const Real denominator = this->attenuation.x +
        distance * (this->attenuation.y + distance * this->attenuation.z);
      attenuation = denominator > Real(0) ? Real(1) / denominator : Real(0);
      if (this->coneCos > Real(-1))
      {
        const Real spot = glm::dot(-l, this->axis);
        attenuation =
          spot >= this->coneCos ? attenuation * std::pow(spot, this->exponent) : Real(0);
      }
    }
    return attenuation > Real(0);
  }

  /// The white headlight of intensity 1 that the optical model shades with by default.
  bool isWhiteHeadlight() const
  {
    return this->kind == Kind::Headlight && this->diffuse == Vec(Real(1)) &&
      this->specular == Vec(Real(1));
  }
};
using Light = BasicLight<float>;

/// The lights a frame shades with: one white headlight unless set (optical model, "Shading").
template <typename Real>
struct BasicLighting
{
  std::vector<BasicLight<Real>> lights{ BasicLight<Real>() };

  BasicLighting() = default;
  /// The same lights in another precision.
  template <typename Other>
  explicit BasicLighting(const BasicLighting<Other>& o)
    : lights(o.lights.begin(), o.lights.end())
  {
  }

  /// One white headlight of intensity 1: the fast, two-vector shading of shadeHeadlight applies.
  bool oneWhiteHeadlight() const
  {
    return this->lights.size() == 1 && this->lights[0].isWhiteHeadlight();
  }
  bool needsPosition() const
  {
    return std::any_of(this->lights.begin(), this->lights.end(),
      [](const BasicLight<Real>& l) { return l.kind == BasicLight<Real>::Kind::Positional; });
  }
};
using Lighting = BasicLighting<float>;

/**
 * Shaded colour under every light (optical model, "Lights"): ka c plus, for each light L,
 * att_L (kd |n.l| c diffuse_L + ks |n.h|^p specular_L), each channel clamped to [0, 1]. n: unit
 * normal, e: unit vector to the eye, x: the sample in world space (read for positional lights
 * only). Two-sided; where l = -e (h undefined) the light adds no specular.
 */
template <typename Real>
glm::vec<3, Real> shadeLights(const glm::vec<3, Real>& color, const glm::vec<3, Real>& n,
  const glm::vec<3, Real>& e, const glm::vec<3, Real>& x, const BasicShading<Real>& s,
  const BasicLighting<Real>& lighting)
{
  using Vec = glm::vec<3, Real>;
  Vec sum = s.ambient * color;
  for (const BasicLight<Real>& light : lighting.lights)
  {
    Vec l;
    Real attenuation;
    if (!light.reaches(x, e, l, attenuation))
    {
      continue;
    }
    const Real nDotL = std::abs(glm::dot(n, l));
    Vec lit = (s.diffuse * nDotL) * color * light.diffuse;
    const Vec half = l + e;
    const Real halfLength = glm::length(half);
    if (s.specular > Real(0) && halfLength > Real(1e-6))
    {
      const Real nDotH = std::min(std::abs(glm::dot(n, half)) / halfLength, Real(1));
      const Real power = s.integerPower >= 0 ? integerPow(nDotH, s.integerPower)
                                             : std::pow(nDotH, s.specularPower);
      lit += (s.specular * power) * light.specular;
    }
    sum += attenuation * lit;
  }
  return glm::clamp(sum, Real(0), Real(1));
}

/// Colour of a sample where the gradient vanishes under these lights: ka c plus kd c times each
/// light's diffuse colour (full diffuse, no specular), clamped; with one white headlight exactly
/// shadeFlat.
template <typename Real>
glm::vec<3, Real> shadeFlatLights(const glm::vec<3, Real>& color, const glm::vec<3, Real>& x,
  const BasicShading<Real>& s, const BasicLighting<Real>& lighting)
{
  using Vec = glm::vec<3, Real>;
  if (lighting.oneWhiteHeadlight())
  {
    return shadeFlat(color, s);
  }
  Vec sum = s.ambient * color;
  for (const BasicLight<Real>& light : lighting.lights)
  {
    Vec l;
    Real attenuation;
    if (!light.reaches(x, Vec(Real(0)), l, attenuation))
    {
      continue;
    }
    sum += attenuation * s.diffuse * color * light.diffuse;
  }
  return glm::clamp(sum, Real(0), Real(1));
}

/**
 * A function of one value sampled uniformly over [low, high] (linear between samples), with
 * the values it takes below and above that range: the gradient-opacity function of a
 * vtkVolumeProperty over the gradient magnitude, clamped into [0, 1].
 */
struct SampledFunction
{
  std::vector<float> values; ///< at low + i (high - low) / (size - 1)
  float low = 0.0f;
  float high = 1.0f;
  float below = 0.0f;
  float above = 0.0f;

  bool empty() const { return this->values.empty(); }

  float operator()(float x) const
  {
    if (!(x >= this->low))
    {
      return this->below; // NaN included
    }
    if (x > this->high)
    {
      return this->above;
    }
    const int last = static_cast<int>(this->values.size()) - 1;
    if (last <= 0 || !(this->high > this->low))
    {
      return this->values.empty() ? this->below : this->values[0];
    }
    const float t = (x - this->low) / (this->high - this->low) * static_cast<float>(last);
    const int i = std::min(static_cast<int>(t), last - 1);
    const float w = t - static_cast<float>(i);
    return this->values[i] + w * (this->values[i + 1] - this->values[i]);
  }
};

/**
 * The opacity of a step of length `length` (world units) whose step opacity without gradient
 * opacity is `alpha`, once the material's opacity per unit distance `unitDistance` is multiplied
 * by `factor` in [0, 1] (optical model: a(v) times the gradient opacity): with the step's mean
 * unit opacity a = 1 - (1 - alpha)^(u / length), 1 - (1 - factor a)^(length / u). Exact for a
 * constant scalar over the step.
 */
inline float scaleStepOpacity(float alpha, float factor, double length, double unitDistance)
{
  if (!(factor < 1.0f))
  {
    return alpha;
  }
  if (!(factor > 0.0f) || !(alpha > 0.0f))
  {
    return 0.0f;
  }
  const double ratio = length / unitDistance;
  const double unitOpacity = -std::expm1(std::log1p(-static_cast<double>(alpha)) / ratio);
  return static_cast<float>(-std::expm1(ratio * std::log1p(-factor * unitOpacity)));
}
}

#endif

// Transfer-function tables, shading and front-to-back compositing (paper section 3.2).
#ifndef hvTransferTable_h
#define hvTransferTable_h

#include "hvRenderingCoreModule.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hv
{
/// Opacity of a step of length `step` for a material whose slab of thickness `unitDistance` has
/// opacity `opacity`: 1 - (1 - a)^(step / unit), exact for constant extinction over the step.
HVRENDERINGCORE_EXPORT double correctOpacity(double opacity, double step, double unitDistance);

/**
 * Post-classification table: colour and step-corrected opacity sampled uniformly over the scalar
 * range [low, high], linearly interpolated between entries. Values outside the range clamp, as
 * VTK's transfer functions do by default.
 */
class HVRENDERINGCORE_EXPORT TransferTable
{
public:
  /// rgb: 3 * size values, opacity: size values (per unitDistance), both sampled at
  /// low + i (high - low) / (size - 1). `step` is the sample distance in the same units as
  /// unitDistance.
  void build(const float* rgb, const float* opacity, int size, double low, double high, double step,
    double unitDistance);

  bool empty() const { return this->Entries.empty(); }
  double low() const { return this->Low; }
  double high() const { return this->High; }

  /// rgb colour and step opacity at scalar value v.
  glm::vec4 lookup(float v) const
  {
    const float x = std::min(std::max((v - this->Offset) * this->Scale, 0.0f), this->LastIndex);
    const int i = std::min(static_cast<int>(x), this->LastCell);
    const float w = x - static_cast<float>(i);
    return this->Entries[i] + w * (this->Entries[i + 1] - this->Entries[i]);
  }

  /// Step opacity only (the cheap test that precedes gradients and shading).
  float opacity(float v) const { return this->lookup(v).a; }

private:
  std::vector<glm::vec4> Entries;
  double Low = 0.0;
  double High = 1.0;
  float Offset = 0.0f;
  float Scale = 1.0f;
  float LastIndex = 1.0f;
  int LastCell = 0;
};

/// Phong parameters of a vtkVolumeProperty.
struct ShadingParameters
{
  bool enabled = false;
  float ambient = 0.1f;
  float diffuse = 0.7f;
  float specular = 0.2f;
  float specularPower = 10.0f;
};

/**
 * Shaded colour under a white headlight: light, eye and halfway vectors all point back along the
 * ray, so |n.l| = |n.h| = nDotL (two-sided). c (ka + kd |n.l|) + ks |n.h|^p, clamped to [0,1].
 */
inline glm::vec3 shadeHeadlight(const glm::vec3& color, float nDotL, const ShadingParameters& s)
{
  const float specular = s.specular > 0.0f ? s.specular * std::pow(nDotL, s.specularPower) : 0.0f;
  return glm::clamp(color * (s.ambient + s.diffuse * nDotL) + glm::vec3(specular), 0.0f, 1.0f);
}

/// Colour of a sample where the gradient vanishes: ambient plus full diffuse, no specular.
inline glm::vec3 shadeFlat(const glm::vec3& color, const ShadingParameters& s)
{
  return glm::clamp(color * (s.ambient + s.diffuse), 0.0f, 1.0f);
}

/// Front-to-back compositing of opacity-weighted colours (section 3.2):
/// C += (1 - A) alpha c, A += (1 - A) alpha.
struct Accumulator
{
  glm::vec3 color{ 0.0f };
  float alpha = 0.0f;

  void add(const glm::vec3& sampleColor, float sampleAlpha)
  {
    const float weight = (1.0f - this->alpha) * sampleAlpha;
    this->color += weight * sampleColor;
    this->alpha += weight;
  }
};
}

#endif

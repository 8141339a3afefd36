// The intensity blend modes (maximum, minimum and average intensity, additive): their tables and
// the brick visibility that keeps their skipping exact (../shared/docs/optical-model.md, "Blend
// modes").
#ifndef hvIntensity_h
#define hvIntensity_h

#include "hvCulling.h"
#include "hvRenderingCoreModule.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace hv
{
/// How the samples along a ray make a pixel (vtkVolumeMapper's blend modes; iso-surface mode is
/// selected by RayCastFrame::isoCount).
enum class BlendMode
{
  Composite,        ///< emission-absorption, front to back
  MaximumIntensity, ///< v = max f: colour c(v) a(v), opacity a(v)
  MinimumIntensity, ///< v = min f: likewise
  AverageIntensity, ///< mean of f' a(f) over the part of the ray where f is in the average range
  Additive          ///< min(1, (1/u) integral of f' a(f) dt)
};

/**
 * What the intensity modes classify with: the colour c(v) and the opacity a(v) as the property
 * gives it (per unit distance, without step correction, clamped to [0, 1]), sampled uniformly over
 * the data's range [low, high] and linearly interpolated (the table coordinate as TransferTable
 * computes it, so that both tables agree on every value); and for the additive and average modes
 * the weight w(v) = f'(v) a(v), f' = (v - low) / (high - low), with its running integral over the
 * table coordinate, from which a step whose scalar varies linearly is integrated exactly (up to
 * the table's resolution).
 */
class HVRENDERINGCORE_EXPORT IntensityTable
{
public:
  /// rgb: 3 * size values, opacity: size values, both at low + i (high - low) / (size - 1).
  /// [averageLow, averageHigh]: AverageIPScalarRange (values outside it count for nothing in
  /// average mode; an empty range, or one beside the data, leaves every ray empty).
  void build(const float* rgb, const float* opacity, int size, double low, double high,
    double unitDistance, double averageLow, double averageHigh);

  bool empty() const { return this->Entries.empty(); }
  double low() const { return this->Low; }
  double high() const { return this->High; }
  double unitDistance() const { return this->UnitDistance; }

  /// Table coordinate of v in [0, size - 1] (clamped), or -1 where v is not finite; the same
  /// operations as TransferTable::coordinate.
  float coordinate(float v) const
  {
    if (!(std::abs(v) <= std::numeric_limits<float>::max()))
    {
      return -1.0f;
    }
    return std::min(std::max((v - this->Offset) * this->Scale, 0.0f), this->LastIndex);
  }

  /// rgb colour and opacity a(v) (not step-corrected) at table coordinate x >= 0.
  glm::vec4 entry(float x) const
  {
    const int i = std::min(static_cast<int>(x), this->LastCell);
    const float w = x - static_cast<float>(i);
    return this->Entries[i] + w * (this->Entries[i + 1] - this->Entries[i]);
  }

  /// Weight w = f' a at table coordinate x >= 0.
  double weight(double x) const
  {
    const int i = std::min(static_cast<int>(x), this->LastCell);
    const double t = x - i;
    return this->Weights[i] + t * (this->Weights[i + 1] - this->Weights[i]);
  }

  /// Integral of the weight over the table coordinate from 0 to x >= 0.
  double weightIntegral(double x) const
  {
    const int i = std::min(static_cast<int>(x), this->LastCell);
    const double t = x - i;
    const double w0 = this->Weights[i];
    return this->WeightSums[i] + t * (w0 + 0.5 * t * (this->Weights[i + 1] - w0));
  }

  /// The average range in table coordinates; empty (first > last) where no value can be in it.
  double averageFirst() const { return this->AverageFirst; }
  double averageLast() const { return this->AverageLast; }

  /**
   * One step of world length `length` whose scalar runs linearly from table coordinate x0 to x1
   * (both >= 0): the integral of the weight over it and, in average mode (`restrict`), of the
   * weight and of the length over the part of it where the scalar lies in the average range.
   * Exactly zero where nothing of the step has weight (or lies in the range).
   */
  void integrate(float x0, float x1, double length, bool restrict, double& weight,
    double& inRange) const;

  /// Lowest (highest) table coordinate where the opacity may be non-zero, two entries of margin
  /// included; +infinity (-infinity) where the opacity is zero everywhere.
  double firstOpaque() const { return this->FirstOpaque; }
  double lastOpaque() const { return this->LastOpaque; }

  /// The last table coordinate, size - 1.
  double lastIndex() const { return this->LastIndex; }

  /// The scalar value at table coordinate x (x may lie outside the table).
  double valueAt(double x) const
  {
    return this->LastIndex > 0.0f && this->High > this->Low
      ? this->Low + x * (this->High - this->Low) / this->LastIndex
      : this->Low;
  }

private:
  std::vector<glm::vec4> Entries;
  std::vector<double> Weights;
  std::vector<double> WeightSums;
  double Low = 0.0;
  double High = 1.0;
  double UnitDistance = 1.0;
  double AverageFirst = 0.0;
  double AverageLast = -1.0;
  double FirstOpaque = std::numeric_limits<double>::infinity();
  double LastOpaque = -std::numeric_limits<double>::infinity();
  float Offset = 0.0f;
  float Scale = 1.0f;
  float LastIndex = 1.0f;
  int LastCell = 0;
};

/**
 * Range visibility (entry [highBin * 256 + lowBin], as rangeVisibility) for pass 1 in maximum
 * (`maximum`) or minimum intensity mode: 1 where a brick of that range may hold the ray's extremum
 * with a non-zero opacity. In maximum mode only values at or above the lowest value with opacity
 * (firstOpaque) can make a pixel, and any such value is larger than every value of the bricks
 * left out: where the kept part of a ray holds one, its maximum is the whole ray's; where it holds
 * none, the pixel is empty either way. The bounds are therefore exact. Minimum mode mirrors it.
 */
HVRENDERINGCORE_EXPORT std::vector<std::uint8_t> extremumRangeVisibility(
  const ValueBins& bins, const IntensityTable& table, bool maximum);

/**
 * Range visibility in average intensity mode: 1 where the range meets the average range (two
 * table entries of margin; values beyond the table's range count as its ends, as the lookups
 * clamp them). A brick outside it adds nothing to either integral of the average
 * (not even length), so bounds and leaping over the others are exact.
 */
HVRENDERINGCORE_EXPORT std::vector<std::uint8_t> averageRangeVisibility(
  const ValueBins& bins, const IntensityTable& table);
}

#endif

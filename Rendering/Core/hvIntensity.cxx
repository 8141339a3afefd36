#include "hvIntensity.h"

namespace hv
{
void IntensityTable::build(const float* rgb, const float* opacity, int size, double low,
  double high, double unitDistance, double averageLow, double averageHigh)
{
  if (size < 1 || !std::isfinite(low) || !std::isfinite(high))
  {
    this->Entries.clear();
    return;
  }
  const int given = size;
  size = std::max(size, 2);
  this->Entries.resize(size);
  this->Weights.assign(size, 0.0);
  this->WeightSums.assign(size, 0.0);
  this->FirstOpaque = std::numeric_limits<double>::infinity();
  this->LastOpaque = -std::numeric_limits<double>::infinity();
  auto finiteOrZero = [](float v) { return std::isfinite(v) ? v : 0.0f; };
  const double range = high - low;
  for (int i = 0; i < size; ++i)
  {
    const int j = std::min(i, given - 1);
    // As TransferTable: NaN opacity is transparent, colours clamp to [0, 1]. An opacity so small
    // that the composite table gives it no extinction has none here either (so that the bricks
    // that table makes invisible are invisible to the additive mode too).
    double a = std::isnan(opacity[j]) ? 0.0 : std::min(std::max<double>(opacity[j], 0.0), 1.0);
    if (!(-std::log(1.0 - std::min(a, 1.0 - 1e-6)) > 0.0))
    {
      a = 0.0;
    }
    const glm::vec3 color = glm::clamp(glm::vec3(finiteOrZero(rgb[3 * j]),
                                         finiteOrZero(rgb[3 * j + 1]), finiteOrZero(rgb[3 * j + 2])),
      0.0f, 1.0f);
    this->Entries[i] = glm::vec4(color, static_cast<float>(a));
    const double normalized = range > 0.0 ? static_cast<double>(i) / (size - 1) : 1.0;
    this->Weights[i] = normalized * a;
    if (a > 0.0)
    {
      this->FirstOpaque = std::min(this->FirstOpaque, i - 2.0);
      this->LastOpaque = std::max(this->LastOpaque, i + 2.0);
    }
  }
  for (int i = 1; i < size; ++i)
  {
    this->WeightSums[i] = this->WeightSums[i - 1] + 0.5 * (this->Weights[i - 1] + this->Weights[i]);
  }
  this->Low = low;
  this->High = high;
  this->UnitDistance = unitDistance;
  this->Offset = static_cast<float>(low);
  this->Scale = high > low ? static_cast<float>((size - 1) / (high - low)) : 0.0f;
  this->LastIndex = static_cast<float>(size - 1);
  this->LastCell = size - 2;
  // The average range in table coordinates, clamped to the table (every value lies in it).
  if (!(averageLow <= averageHigh) || averageHigh < low || averageLow > high)
  {
    this->AverageFirst = 0.0;
    this->AverageLast = -1.0;
  }
  else if (high > low)
  {
    const double scale = (size - 1) / (high - low);
    this->AverageFirst = std::max(0.0, (averageLow - low) * scale);
    this->AverageLast = std::min(static_cast<double>(size - 1), (averageHigh - low) * scale);
  }
  else
  {
    this->AverageFirst = 0.0;
    this->AverageLast = static_cast<double>(size - 1);
  }
}

void IntensityTable::integrate(float x0, float x1, double length, bool restrict, double& weight,
  double& inRange) const
{
  weight = 0.0;
  inRange = 0.0;
  const double a = x0;
  const double b = x1;
  const double dx = b - a;
  const double first = restrict ? this->AverageFirst : 0.0;
  const double last = restrict ? this->AverageLast : static_cast<double>(this->LastIndex);
  if (!(first <= last))
  {
    return;
  }
  if (std::abs(dx) < 1e-3)
  {
    // Nearly constant over the step: its middle value.
    const double m = 0.5 * (a + b);
    if (m >= first && m <= last)
    {
      weight = length * this->weight(m);
      inRange = length;
    }
    return;
  }
  const double ca = std::min(std::max(a, first), last);
  const double cb = std::min(std::max(b, first), last);
  if (ca == cb)
  {
    return;
  }
  weight = length * (this->weightIntegral(cb) - this->weightIntegral(ca)) / dx;
  inRange = length * (cb - ca) / dx;
}

std::vector<std::uint8_t> extremumRangeVisibility(
  const ValueBins& bins, const IntensityTable& table, bool maximum)
{
  const int n = ValueBins::Count;
  std::vector<std::uint8_t> visible(static_cast<std::size_t>(n) * n, 0);
  if (table.empty() || !(table.firstOpaque() <= table.lastOpaque()))
  {
    return visible;
  }
  // The end bins hold every value beyond the bins' range (ValueBins::bin clamps).
  const double threshold = table.valueAt(maximum ? table.firstOpaque() : table.lastOpaque());
  for (int high = 0; high < n; ++high)
  {
    for (int low = 0; low <= high; ++low)
    {
      const bool keep = maximum ? (high == n - 1 || bins.binHigh(high) >= threshold)
                                : (low == 0 || bins.binLow(low) <= threshold);
      visible[static_cast<std::size_t>(high) * n + low] = keep ? 1 : 0;
    }
  }
  return visible;
}

std::vector<std::uint8_t> averageRangeVisibility(const ValueBins& bins, const IntensityTable& table)
{
  const int n = ValueBins::Count;
  std::vector<std::uint8_t> visible(static_cast<std::size_t>(n) * n, 0);
  if (table.empty() || !(table.averageFirst() <= table.averageLast()))
  {
    return visible;
  }
  // Values beyond the table count as its ends (as every lookup clamps): where the average range
  // reaches within two entries of an end, nothing beyond that end is excluded.
  const double infinity = std::numeric_limits<double>::infinity();
  const double lo =
    table.averageFirst() <= 2.0 ? -infinity : table.valueAt(table.averageFirst() - 2.0);
  const double hi = table.averageLast() >= table.lastIndex() - 2.0
    ? infinity
    : table.valueAt(table.averageLast() + 2.0);
  for (int high = 0; high < n; ++high)
  {
    for (int low = 0; low <= high; ++low)
    {
      const bool below = high < n - 1 && bins.binHigh(high) < lo;
      const bool above = low > 0 && bins.binLow(low) > hi;
      visible[static_cast<std::size_t>(high) * n + low] = below || above ? 0 : 1;
    }
  }
  return visible;
}
}

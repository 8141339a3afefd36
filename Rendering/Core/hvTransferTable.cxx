#include "hvTransferTable.h"

namespace hv
{
namespace
{
/// The optical model clamps a slab's opacity below 1, so that its extinction stays finite.
double clampOpacity(double opacity)
{
  return std::min(std::max(opacity, 0.0), 1.0 - 1e-6);
}
}

double correctOpacity(double opacity, double step, double unitDistance)
{
  return 1.0 - std::pow(1.0 - clampOpacity(opacity), step / unitDistance);
}

void TransferTable::build(const float* rgb, const float* opacity, int size, double low, double high,
  double step, double unitDistance)
{
  // A table of one entry is constant (two equal entries); none, or a range that is not finite,
  // is no table (lookups of an empty table must not happen: castRays refuses it).
  if (size < 1 || !std::isfinite(low) || !std::isfinite(high))
  {
    this->Entries.clear();
    return;
  }
  const int given = size;
  size = std::max(size, 2);
  this->Entries.resize(size);
  std::vector<double> extinction(size);
  this->ExtinctionNodes.assign(size, ExtinctionNode());
  this->EmissionNodes.assign(size, EmissionNode());
  auto finiteOrZero = [](float v) { return std::isfinite(v) ? v : 0.0f; };
  for (int i = 0; i < size; ++i)
  {
    const int j = std::min(i, given - 1);
    // NaN opacities and colours (a broken function) are transparent and black; opacities above
    // 1 clamp (optical model).
    const double a = std::isnan(opacity[j]) ? 0.0 : clampOpacity(opacity[j]);
    const glm::vec3 color = glm::clamp(glm::vec3(finiteOrZero(rgb[3 * j]),
                                         finiteOrZero(rgb[3 * j + 1]), finiteOrZero(rgb[3 * j + 2])),
      0.0f, 1.0f);
    this->Entries[i] = glm::vec4(color, static_cast<float>(correctOpacity(a, step, unitDistance)));
    extinction[i] = -std::log(1.0 - a) / unitDistance;
  }
  // Running integrals over the table coordinate, exact for the extinction (and its product with
  // the colour) varying linearly between entries; each entry also keeps its values and their
  // change to the next entry, which the lookups interpolate.
  for (int i = 0; i < size; ++i)
  {
    ExtinctionNode& e = this->ExtinctionNodes[i];
    EmissionNode& q = this->EmissionNodes[i];
    e.sigma = extinction[i];
    q.q = extinction[i] * glm::dvec3(glm::vec3(this->Entries[i]));
    if (i > 0)
    {
      const ExtinctionNode& previous = this->ExtinctionNodes[i - 1];
      const EmissionNode& previousEmission = this->EmissionNodes[i - 1];
      e.sum = previous.sum + 0.5 * (previous.sigma + e.sigma);
      q.sum = previousEmission.sum +
        0.5 * (previous.sigma * glm::dvec3(glm::vec3(this->Entries[i - 1])) +
                e.sigma * glm::dvec3(glm::vec3(this->Entries[i])));
      this->ExtinctionNodes[i - 1].dSigma = e.sigma - previous.sigma;
      this->EmissionNodes[i - 1].dq = q.q - previousEmission.q;
    }
  }
  this->ExtinctCount.assign(size + 1, 0);
  for (int i = 0; i < size; ++i)
  {
    this->ExtinctCount[i + 1] = this->ExtinctCount[i] + (extinction[i] > 0.0 ? 1 : 0);
  }
  // Runs of consecutive cells whose two entries have no extinction (numbered in order).
  this->Runs.assign(size - 1, -1);
  int runs = 0;
  for (int i = 0; i + 1 < size; ++i)
  {
    if (extinction[i] == 0.0 && extinction[i + 1] == 0.0)
    {
      runs += i > 0 && this->Runs[i - 1] >= 0 ? 0 : 1;
      this->Runs[i] = runs - 1;
    }
  }
  this->Low = low;
  this->High = high;
  this->Step = step;
  this->Offset = static_cast<float>(low);
  this->Scale = high > low ? static_cast<float>((size - 1) / (high - low)) : 0.0f;
  this->LastIndex = static_cast<float>(size - 1);
  this->LastCell = size - 2;
}

bool TransferTable::transparentBetween(float x0, float x1) const
{
  if (this->Entries.empty())
  {
    return true;
  }
  if (std::isnan(x0) || std::isnan(x1))
  {
    return false;
  }
  const float a = std::min(std::max(std::min(x0, x1), 0.0f), this->LastIndex);
  const float b = std::min(std::max(std::max(x0, x1), 0.0f), this->LastIndex);
  // A coordinate in cell i interpolates entries i and i + 1.
  const int first = std::min(static_cast<int>(a), this->LastCell);
  const int last = std::min(static_cast<int>(b), this->LastCell) + 1;
  return this->ExtinctCount[last + 1] == this->ExtinctCount[first];
}

}

#include "hvTransferTable.h"

namespace hv
{
double correctOpacity(double opacity, double step, double unitDistance)
{
  const double a = std::min(std::max(opacity, 0.0), 1.0 - 1e-6);
  return 1.0 - std::pow(1.0 - a, step / unitDistance);
}

void TransferTable::build(const float* rgb, const float* opacity, int size, double low, double high,
  double step, double unitDistance)
{
  size = std::max(size, 2);
  this->Entries.resize(size);
  for (int i = 0; i < size; ++i)
  {
    this->Entries[i] = glm::vec4(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2],
      static_cast<float>(correctOpacity(opacity[i], step, unitDistance)));
  }
  this->Low = low;
  this->High = high;
  this->Offset = static_cast<float>(low);
  this->Scale = high > low ? static_cast<float>((size - 1) / (high - low)) : 0.0f;
  this->LastIndex = static_cast<float>(size - 1);
  this->LastCell = size - 2;
}
}

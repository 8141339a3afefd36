#include "hvCulling.h"

#include "hvParallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hv
{
ValueBins::ValueBins(double low, double high)
  : Low(low)
  , Width(high > low ? (high - low) / Count : 1.0)
  , Scale(high > low ? Count / (high - low) : 0.0)
{
}

double BrickRanges::slabCentre(const glm::ivec3& dims, int axis, int slab) const
{
  const int cells = dims[axis] - 1;
  const int first = slab * this->brickSize;
  const int last = std::min(first + this->brickSize, cells);
  return 0.5 * (first + last);
}

namespace
{
/// Combines bin ranges [lo, hi] pairs.
inline void widen(std::uint8_t* target, const std::uint8_t* source)
{
  target[0] = std::min(target[0], source[0]);
  target[1] = std::max(target[1], source[1]);
}

template <typename T>
void planeRanges(const Field<T>& field, int k, int brickSize, const glm::ivec3& bricks,
  const ValueBins& bins, std::uint8_t* out)
{
  const glm::ivec3 dims = field.dims();
  for (int bj = 0; bj < bricks.y; ++bj)
  {
    const int j0 = bj * brickSize;
    const int j1 = std::min(j0 + brickSize, dims.y - 1);
    for (int bi = 0; bi < bricks.x; ++bi)
    {
      const int i0 = bi * brickSize;
      const int i1 = std::min(i0 + brickSize, dims.x - 1);
      // Non-finite voxels are left out: the field is not finite in the cells around them, and
      // there it adds nothing (optical model).
      float lo = std::numeric_limits<float>::infinity();
      float hi = -lo;
      for (int j = j0; j <= j1; ++j)
      {
        for (int i = i0; i <= i1; ++i)
        {
          const float v = field.value(i, j, k);
          if (std::isfinite(v))
          {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
          }
        }
      }
      std::uint8_t* r = out + 2 * (bi + bricks.x * bj);
      const bool empty = lo > hi;
      r[0] = static_cast<std::uint8_t>(empty ? ValueBins::Count - 1 : bins.bin(lo));
      r[1] = static_cast<std::uint8_t>(empty ? 0 : bins.bin(hi));
    }
  }
}
}

BrickRanges computeBrickRanges(
  const VolumeView& volume, int brickSize, const ValueBins& bins, int threads)
{
  BrickRanges result;
  result.brickSize = std::max(brickSize, 1);
  const int b = result.brickSize;
  const glm::ivec3 dims = volume.dims;
  result.bricks = (dims - 1 + b - 1) / b;
  const glm::ivec3 n = result.bricks;
  const std::size_t planeSize = 2 * static_cast<std::size_t>(n.x) * n.y;

  // Ranges of each z plane of voxels over each brick's x-y footprint.
  std::vector<std::uint8_t> planes(planeSize * dims.z);
  dispatchField(volume,
    [&](const auto& field)
    {
      parallelFor(dims.z, threads,
        [&](int k, int) { planeRanges(field, k, b, n, bins, planes.data() + planeSize * k); });
    });

  // Combine the planes of each brick (a brick of b cells spans b + 1 voxel planes).
  std::vector<std::uint8_t> raw(planeSize * n.z);
  for (int bk = 0; bk < n.z; ++bk)
  {
    std::uint8_t* target = raw.data() + planeSize * bk;
    const int k0 = bk * b;
    const int k1 = std::min(k0 + b, dims.z - 1);
    std::copy(planes.begin() + planeSize * k0, planes.begin() + planeSize * (k0 + 1), target);
    for (int k = k0 + 1; k <= k1; ++k)
    {
      for (std::size_t e = 0; e < planeSize; e += 2)
      {
        widen(target + e, planes.data() + planeSize * k + e);
      }
    }
  }

  // Dilate by one brick along each axis in turn (separable 3x3x3 min/max).
  const glm::ivec3 stride(2, 2 * n.x, 2 * n.x * n.y);
  for (int axis = 0; axis < 3; ++axis)
  {
    std::vector<std::uint8_t> dilated(raw);
    for (int k = 0; k < n.z; ++k)
    {
      for (int j = 0; j < n.y; ++j)
      {
        for (int i = 0; i < n.x; ++i)
        {
          const glm::ivec3 index(i, j, k);
          const std::size_t at = 2 * (i + n.x * (j + static_cast<std::size_t>(n.y) * k));
          if (index[axis] > 0)
          {
            widen(dilated.data() + at, raw.data() + at - stride[axis]);
          }
          if (index[axis] + 1 < n[axis])
          {
            widen(dilated.data() + at, raw.data() + at + stride[axis]);
          }
        }
      }
    }
    raw.swap(dilated);
  }
  result.ranges.swap(raw);
  return result;
}

std::vector<float> rangeMaxOpacity(const std::vector<float>& binMaxOpacity)
{
  const int count = ValueBins::Count;
  std::vector<float> table(static_cast<std::size_t>(count) * count, 0.0f);
  for (int low = 0; low < count; ++low)
  {
    float running = 0.0f;
    for (int high = low; high < count; ++high)
    {
      running = std::max(running, binMaxOpacity[high]);
      table[static_cast<std::size_t>(high) * count + low] = running;
    }
  }
  return table;
}

double evaluatePiecewiseLinear(const std::vector<double>& x, const std::vector<double>& y, double v)
{
  if (x.empty())
  {
    return 0.0;
  }
  if (v <= x.front())
  {
    return y.front();
  }
  if (v >= x.back())
  {
    return y.back();
  }
  const auto upper = std::upper_bound(x.begin(), x.end(), v);
  const std::size_t i = static_cast<std::size_t>(upper - x.begin());
  const double w = (v - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

}

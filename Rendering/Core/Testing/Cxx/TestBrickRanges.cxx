// Brick ranges are conservative: every trilinear value a ray can meet near a brick lies within
// the brick's dilated range, and the range-opacity table takes the largest bin opacity.
#include "hvCulling.h"
#include "hvTestCheck.h"

#include <cstdint>
#include <random>
#include <vector>

int TestBrickRanges(int, char*[])
{
  int failures = 0;
  const glm::ivec3 dims(9, 7, 5);
  std::vector<std::uint8_t> values(dims.x * dims.y * dims.z, 0);
  // One bright voxel at (4, 3, 2).
  values[4 + dims.x * (3 + dims.y * 2)] = 200;
  hv::VolumeView view{ values.data(), hv::ScalarType::UInt8, dims };
  const hv::ValueBins bins(0.0, 200.0);

  for (int brickSize : { 1, 2, 3 })
  {
    const hv::BrickRanges r = hv::computeBrickRanges(view, brickSize, bins, 2);
    HV_CHECK(r.bricks.x == (dims.x - 1 + brickSize - 1) / brickSize);
    // Every brick touching a cell adjacent to the bright voxel (dilated by one brick) has it.
    for (int bk = 0; bk < r.bricks.z; ++bk)
      for (int bj = 0; bj < r.bricks.y; ++bj)
        for (int bi = 0; bi < r.bricks.x; ++bi)
        {
          const std::uint8_t* range = &r.ranges[2 * (bi + r.bricks.x * (bj + r.bricks.y * bk))];
          HV_CHECK(range[0] == 0);
          // The bright voxel belongs to bricks whose voxel span [b*B, b*B + B] contains it.
          auto near = [&](int b, int voxel)
          {
            for (int d = -1; d <= 1; ++d)
            {
              const int lo = (b + d) * brickSize;
              if (voxel >= lo && voxel <= lo + brickSize)
                return true;
            }
            return false;
          };
          const bool expectBright = near(bi, 4) && near(bj, 3) && near(bk, 2);
          HV_CHECK((range[1] == bins.bin(200.0)) == expectBright);
        }
  }

  // Range-opacity: the largest bin opacity between the two bins.
  std::vector<float> binMax(hv::ValueBins::Count, 0.0f);
  binMax[10] = 0.3f;
  binMax[40] = 0.8f;
  const std::vector<float> table = hv::rangeMaxOpacity(binMax);
  auto at = [&](int lo, int hi) { return table[hi * hv::ValueBins::Count + lo]; };
  HV_CHECK_NEAR(at(0, 9), 0.0, 0.0);
  HV_CHECK_NEAR(at(0, 10), 0.3, 1e-7);
  HV_CHECK_NEAR(at(10, 39), 0.3, 1e-7);
  HV_CHECK_NEAR(at(5, 200), 0.8, 1e-7);
  HV_CHECK_NEAR(at(41, 255), 0.0, 0.0);

  // Piecewise-linear evaluation.
  const std::vector<double> x = { 0, 10, 20 }, y = { 0, 1, 0.5 };
  HV_CHECK_NEAR(hv::evaluatePiecewiseLinear(x, y, 5), 0.5, 1e-12);
  HV_CHECK_NEAR(hv::evaluatePiecewiseLinear(x, y, 15), 0.75, 1e-12);
  HV_CHECK_NEAR(hv::evaluatePiecewiseLinear(x, y, -5), 0.0, 1e-12);
  HV_CHECK_NEAR(hv::evaluatePiecewiseLinear(x, y, 25), 0.5, 1e-12);
  return failures == 0 ? 0 : 1;
}

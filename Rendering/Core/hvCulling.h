// Conservative material culling for pass 1: per-brick scalar ranges and the maximum opacity over
// a range of values (paper section 2.2, made conservative so that skipping is lossless).
#ifndef hvCulling_h
#define hvCulling_h

#include "hvRenderingCoreModule.h"
#include "hvVolume.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace hv
{
/// Uniform bins over the scalar range [low, high]; bin b holds [low + b w, low + (b + 1) w].
class HVRENDERINGCORE_EXPORT ValueBins
{
public:
  static constexpr int Count = 256;

  ValueBins(double low = 0.0, double high = 1.0);

  /// The bin of a value, clamped to [0, Count - 1] (comparisons before the cast, so that no
  /// value, infinite ones included, overflows the integer; NaN gives bin 0).
  int bin(double value) const
  {
    const double x = (value - this->Low) * this->Scale;
    return !(x >= 0.0) ? 0 : (x >= Count ? Count - 1 : static_cast<int>(x));
  }
  double binLow(int b) const { return this->Low + b * this->Width; }
  double binHigh(int b) const { return this->Low + (b + 1) * this->Width; }

private:
  double Low;
  double Width;
  double Scale;
};

/**
 * The range (lowest and highest value bin) of the voxels of each brick of brickSize^3 cells,
 * dilated by one brick in every direction. A ray crossing the slab of bricks k along the stack
 * axis, through the slab's centre plane at a point of brick (i, j, k), stays inside the dilated
 * brick's footprint as long as its slope against the stack axis is at most 2 (in index space):
 * the trilinear field it meets there lies within the dilated range. TF-independent.
 */
struct HVRENDERINGCORE_EXPORT BrickRanges
{
  int brickSize = 1;
  glm::ivec3 bricks{ 0 };
  /// Two bytes per brick, x fastest: lowest bin, highest bin; (255, 0), an empty range, for a
  /// brick with no finite voxel.
  std::vector<std::uint8_t> ranges;

  /// Centre of slab `slab` along `axis`, and the largest half thickness of any slab, in index
  /// units.
  double slabCentre(const glm::ivec3& dims, int axis, int slab) const;
  double halfSlabThickness() const { return 0.5 * this->brickSize; }
};

HVRENDERINGCORE_EXPORT BrickRanges computeBrickRanges(
  const VolumeView& volume, int brickSize, const ValueBins& bins, int threads);

/**
 * For each pair (lowBin <= highBin), the largest of binMaxOpacity[lowBin..highBin]: the largest
 * opacity any value in that range of bins can get. Entry [highBin * Count + lowBin].
 */
HVRENDERINGCORE_EXPORT std::vector<float> rangeMaxOpacity(const std::vector<float>& binMaxOpacity);

/// Value of the piecewise-linear function (nodes x ascending, y) at v, clamped at the ends.
HVRENDERINGCORE_EXPORT double evaluatePiecewiseLinear(
  const std::vector<double>& x, const std::vector<double>& y, double v);
}

#endif

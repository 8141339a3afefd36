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

class TransferTable;

/// One level of a brick grid: bricks of `size`^3 cells, x fastest, each with the value bins of
/// its voxels (those of its cells' corners: [b size, (b + 1) size] along each axis).
struct HVRENDERINGCORE_EXPORT BrickLevel
{
  int size = 1;
  glm::ivec3 bricks{ 0 }; ///< per axis: ceil((dims - 1) / size)
  /// Two bytes per brick: lowest and highest bin of its finite values; (255, 0), an empty range,
  /// where the brick holds no finite value.
  std::vector<std::uint8_t> ranges;

  std::size_t count() const { return this->ranges.size() / 2; }
  std::size_t index(const glm::ivec3& b) const
  {
    return static_cast<std::size_t>(b.x) +
      static_cast<std::size_t>(this->bricks.x) *
      (static_cast<std::size_t>(b.y) + static_cast<std::size_t>(this->bricks.y) * b.z);
  }
  /// Index-space box of brick b: cells [b size, (b + 1) size), clamped to the volume's dims.
  void box(const glm::ivec3& b, const glm::ivec3& dims, glm::dvec3& lo, glm::dvec3& hi) const
  {
    lo = glm::dvec3(b * this->size);
    hi = glm::dvec3(glm::min((b + 1) * this->size, dims - 1));
  }
};

/**
 * The bricks that empty-space skipping works with, at two levels: coarse bricks (pass 1 draws the
 * faces of the visible ones; pass 2 leaps over the invisible ones) and fine bricks inside them
 * (pass 2 leaps over those too). Each brick holds the value bins of its voxels, so that every
 * trilinear sample located in one of its cells lies within them. Two bricks that touch (by a
 * face, an edge or a corner) share voxels, so their ranges overlap: where both are invisible, so
 * is every value between a sample in one and a sample in the other, and a step between them (in
 * the straight line between its end values that pre-integration assumes) adds nothing.
 * Transfer-function independent; a transfer-function edit reclassifies the 256 x 256 bin ranges
 * (rangeVisibility), not the bricks.
 */
struct HVRENDERINGCORE_EXPORT BrickGrid
{
  ValueBins bins;
  glm::ivec3 dims{ 0 }; ///< voxels of the volume
  BrickLevel coarse;
  BrickLevel fine; ///< fine.size divides coarse.size
  /**
   * Optional third level, the cells themselves (pass 2 leaps over invisible cells inside a
   * visible fine brick), one byte per cell, x fastest over (dims - 1) cells: the bins of the
   * cell's finite corners in sixteenths of its fine brick's bins (cellRange decodes them, exactly
   * where the fine brick spans at most 16 bins, conservatively otherwise). Empty where not asked
   * for.
   */
  std::vector<std::uint8_t> cells;

  bool hasCells() const { return !this->cells.empty(); }
  std::size_t cellIndex(const glm::ivec3& c) const
  {
    return static_cast<std::size_t>(c.x) +
      static_cast<std::size_t>(this->dims.x - 1) *
      (static_cast<std::size_t>(c.y) + static_cast<std::size_t>(this->dims.y - 1) * c.z);
  }
  /// Bins [range[0], range[1]] that hold every finite corner of cell c (an empty range, low >
  /// high, where it has none). Needs hasCells().
  void cellRange(const glm::ivec3& c, std::uint8_t range[2]) const
  {
    const std::uint8_t* fineRange = &this->fine.ranges[2 * this->fine.index(c / this->fine.size)];
    decodeCellRange(this->cells[this->cellIndex(c)], fineRange, range);
  }
  /// The code of a cell whose bins are [low, high] (low > high: empty) inside a fine brick whose
  /// bins are fineRange, and its decoding: a range that holds [low, high].
  static std::uint8_t encodeCellRange(int low, int high, const std::uint8_t* fineRange)
  {
    if (low > high || fineRange[0] > fineRange[1])
    {
      return EmptyCell;
    }
    const int base = fineRange[0];
    const int span = fineRange[1] - base + 1;
    const int lowCode = (low - base) * 16 / span;
    const int highCode = (high - base) * 16 / span;
    return static_cast<std::uint8_t>(lowCode << 4 | highCode);
  }
  static void decodeCellRange(
    std::uint8_t code, const std::uint8_t* fineRange, std::uint8_t range[2])
  {
    const int base = fineRange[0];
    const int span = fineRange[1] - base + 1;
    if (code == EmptyCell || span <= 0)
    {
      range[0] = ValueBins::Count - 1;
      range[1] = 0;
      return;
    }
    range[0] = static_cast<std::uint8_t>(base + ((code >> 4) * span + 15) / 16);
    range[1] = static_cast<std::uint8_t>(base + (((code & 15) + 1) * span + 15) / 16 - 1);
  }
  static constexpr std::uint8_t EmptyCell = 0xF0; ///< low code 15 above high code 0
};

/// The grid for bricks of coarseSize cells and, inside them, fineSize cells (a divisor of
/// coarseSize; otherwise fineSize = coarseSize); with withCells, also the cell level.
HVRENDERINGCORE_EXPORT BrickGrid computeBrickGrid(const VolumeView& volume, const ValueBins& bins,
  int coarseSize, int fineSize, int threads, bool withCells = false);

/**
 * The table coordinates a float trilinear sample of a value in bin b can take: from[b] to to[b]
 * (the bin's ends in table coordinates, with a margin of two table entries for the rounding of
 * float samples; the end bins reach the ends of the table, as they hold every value beyond the
 * bins' range). A sample in a brick whose bins are [low, high] lies in [from[low], to[high]].
 */
HVRENDERINGCORE_EXPORT void binCoordinates(
  const ValueBins& bins, const TransferTable& table, float* from, float* to);

/**
 * Visibility of every range of bins, entry [highBin * 256 + lowBin]: 1 where a value in
 * [binLow(low), binHigh(high)] has non-zero extinction in `table` (exactly as the ray caster
 * classifies, with a margin of two table entries for the rounding of float samples), 0 where
 * every step within that range is transparent. O(256^2).
 */
HVRENDERINGCORE_EXPORT std::vector<std::uint8_t> rangeVisibility(
  const ValueBins& bins, const TransferTable& table);

/// Likewise, 1 where the largest bin opacity (rangeMaxOpacity) exceeds `threshold` (a culling
/// function or an alpha test of the user's choice: lossy by request).
HVRENDERINGCORE_EXPORT std::vector<std::uint8_t> rangeVisibility(
  const std::vector<float>& rangeOpacity, float threshold);

/// Likewise, 1 where the range holds one of the iso values (iso-surface mode).
HVRENDERINGCORE_EXPORT std::vector<std::uint8_t> rangeVisibility(
  const ValueBins& bins, const std::vector<double>& isoValues);

/// Per brick of `level`: its range's visibility. O(bricks).
HVRENDERINGCORE_EXPORT std::vector<std::uint8_t> brickVisibility(
  const BrickLevel& level, const std::vector<std::uint8_t>& rangeVisible);

/**
 * Per coarse brick of a grid, which of its fine bricks are visible for one transfer function: bit
 * x + r (y + r z) of masks[coarse index] is set where the fine brick at (x, y, z) inside it (r
 * fine bricks per coarse one along each axis) is visible in rangeVisible (fine bricks beyond the
 * volume: clear). A ray that finds no set bit in the box of fine bricks between two of its
 * samples in one coarse brick meets no visible fine brick between them. Only for r of 2 to 4
 * (64 bits); ratio 0 (no masks) otherwise. axis[a][lo][hi]: the bits of the fine bricks whose
 * coordinate along axis a lies in [lo, hi].
 */
struct HVRENDERINGCORE_EXPORT FineOccupancy
{
  static constexpr int MaxRatio = 4;
  int ratio = 0;
  std::vector<std::uint64_t> masks;
  std::uint64_t axis[3][MaxRatio][MaxRatio] = {};

  bool empty() const { return this->ratio == 0; }
  /// The bits of the fine bricks [lo, hi] (inclusive, coordinates inside the coarse brick).
  std::uint64_t box(const glm::ivec3& lo, const glm::ivec3& hi) const
  {
    return this->axis[0][lo.x][hi.x] & this->axis[1][lo.y][hi.y] & this->axis[2][lo.z][hi.z];
  }
};

/// The occupancy masks of `grid` for rangeVisible (O(fine bricks), on `threads` workers). Needs
/// a monotonic visibility (a range that holds a visible range is visible, as every
/// rangeVisibility is): none (ratio 0) otherwise.
HVRENDERINGCORE_EXPORT FineOccupancy computeFineOccupancy(
  const BrickGrid& grid, const std::vector<std::uint8_t>& rangeVisible, int threads);

/**
 * The faces of the visible bricks of `level` that bound the visible region (a face between two
 * visible bricks is left out), as triangles: 9 floats (three index-space vertices) each, every
 * brick box grown by `margin` index units so that a pixel whose ray grazes the region is
 * covered. The first and last face a ray meets are where it enters and leaves visible material.
 * Where the volume's box reaches `boxMargin` beyond its outermost samples (VolumeView::boxMargin,
 * cell data), the bricks at the grid's border reach as far: the clamped rim is theirs.
 */
HVRENDERINGCORE_EXPORT std::vector<float> visibleBrickFaces(const BrickLevel& level,
  const glm::ivec3& dims, const std::vector<std::uint8_t>& visible, double margin,
  double boxMargin = 0.0);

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

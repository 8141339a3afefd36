#include "hvCulling.h"

#include "hvParallel.h"
#include "hvTransferTable.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace hv
{
ValueBins::ValueBins(double low, double high)
  : Low(low)
  , Width(high > low ? (high - low) / Count : 1.0)
  , Scale(high > low ? Count / (high - low) : 0.0)
{
}

namespace
{
constexpr std::uint8_t EmptyLow = ValueBins::Count - 1;
constexpr std::uint8_t EmptyHigh = 0;

/// The fine level: for each slab of bricks along z, the range of each brick's voxels, reduced
/// along x, then y, plane by plane, then over the slab's planes.
template <typename T>
void fineRanges(const Field<T>& field, const ValueBins& bins, BrickLevel& level, int threads)
{
  const glm::ivec3 dims = field.dims();
  const glm::ivec3 n = level.bricks;
  const int f = level.size;
  const float infinity = std::numeric_limits<float>::infinity();
  parallelFor(n.z, threads,
    [&](int bk, int)
    {
      std::vector<float> rowLow(static_cast<std::size_t>(n.x) * dims.y);
      std::vector<float> rowHigh(rowLow.size());
      std::vector<float> low(static_cast<std::size_t>(n.x) * n.y, infinity);
      std::vector<float> high(low.size(), -infinity);
      const int k0 = bk * f;
      const int k1 = std::min((bk + 1) * f, dims.z - 1);
      for (int k = k0; k <= k1; ++k)
      {
        for (int j = 0; j < dims.y; ++j)
        {
          for (int bi = 0; bi < n.x; ++bi)
          {
            float lo = infinity;
            float hi = -infinity;
            const int i1 = std::min((bi + 1) * f, dims.x - 1);
            for (int i = bi * f; i <= i1; ++i)
            {
              // Non-finite voxels are left out: the field is not finite in the cells around
              // them, and there it adds nothing (optical model).
              const float v = field.value(i, j, k);
              if (std::isfinite(v))
              {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
              }
            }
            rowLow[bi + static_cast<std::size_t>(n.x) * j] = lo;
            rowHigh[bi + static_cast<std::size_t>(n.x) * j] = hi;
          }
        }
        for (int bj = 0; bj < n.y; ++bj)
        {
          const int j1 = std::min((bj + 1) * f, dims.y - 1);
          for (int j = bj * f; j <= j1; ++j)
          {
            for (int bi = 0; bi < n.x; ++bi)
            {
              const std::size_t at = bi + static_cast<std::size_t>(n.x) * bj;
              const std::size_t row = bi + static_cast<std::size_t>(n.x) * j;
              low[at] = std::min(low[at], rowLow[row]);
              high[at] = std::max(high[at], rowHigh[row]);
            }
          }
        }
      }
      std::uint8_t* out = level.ranges.data() + 2 * static_cast<std::size_t>(n.x) * n.y * bk;
      for (std::size_t at = 0; at < low.size(); ++at)
      {
        const bool empty = low[at] > high[at];
        out[2 * at] = empty ? EmptyLow : static_cast<std::uint8_t>(bins.bin(low[at]));
        out[2 * at + 1] = empty ? EmptyHigh : static_cast<std::uint8_t>(bins.bin(high[at]));
      }
    });
}
}

/// The cell level: per plane of cells, the bins of each cell's finite corners (the lowest and
/// highest over its four corner columns of two voxels), encoded within its fine brick's bins.
/// Slabs of planes in parallel; each voxel plane's bins once per slab (8- and 16-bit integers
/// through a table of every value's bin). Loop bounds and pointers are locals: byte stores may
/// alias anything, and would make the compiler reload them at every store.
template <typename T>
void cellCodes(const T* values, const glm::ivec3 dims, const ValueBins& bins, BrickGrid& grid,
  int threads)
{
  const int nx = dims.x;
  const int ny = dims.y;
  const int cx = dims.x - 1;
  const int cy = dims.y - 1;
  const int cz = dims.z - 1;
  const int f = grid.fine.size;
  const int fineBricksX = grid.fine.bricks.x;
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  constexpr bool small = std::is_integral<T>::value && sizeof(T) <= 2;
  std::vector<std::uint8_t> binOf;
  if (small)
  {
    const long lowest = static_cast<long>(std::numeric_limits<T>::min());
    const long count = static_cast<long>(std::numeric_limits<T>::max()) - lowest + 1;
    binOf.resize(static_cast<std::size_t>(count));
    for (long v = 0; v < count; ++v)
    {
      binOf[static_cast<std::size_t>(v)] =
        static_cast<std::uint8_t>(bins.bin(static_cast<float>(static_cast<T>(v + lowest))));
    }
  }
  const std::uint8_t* binTable = binOf.data();
  // x 16 / span for span 1..256, exactly, by a multiplication: (x 16 reciprocal) >> 24 is
  // floor(x 16 / span) for 0 <= x < span (the error, under 2^12 / 2^24, never reaches 1 / span).
  std::uint32_t reciprocal[ValueBins::Count + 1] = {};
  for (int span = 1; span <= ValueBins::Count; ++span)
  {
    reciprocal[span] = static_cast<std::uint32_t>(((1u << 24) + span - 1) / span);
  }
  std::uint8_t* const codes = grid.cells.data();
  const std::uint8_t* const fineRanges = grid.fine.ranges.data();
  const int slabs = std::min(cz, 8 * std::max(threads, 1));
  parallelFor(slabs, threads,
    [&, codes, fineRanges, binTable](int slab, int)
    {
      const int k0 = static_cast<int>(static_cast<long long>(cz) * slab / slabs);
      const int k1 = static_cast<int>(static_cast<long long>(cz) * (slab + 1) / slabs);
      // The bins of voxel planes k and k + 1 (EmptyLow on the low side and EmptyHigh on the
      // high side where not finite).
      std::vector<std::uint8_t> buffer(6 * plane + 2 * static_cast<std::size_t>(cx));
      std::uint8_t* binLow[2] = { buffer.data(), buffer.data() + plane };
      std::uint8_t* binHigh[2] = { buffer.data() + 2 * plane, buffer.data() + 3 * plane };
      std::uint8_t* const low = buffer.data() + 4 * plane;
      std::uint8_t* const high = buffer.data() + 5 * plane;
      std::uint8_t* const cellLow = buffer.data() + 6 * plane;
      std::uint8_t* const cellHigh = cellLow + cx;
      auto planeBins = [&](int z, int into)
      {
        const T* in = values + plane * static_cast<std::size_t>(z);
        std::uint8_t* const lo = binLow[into];
        std::uint8_t* const hi = binHigh[into];
        for (std::size_t at = 0; at < plane; ++at)
        {
          if constexpr (small)
          {
            const std::uint8_t b = binTable[static_cast<std::size_t>(
              static_cast<long>(in[at]) - static_cast<long>(std::numeric_limits<T>::min()))];
            lo[at] = b;
            hi[at] = b;
          }
          else
          {
            const float v = static_cast<float>(in[at]);
            const bool finite = std::isfinite(v);
            const int b = finite ? bins.bin(v) : 0;
            lo[at] = static_cast<std::uint8_t>(finite ? b : EmptyLow);
            hi[at] = static_cast<std::uint8_t>(finite ? b : EmptyHigh);
          }
        }
      };
      for (int k = k0; k < k1; ++k)
      {
        if (k == k0)
        {
          planeBins(k, k % 2);
        }
        planeBins(k + 1, (k + 1) % 2);
        const std::uint8_t* const la = binLow[0];
        const std::uint8_t* const lb = binLow[1];
        const std::uint8_t* const ha = binHigh[0];
        const std::uint8_t* const hb = binHigh[1];
        for (std::size_t at = 0; at < plane; ++at)
        {
          low[at] = std::min(la[at], lb[at]);
          high[at] = std::max(ha[at], hb[at]);
        }
        const int fk = k / f;
        for (int j = 0; j < cy; ++j)
        {
          const std::uint8_t* const l0 = low + static_cast<std::size_t>(nx) * j;
          const std::uint8_t* const l1 = l0 + nx;
          const std::uint8_t* const h0 = high + static_cast<std::size_t>(nx) * j;
          const std::uint8_t* const h1 = h0 + nx;
          for (int i = 0; i < cx; ++i)
          {
            cellLow[i] = std::min(std::min(l0[i], l0[i + 1]), std::min(l1[i], l1[i + 1]));
            cellHigh[i] = std::max(std::max(h0[i], h0[i + 1]), std::max(h1[i], h1[i + 1]));
          }
          std::uint8_t* const out =
            codes + static_cast<std::size_t>(cx) * (j + static_cast<std::size_t>(cy) * k);
          const std::uint8_t* const fineRow =
            fineRanges + 2 * grid.fine.index(glm::ivec3(0, j / f, fk));
          for (int bi = 0; bi < fineBricksX; ++bi)
          {
            const int base = fineRow[2 * bi];
            const int span = fineRow[2 * bi + 1] - base + 1;
            const std::uint32_t r = span > 0 ? reciprocal[span] : 0;
            const int end = std::min((bi + 1) * f, cx);
            for (int i = bi * f; i < end; ++i)
            {
              const int lo = cellLow[i];
              const int hi = cellHigh[i];
              out[i] = lo > hi || span <= 0
                ? BrickGrid::EmptyCell
                : static_cast<std::uint8_t>(
                    ((static_cast<std::uint32_t>(lo - base) * 16u * r) >> 24) << 4 |
                    ((static_cast<std::uint32_t>(hi - base) * 16u * r) >> 24));
            }
          }
        }
      }
    });
}

template <typename T>
void cellCodesOf(
  const Field<T>&, const VolumeView& volume, const ValueBins& bins, BrickGrid& grid, int threads)
{
  cellCodes(static_cast<const T*>(volume.data), volume.dims, bins, grid, threads);
}

BrickGrid computeBrickGrid(const VolumeView& volume, const ValueBins& bins, int coarseSize,
  int fineSize, int threads, bool withCells)
{
  BrickGrid grid;
  grid.bins = bins;
  grid.dims = volume.dims;
  const int c = std::max(coarseSize, 1);
  const int f = fineSize >= 1 && c % fineSize == 0 ? fineSize : c;
  grid.fine.size = f;
  grid.fine.bricks = (volume.dims - 1 + f - 1) / f;
  const glm::ivec3 nf = grid.fine.bricks;
  grid.fine.ranges.assign(2 * static_cast<std::size_t>(nf.x) * nf.y * nf.z, 0);
  dispatchField(volume, [&](const auto& field) { fineRanges(field, bins, grid.fine, threads); });
  if (withCells && volume.dims.x >= 2 && volume.dims.y >= 2 && volume.dims.z >= 2)
  {
    const glm::ivec3 cells = volume.dims - 1;
    grid.cells.assign(static_cast<std::size_t>(cells.x) * cells.y * cells.z, BrickGrid::EmptyCell);
    dispatchField(volume, [&](const auto& field) { cellCodesOf(field, volume, bins, grid, threads); });
  }

  // A coarse brick's voxels are those of the fine bricks inside it.
  grid.coarse.size = c;
  grid.coarse.bricks = (volume.dims - 1 + c - 1) / c;
  const glm::ivec3 nc = grid.coarse.bricks;
  grid.coarse.ranges.assign(2 * static_cast<std::size_t>(nc.x) * nc.y * nc.z, 0);
  const int r = c / f;
  for (int bk = 0; bk < nc.z; ++bk)
  {
    for (int bj = 0; bj < nc.y; ++bj)
    {
      for (int bi = 0; bi < nc.x; ++bi)
      {
        std::uint8_t lo = EmptyLow;
        std::uint8_t hi = EmptyHigh;
        const glm::ivec3 first = glm::ivec3(bi, bj, bk) * r;
        const glm::ivec3 end = glm::min(first + r, nf);
        for (int k = first.z; k < end.z; ++k)
        {
          for (int j = first.y; j < end.y; ++j)
          {
            for (int i = first.x; i < end.x; ++i)
            {
              const std::uint8_t* range = &grid.fine.ranges[2 * grid.fine.index({ i, j, k })];
              lo = std::min(lo, range[0]);
              hi = std::max(hi, range[1]);
            }
          }
        }
        std::uint8_t* out = &grid.coarse.ranges[2 * grid.coarse.index({ bi, bj, bk })];
        out[0] = lo;
        out[1] = hi;
      }
    }
  }
  return grid;
}

void binCoordinates(const ValueBins& bins, const TransferTable& table, float* from, float* to)
{
  // The end bins also hold every value beyond the bins' range (ValueBins::bin clamps): they
  // reach the ends of the table. Two table entries of margin elsewhere: a float trilinear sample
  // may round a little outside the values it interpolates.
  const int n = ValueBins::Count;
  for (int b = 0; b < n; ++b)
  {
    from[b] = b == 0 ? 0.0f : table.coordinate(static_cast<float>(bins.binLow(b))) - 2.0f;
    to[b] = b == n - 1 ? std::numeric_limits<float>::max()
                       : table.coordinate(static_cast<float>(bins.binHigh(b))) + 2.0f;
  }
}

std::vector<std::uint8_t> rangeVisibility(const ValueBins& bins, const TransferTable& table)
{
  const int n = ValueBins::Count;
  std::vector<std::uint8_t> visible(static_cast<std::size_t>(n) * n, 0);
  if (table.empty())
  {
    return visible;
  }
  std::vector<float> from(n);
  std::vector<float> to(n);
  binCoordinates(bins, table, from.data(), to.data());
  for (int high = 0; high < n; ++high)
  {
    for (int low = 0; low <= high; ++low)
    {
      visible[static_cast<std::size_t>(high) * n + low] =
        table.transparentBetween(from[low], to[high]) ? 0 : 1;
    }
  }
  return visible;
}

std::vector<std::uint8_t> rangeVisibility(const std::vector<float>& rangeOpacity, float threshold)
{
  const int n = ValueBins::Count;
  std::vector<std::uint8_t> visible(static_cast<std::size_t>(n) * n, 0);
  for (int high = 0; high < n; ++high)
  {
    for (int low = 0; low <= high; ++low)
    {
      const std::size_t at = static_cast<std::size_t>(high) * n + low;
      visible[at] = rangeOpacity[at] > threshold ? 1 : 0;
    }
  }
  return visible;
}

std::vector<std::uint8_t> rangeVisibility(
  const ValueBins& bins, const std::vector<double>& isoValues)
{
  const int n = ValueBins::Count;
  std::vector<std::uint8_t> visible(static_cast<std::size_t>(n) * n, 0);
  for (int high = 0; high < n; ++high)
  {
    for (int low = 0; low <= high; ++low)
    {
      const double a = low == 0 ? -std::numeric_limits<double>::infinity() : bins.binLow(low);
      const double z =
        high == n - 1 ? std::numeric_limits<double>::infinity() : bins.binHigh(high);
      for (double iso : isoValues)
      {
        if (iso >= a && iso <= z)
        {
          visible[static_cast<std::size_t>(high) * n + low] = 1;
          break;
        }
      }
    }
  }
  return visible;
}

std::vector<std::uint8_t> brickVisibility(
  const BrickLevel& level, const std::vector<std::uint8_t>& rangeVisible)
{
  std::vector<std::uint8_t> visible(level.count(), 0);
  for (std::size_t b = 0; b < visible.size(); ++b)
  {
    const std::uint8_t lo = level.ranges[2 * b];
    const std::uint8_t hi = level.ranges[2 * b + 1];
    visible[b] = lo <= hi ? rangeVisible[static_cast<std::size_t>(hi) * ValueBins::Count + lo] : 0;
  }
  return visible;
}

FineOccupancy computeFineOccupancy(
  const BrickGrid& grid, const std::vector<std::uint8_t>& rangeVisible, int threads)
{
  FineOccupancy occupancy;
  const int r = grid.fine.size > 0 ? grid.coarse.size / grid.fine.size : 0;
  if (r < 2 || r > FineOccupancy::MaxRatio || r * grid.fine.size != grid.coarse.size ||
    rangeVisible.size() != static_cast<std::size_t>(ValueBins::Count) * ValueBins::Count)
  {
    return occupancy;
  }
  occupancy.ratio = r;
  for (int a = 0; a < 3; ++a)
  {
    for (int lo = 0; lo < r; ++lo)
    {
      for (int hi = lo; hi < r; ++hi)
      {
        std::uint64_t bits = 0;
        for (int z = 0; z < r; ++z)
        {
          for (int y = 0; y < r; ++y)
          {
            for (int x = 0; x < r; ++x)
            {
              const int c = a == 0 ? x : (a == 1 ? y : z);
              if (c >= lo && c <= hi)
              {
                bits |= std::uint64_t(1) << (x + r * (y + r * z));
              }
            }
          }
        }
        occupancy.axis[a][lo][hi] = bits;
      }
    }
  }
  const glm::ivec3 coarse = grid.coarse.bricks;
  const glm::ivec3 fine = grid.fine.bricks;
  // A range that holds a visible one is visible (every rangeVisibility is so): the ranges
  // [low, high] that are visible are those with high >= firstVisible[low], a table of 256
  // entries (for the bricks' ranges, one look in the first-level cache each).
  const int n = ValueBins::Count;
  int firstVisible[ValueBins::Count];
  for (int low = 0; low < n; ++low)
  {
    firstVisible[low] = n;
    for (int high = low; high < n; ++high)
    {
      const bool visible = rangeVisible[static_cast<std::size_t>(high) * n + low] != 0;
      if (visible && firstVisible[low] == n)
      {
        firstVisible[low] = high;
      }
      if (!visible && firstVisible[low] < n)
      {
        occupancy.ratio = 0; // not monotonic: no masks (leaping goes on without them)
        return occupancy;
      }
    }
  }
  occupancy.masks.assign(grid.coarse.count(), 0);
  const std::vector<std::uint8_t> coarseVisible = brickVisibility(grid.coarse, rangeVisible);
  const std::uint8_t* fineRanges = grid.fine.ranges.data();
  // One item per slab of coarse bricks (z), its fine bricks in memory order (x fastest); a
  // coarse brick that is invisible has no visible fine brick (its range holds theirs).
  parallelFor(coarse.z, threads, [&](int cz, int)
  {
    for (int fz = cz * r; fz < std::min((cz + 1) * r, fine.z); ++fz)
    {
      for (int fy = 0; fy < fine.y; ++fy)
      {
        const int cy = fy / r;
        const std::size_t coarseRow = grid.coarse.index(glm::ivec3(0, cy, cz));
        const std::size_t fineRow = grid.fine.index(glm::ivec3(0, fy, fz));
        const int bitRow = r * ((fy - cy * r) + r * (fz - cz * r));
        for (int cx = 0; cx < coarse.x; ++cx)
        {
          if (!coarseVisible[coarseRow + cx])
          {
            continue;
          }
          std::uint64_t bits = 0;
          for (int fx = cx * r; fx < std::min((cx + 1) * r, fine.x); ++fx)
          {
            // (An empty range, low > high, is never visible: firstVisible[low] >= low.)
            const std::uint8_t* range = &fineRanges[2 * (fineRow + fx)];
            const bool visible = range[1] >= firstVisible[range[0]];
            bits |= static_cast<std::uint64_t>(visible) << (bitRow + fx - cx * r);
          }
          occupancy.masks[coarseRow + cx] |= bits;
        }
      }
    }
  });
  return occupancy;
}

std::vector<float> visibleBrickFaces(const BrickLevel& level, const glm::ivec3& dims,
  const std::vector<std::uint8_t>& visible, double margin, double boxMargin)
{
  std::vector<float> triangles;
  if (visible.size() != level.count())
  {
    return triangles;
  }
  const glm::ivec3 n = level.bricks;
  auto isVisible = [&](const glm::ivec3& b)
  {
    return b.x >= 0 && b.y >= 0 && b.z >= 0 && b.x < n.x && b.y < n.y && b.z < n.z &&
      visible[level.index(b)] != 0;
  };
  for (int k = 0; k < n.z; ++k)
  {
    for (int j = 0; j < n.y; ++j)
    {
      for (int i = 0; i < n.x; ++i)
      {
        const glm::ivec3 brick(i, j, k);
        if (!isVisible(brick))
        {
          continue;
        }
        glm::dvec3 lo;
        glm::dvec3 hi;
        level.box(brick, dims, lo, hi);
        for (int axis = 0; axis < 3; ++axis)
        {
          lo[axis] -= margin + (brick[axis] == 0 ? boxMargin : 0.0);
          hi[axis] += margin + (brick[axis] == n[axis] - 1 ? boxMargin : 0.0);
        }
        for (int axis = 0; axis < 3; ++axis)
        {
          for (int side = 0; side < 2; ++side)
          {
            glm::ivec3 neighbour = brick;
            neighbour[axis] += side ? 1 : -1;
            if (isVisible(neighbour))
            {
              continue; // inside the visible region
            }
            // The face's four corners: `axis` fixed, the other two axes spanning the box.
            const int u = (axis + 1) % 3;
            const int v = (axis + 2) % 3;
            glm::dvec3 corner[4];
            for (int c = 0; c < 4; ++c)
            {
              corner[c][axis] = side ? hi[axis] : lo[axis];
              corner[c][u] = (c == 1 || c == 2) ? hi[u] : lo[u];
              corner[c][v] = (c >= 2) ? hi[v] : lo[v];
            }
            for (int t : { 0, 1, 2, 0, 2, 3 })
            {
              triangles.push_back(static_cast<float>(corner[t].x));
              triangles.push_back(static_cast<float>(corner[t].y));
              triangles.push_back(static_cast<float>(corner[t].z));
            }
          }
        }
      }
    }
  }
  return triangles;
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

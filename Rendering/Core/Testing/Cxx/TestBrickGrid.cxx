// The brick grid of empty-space skipping is conservative: every trilinear value in a brick lies
// within the brick's bins, and touching bricks' ranges overlap; visibility follows the table
// exactly; the faces bound the visible region; the range-opacity table takes the largest bin
// opacity; composite leaping at every level (coarse, fine, cells) is bit-identical to no
// leaping, the cells taking fewer samples where the step is under a cell and none otherwise;
// the fine bricks' occupancy masks are exact, and leaping with them is bit-identical too, with
// fewer bricks looked at.
#include "hvCulling.h"
#include "hvRayCaster.h"
#include "hvTestCheck.h"
#include "hvTestFields.h"
#include "hvTransferTable.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <iostream>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace
{
/// Composite rays through blobs (a steep and a smooth transfer function, a step under a cell and
/// one over it, with jitter): without leaping, leaping over coarse and fine bricks, and over the
/// cells too.
int compositeLeapLevels()
{
  int failures = 0;
  const int n = 36;
  const std::vector<std::uint8_t> values = hvtest::blobField<std::uint8_t>(
    n, { { 9, 11, 26 }, { 25, 22, 10 }, { 18, 27, 20 } }, 250.0, 14.0, 255.0);
  const hv::VolumeView view{ values.data(), hv::ScalarType::UInt8, { n, n, n } };
  const hv::ValueBins bins(0.0, 255.0);
  const hv::BrickGrid bricks = hv::computeBrickGrid(view, bins, 8, 2, 2);
  const hv::BrickGrid cells = hv::computeBrickGrid(view, bins, 8, 2, 2, true);
  HV_CHECK(!bricks.hasCells() && cells.hasCells());
  const glm::dmat4 camera =
    glm::lookAt(glm::dvec3(65, 50, 55), glm::dvec3(18, 18, 18), glm::dvec3(0, 0, 1));
  const int size = 48;
  for (int tf = 0; tf < 2; ++tf)
  {
    for (double step : { 0.5, 2.0 })
    {
      for (bool jitter : { false, true })
      {
        const int table = 256;
        std::vector<float> rgb(3 * table);
        std::vector<float> alpha(table);
        for (int i = 0; i < table; ++i)
        {
          rgb[3 * i] = i / 255.0f;
          rgb[3 * i + 1] = 1.0f - i / 255.0f;
          rgb[3 * i + 2] = 0.5f;
          // Steep: a surface at 120; smooth: a ramp from 60 to 200.
          alpha[i] = tf == 0 ? (i < 120 ? 0.0f : 1.0f)
                             : std::min(std::max((i - 60.0f) / 140.0f, 0.0f), 1.0f) * 0.3f;
        }
        hv::TransferTable t;
        t.build(rgb.data(), alpha.data(), table, 0.0, 255.0, step, 1.0);
        const std::vector<std::uint8_t> visible = hv::rangeVisibility(bins, t);
        hv::RayCastFrame frame;
        frame.volume = view;
        frame.worldToNdc = glm::perspective(glm::radians(35.0), 1.0, 5.0, 200.0) * camera;
        frame.width = frame.height = size;
        frame.table = &t;
        frame.sampleDistance = step;
        frame.jitter = jitter;
        frame.threads = 2;
        std::vector<float> plain(4 * size * size);
        std::vector<float> coarse(plain.size());
        std::vector<float> fine(plain.size());
        const hv::RayCastStatistics full = hv::castRays(frame, plain.data());
        frame.rangeVisible = visible.data();
        frame.bricks = &bricks;
        const hv::RayCastStatistics two = hv::castRays(frame, coarse.data());
        frame.bricks = &cells;
        const hv::RayCastStatistics three = hv::castRays(frame, fine.data());
        std::cout << (tf == 0 ? "steep" : "smooth") << " step " << step
                  << (jitter ? " jittered" : "") << ": samples " << full.samples
                  << " without leaping, " << two.samples << " bricks, " << three.samples
                  << " bricks and cells; oracle " << full.oracleSamples << "\n";
        // The fine bricks' occupancy masks: leaps across a coarse brick at once where its box
        // of fine bricks ahead is empty (only where steps touch: under a fine brick).
        const hv::FineOccupancy masks = hv::computeFineOccupancy(bricks, visible, 2);
        const hv::FineOccupancy cellMasks = hv::computeFineOccupancy(cells, visible, 2);
        HV_CHECK(masks.ratio == 4 && cellMasks.ratio == 4);
        std::vector<float> masked(plain.size());
        std::vector<float> maskedCells(plain.size());
        frame.bricks = &bricks;
        frame.fineOccupancy = &masks;
        const hv::RayCastStatistics four = hv::castRays(frame, masked.data());
        frame.bricks = &cells;
        frame.fineOccupancy = &cellMasks;
        const hv::RayCastStatistics five = hv::castRays(frame, maskedCells.data());
        frame.fineOccupancy = nullptr;
        std::cout << "  with the occupancy masks: samples " << four.samples << " bricks, "
                  << five.samples << " bricks and cells; bricks leapt " << two.bricksLeapt
                  << " -> " << four.bricksLeapt << ", " << three.bricksLeapt << " -> "
                  << five.bricksLeapt << "\n";
        HV_CHECK(std::memcmp(plain.data(), masked.data(), sizeof(float) * plain.size()) == 0);
        HV_CHECK(std::memcmp(plain.data(), maskedCells.data(), sizeof(float) * plain.size()) == 0);
        HV_CHECK(four.samples <= two.samples && five.samples <= three.samples);
        HV_CHECK(four.samples >= full.oracleSamples && five.samples >= full.oracleSamples);
        HV_CHECK(four.oracleSamples == full.oracleSamples && five.oracleSamples == full.oracleSamples);
        // (Steps of 2 voxels touch fine bricks of 2 cells too where no axis of the ray's
        // direction reaches 0.99, as here: every view leaps coarse bricks at once somewhere.)
        HV_CHECK(four.bricksLeapt < two.bricksLeapt && five.bricksLeapt < three.bricksLeapt);
        HV_CHECK(std::memcmp(plain.data(), coarse.data(), sizeof(float) * plain.size()) == 0);
        HV_CHECK(std::memcmp(plain.data(), fine.data(), sizeof(float) * plain.size()) == 0);
        HV_CHECK(two.samples < full.samples);
        HV_CHECK(step < 1.0 ? three.samples < two.samples : three.samples == two.samples);
        HV_CHECK(three.samples >= full.oracleSamples);
        HV_CHECK(full.oracleSamples == two.oracleSamples && two.oracleSamples == three.oracleSamples);
        float largest = 0.0f;
        for (float v : plain)
        {
          largest = std::max(largest, v);
        }
        HV_CHECK(largest > 0.01f); // the view sees something
      }
    }
  }
  return failures;
}

/// The occupancy masks: one bit per fine brick of each coarse brick, set exactly where
/// brickVisibility says the fine brick is visible; none where a coarse brick holds more than 4
/// (or only 1) fine bricks along an axis, or where the visibility is not monotonic.
int fineOccupancyMasks()
{
  int failures = 0;
  const glm::ivec3 dims(23, 17, 30);
  std::vector<std::uint8_t> values(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
  std::mt19937 random(7);
  for (std::uint8_t& v : values)
  {
    v = static_cast<std::uint8_t>(random() % 256);
  }
  // Mostly low values, with a few high voxels: bricks of every visibility.
  for (std::uint8_t& v : values)
  {
    v = v < 250 ? static_cast<std::uint8_t>(v / 8) : v;
  }
  const hv::VolumeView view{ values.data(), hv::ScalarType::UInt8, dims };
  const hv::ValueBins bins(0.0, 255.0);
  std::vector<float> rgb(3 * 256, 1.0f);
  std::vector<float> alpha(256);
  for (int i = 0; i < 256; ++i)
  {
    alpha[i] = i > 200 ? 0.5f : 0.0f;
  }
  hv::TransferTable table;
  table.build(rgb.data(), alpha.data(), 256, 0.0, 255.0, 0.5, 1.0);
  const std::vector<std::uint8_t> rangeVisible = hv::rangeVisibility(bins, table);
  const int sizes[][2] = { { 8, 2 }, { 6, 2 }, { 4, 2 }, { 9, 3 }, { 8, 8 }, { 16, 2 } };
  for (const auto& size : sizes)
  {
    const hv::BrickGrid grid = hv::computeBrickGrid(view, bins, size[0], size[1], 1);
    for (int threads : { 1, 3 })
    {
      const hv::FineOccupancy occupancy = hv::computeFineOccupancy(grid, rangeVisible, threads);
      const int ratio = size[0] / size[1];
      if (ratio < 2 || ratio > 4)
      {
        HV_CHECK(occupancy.empty() && occupancy.masks.empty());
        continue;
      }
      HV_CHECK(occupancy.ratio == ratio && occupancy.masks.size() == grid.coarse.count());
      if (occupancy.masks.size() != grid.coarse.count())
      {
        continue;
      }
      const std::vector<std::uint8_t> fineVisible = hv::brickVisibility(grid.fine, rangeVisible);
      int visibleFine = 0;
      int wrong = 0;
      for (int z = 0; z < grid.fine.bricks.z; ++z)
        for (int y = 0; y < grid.fine.bricks.y; ++y)
          for (int x = 0; x < grid.fine.bricks.x; ++x)
          {
            const glm::ivec3 f(x, y, z);
            const glm::ivec3 c = f / ratio;
            const glm::ivec3 local = f - c * ratio;
            const bool bit = (occupancy.masks[grid.coarse.index(c)] >>
                               (local.x + ratio * (local.y + ratio * local.z))) & 1u;
            wrong += bit != (fineVisible[grid.fine.index(f)] != 0) ? 1 : 0;
            visibleFine += fineVisible[grid.fine.index(f)] ? 1 : 0;
          }
      // No bit for a fine brick beyond the volume (coarse bricks at the border are partial).
      int stray = 0;
      for (int z = 0; z < grid.coarse.bricks.z; ++z)
        for (int y = 0; y < grid.coarse.bricks.y; ++y)
          for (int x = 0; x < grid.coarse.bricks.x; ++x)
          {
            const glm::ivec3 c(x, y, z);
            for (int bit = 0; bit < ratio * ratio * ratio; ++bit)
            {
              const glm::ivec3 f = c * ratio +
                glm::ivec3(bit % ratio, (bit / ratio) % ratio, bit / (ratio * ratio));
              const bool set = (occupancy.masks[grid.coarse.index(c)] >> bit) & 1u;
              stray += set && !glm::all(glm::lessThan(f, grid.fine.bricks)) ? 1 : 0;
            }
          }
      std::cout << "occupancy " << size[0] << "/" << size[1] << ", " << threads
                << " threads: " << visibleFine << " of " << grid.fine.count()
                << " fine bricks visible, " << wrong << " bits wrong, " << stray << " stray\n";
      HV_CHECK(wrong == 0 && stray == 0);
      HV_CHECK(visibleFine > 0 && visibleFine < static_cast<int>(grid.fine.count()));
      // The box of fine bricks [lo, hi]: exactly the bits of the bricks inside it.
      const glm::ivec3 lo(0, 1, ratio - 1);
      const glm::ivec3 hi(ratio - 1, 1, ratio - 1);
      int boxWrong = 0;
      for (int bit = 0; bit < ratio * ratio * ratio; ++bit)
      {
        const glm::ivec3 f(bit % ratio, (bit / ratio) % ratio, bit / (ratio * ratio));
        const bool inside = glm::all(glm::greaterThanEqual(f, lo)) && glm::all(glm::lessThanEqual(f, hi));
        boxWrong += (((occupancy.box(lo, hi) >> bit) & 1u) != 0) != inside ? 1 : 0;
      }
      HV_CHECK(boxWrong == 0);
    }
    // A visibility that is not monotonic (a range visible, one holding it not): no masks.
    std::vector<std::uint8_t> odd(rangeVisible.size(), 0);
    odd[10 * hv::ValueBins::Count + 0] = 1;
    HV_CHECK(hv::computeFineOccupancy(grid, odd, 1).empty());
  }
  return failures;
}
}

int TestBrickGrid(int, char*[])
{
  int failures = compositeLeapLevels();
  failures += fineOccupancyMasks();
  const glm::ivec3 dims(9, 7, 5);
  std::vector<std::uint8_t> values(dims.x * dims.y * dims.z, 0);
  // One bright voxel at (4, 3, 2).
  values[4 + dims.x * (3 + dims.y * 2)] = 200;
  hv::VolumeView view{ values.data(), hv::ScalarType::UInt8, dims };
  const hv::ValueBins bins(0.0, 200.0);
  const int bright = bins.bin(200.0);

  for (int coarse : { 1, 2, 3, 4, 8 })
  {
    const int fine = coarse % 2 == 0 ? 2 : coarse;
    const hv::BrickGrid g = hv::computeBrickGrid(view, bins, coarse, fine, 2);
    HV_CHECK(g.fine.size == fine && g.coarse.size == coarse);
    for (const hv::BrickLevel* level : { &g.fine, &g.coarse })
    {
      const int b = level->size;
      HV_CHECK(level->bricks.x == (dims.x - 1 + b - 1) / b);
      HV_CHECK(level->count() ==
        static_cast<std::size_t>(level->bricks.x) * level->bricks.y * level->bricks.z);
      for (int bk = 0; bk < level->bricks.z; ++bk)
        for (int bj = 0; bj < level->bricks.y; ++bj)
          for (int bi = 0; bi < level->bricks.x; ++bi)
          {
            const std::uint8_t* range = &level->ranges[2 * level->index({ bi, bj, bk })];
            HV_CHECK(range[0] == 0);
            // The brick's voxels [b B, (b + 1) B].
            auto holds = [&](int brick, int voxel)
            { return voxel >= brick * b && voxel <= (brick + 1) * b; };
            const bool expectBright = holds(bi, 4) && holds(bj, 3) && holds(bk, 2);
            HV_CHECK((range[1] == bright) == expectBright);
          }
    }
  }

  // Every value in a brick lies within its bins (random data, random points), and the ranges of
  // bricks that touch overlap.
  {
    const glm::ivec3 d(21, 18, 13);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> value(-50.0f, 50.0f);
    std::vector<float> data(d.x * d.y * d.z);
    for (float& v : data)
      v = value(random);
    const hv::VolumeView fv{ data.data(), hv::ScalarType::Float32, d };
    const hv::Field<float> field(fv);
    const hv::ValueBins fb(-50.0, 50.0);
    const hv::BrickGrid g = hv::computeBrickGrid(fv, fb, 4, 2, 2);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int outside = 0;
    int apart = 0;
    for (const hv::BrickLevel* level : { &g.fine, &g.coarse })
    {
      for (int n = 0; n < 20000; ++n)
      {
        const glm::ivec3 b(static_cast<int>(unit(random) * level->bricks.x),
          static_cast<int>(unit(random) * level->bricks.y),
          static_cast<int>(unit(random) * level->bricks.z));
        glm::dvec3 lo, hi;
        level->box(b, d, lo, hi);
        const glm::dvec3 p = lo + glm::dvec3(unit(random), unit(random), unit(random)) * (hi - lo);
        const std::uint8_t* range = &level->ranges[2 * level->index(b)];
        const int bin = fb.bin(field.sample(glm::vec3(p)));
        outside += (bin < range[0] || bin > range[1]) ? 1 : 0;
        const glm::ivec3 t = glm::clamp(b + glm::ivec3(static_cast<int>(unit(random) * 3) - 1,
                                          static_cast<int>(unit(random) * 3) - 1,
                                          static_cast<int>(unit(random) * 3) - 1),
          glm::ivec3(0), level->bricks - 1);
        const std::uint8_t* other = &level->ranges[2 * level->index(t)];
        apart += (other[1] < range[0] || other[0] > range[1]) ? 1 : 0;
      }
    }
    HV_CHECK(outside == 0);
    HV_CHECK(apart == 0);
  }

  // The cell level: every trilinear value in a cell lies within its decoded bins, touching
  // cells' bins overlap, and a cell of a narrow fine brick keeps its exact bins.
  {
    const glm::ivec3 d(19, 14, 11);
    std::mt19937 random(11);
    std::uniform_real_distribution<float> value(-50.0f, 50.0f);
    std::vector<float> data(d.x * d.y * d.z);
    for (float& v : data)
      v = value(random);
    // A smooth corner (narrow ranges) and a non-finite voxel.
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
          data[i + d.x * (j + d.y * k)] = 0.5f * (i + j + k);
    data[10 + d.x * (7 + d.y * 5)] = std::numeric_limits<float>::quiet_NaN();
    const hv::VolumeView fv{ data.data(), hv::ScalarType::Float32, d };
    const hv::Field<float> field(fv);
    const hv::ValueBins fb(-50.0, 50.0);
    HV_CHECK(!hv::computeBrickGrid(fv, fb, 4, 2, 2).hasCells());
    const hv::BrickGrid g = hv::computeBrickGrid(fv, fb, 4, 2, 2, true);
    HV_CHECK(g.cells.size() == static_cast<std::size_t>(d.x - 1) * (d.y - 1) * (d.z - 1));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int outside = 0;
    int apart = 0;
    int wider = 0;
    for (int n = 0; n < 20000; ++n)
    {
      const glm::ivec3 c(static_cast<int>(unit(random) * (d.x - 1)),
        static_cast<int>(unit(random) * (d.y - 1)), static_cast<int>(unit(random) * (d.z - 1)));
      std::uint8_t range[2];
      g.cellRange(c, range);
      const glm::vec3 p(glm::dvec3(c) + glm::dvec3(unit(random), unit(random), unit(random)));
      const float v = field.sample(p);
      if (std::isfinite(v))
      {
        const int bin = fb.bin(v);
        outside += (bin < range[0] || bin > range[1]) ? 1 : 0;
      }
      const glm::ivec3 t = glm::clamp(c + glm::ivec3(static_cast<int>(unit(random) * 3) - 1,
                                        static_cast<int>(unit(random) * 3) - 1,
                                        static_cast<int>(unit(random) * 3) - 1),
        glm::ivec3(0), d - 2);
      std::uint8_t other[2];
      g.cellRange(t, other);
      const bool finite = std::isfinite(field.sample(p)) && std::isfinite(field.sample(glm::vec3(t)));
      apart += (finite && (other[1] < range[0] || other[0] > range[1])) ? 1 : 0;
      // Within the fine brick's bins; exactly the corners' bins where they span at most 16.
      const std::uint8_t* fine = &g.fine.ranges[2 * g.fine.index(c / g.fine.size)];
      if (range[0] <= range[1] && (range[0] < fine[0] || range[1] > fine[1]))
      {
        ++wider;
      }
      if (fine[1] - fine[0] < 16)
      {
        int lo = 255;
        int hi = 0;
        for (int corner = 0; corner < 8; ++corner)
        {
          const float x = data[(c.x + (corner & 1)) +
            d.x * ((c.y + (corner >> 1 & 1)) + d.y * (c.z + (corner >> 2)))];
          if (std::isfinite(x))
          {
            lo = std::min(lo, fb.bin(x));
            hi = std::max(hi, fb.bin(x));
          }
        }
        wider += lo <= hi && (range[0] != lo || range[1] != hi) ? 1 : 0;
      }
    }
    HV_CHECK(outside == 0);
    HV_CHECK(apart == 0);
    HV_CHECK(wider == 0);
    // Every cell's code is the encoding of its corners' bins.
    int miscoded = 0;
    for (int k = 0; k + 1 < d.z; ++k)
      for (int j = 0; j + 1 < d.y; ++j)
        for (int i = 0; i + 1 < d.x; ++i)
        {
          int lo = 255;
          int hi = 0;
          for (int corner = 0; corner < 8; ++corner)
          {
            const float x =
              data[(i + (corner & 1)) + d.x * ((j + (corner >> 1 & 1)) + d.y * (k + (corner >> 2)))];
            if (std::isfinite(x))
            {
              lo = std::min(lo, fb.bin(x));
              hi = std::max(hi, fb.bin(x));
            }
          }
          const glm::ivec3 c(i, j, k);
          const std::uint8_t* fine = &g.fine.ranges[2 * g.fine.index(c / g.fine.size)];
          miscoded += g.cells[g.cellIndex(c)] != hv::BrickGrid::encodeCellRange(lo, hi, fine) ? 1 : 0;
        }
    HV_CHECK(miscoded == 0);
  }

  // The same codes from 8- and 16-bit integers (their bins through a table of every value's).
  for (int bits : { 8, 16 })
  {
    const glm::ivec3 d(13, 10, 9);
    std::mt19937 random(bits);
    std::vector<std::uint8_t> small(d.x * d.y * d.z);
    std::vector<std::uint16_t> wide(small.size());
    for (std::size_t at = 0; at < small.size(); ++at)
    {
      // Smooth in part (narrow fine bricks), random elsewhere.
      const int i = static_cast<int>(at % d.x);
      const std::uint32_t v = i < 6 ? 20u * i + 3u : random();
      small[at] = static_cast<std::uint8_t>(v);
      wide[at] = static_cast<std::uint16_t>(bits == 8 ? v & 255u : v * 37u);
    }
    const hv::VolumeView view = bits == 8
      ? hv::VolumeView{ small.data(), hv::ScalarType::UInt8, d }
      : hv::VolumeView{ wide.data(), hv::ScalarType::UInt16, d };
    const hv::ValueBins vb(bits == 8 ? 10.0 : 100.0, bits == 8 ? 200.0 : 60000.0);
    const hv::BrickGrid g = hv::computeBrickGrid(view, vb, 4, 2, 1, true);
    int miscoded = 0;
    for (int k = 0; k + 1 < d.z; ++k)
      for (int j = 0; j + 1 < d.y; ++j)
        for (int i = 0; i + 1 < d.x; ++i)
        {
          int lo = 255;
          int hi = 0;
          for (int corner = 0; corner < 8; ++corner)
          {
            const std::size_t at =
              (i + (corner & 1)) + d.x * ((j + (corner >> 1 & 1)) + d.y * (k + (corner >> 2)));
            const float x = bits == 8 ? small[at] : wide[at];
            lo = std::min(lo, vb.bin(x));
            hi = std::max(hi, vb.bin(x));
          }
          const glm::ivec3 c(i, j, k);
          const std::uint8_t* fine = &g.fine.ranges[2 * g.fine.index(c / g.fine.size)];
          miscoded += g.cells[g.cellIndex(c)] != hv::BrickGrid::encodeCellRange(lo, hi, fine) ? 1 : 0;
        }
    HV_CHECK(miscoded == 0);
    // The code holds every range of bins inside every fine brick's bins, and an empty one.
    int lost = 0;
    for (int low = 0; low < 256; low += 3)
      for (int high = low; high < 256; high += 5)
        for (int a = low; a <= high; a += 7)
          for (int b = a; b <= high; b += 4)
          {
            const std::uint8_t fine[2] = { static_cast<std::uint8_t>(low),
              static_cast<std::uint8_t>(high) };
            std::uint8_t decoded[2];
            hv::BrickGrid::decodeCellRange(
              hv::BrickGrid::encodeCellRange(a, b, fine), fine, decoded);
            lost += (decoded[0] > a || decoded[1] < b || decoded[0] < low || decoded[1] > high) ? 1 : 0;
            lost += (high - low < 16 && (decoded[0] != a || decoded[1] != b)) ? 1 : 0;
          }
    HV_CHECK(lost == 0);
    const std::uint8_t fine[2] = { 3, 40 };
    std::uint8_t decoded[2];
    hv::BrickGrid::decodeCellRange(hv::BrickGrid::encodeCellRange(9, 8, fine), fine, decoded);
    HV_CHECK(decoded[0] > decoded[1]);
  }

  // A brick of non-finite voxels only is empty; finite neighbours are not affected.
  {
    const glm::ivec3 d(17, 3, 3);
    std::vector<float> data(d.x * d.y * d.z, 1.0f);
    for (int k = 0; k < d.z; ++k)
      for (int j = 0; j < d.y; ++j)
        for (int i = 8; i < d.x; ++i)
          data[i + d.x * (j + d.y * k)] = std::numeric_limits<float>::quiet_NaN();
    const hv::BrickGrid g = hv::computeBrickGrid(
      hv::VolumeView{ data.data(), hv::ScalarType::Float32, d }, hv::ValueBins(0.0, 2.0), 4, 4, 1);
    HV_CHECK(g.coarse.bricks.x == 4);
    HV_CHECK(g.coarse.ranges[0] == g.coarse.ranges[1] && g.coarse.ranges[0] == 128);
    HV_CHECK(g.coarse.ranges[6] > g.coarse.ranges[7]); // brick 3: empty
  }

  // Visibility through the table: opacity only at the top of the range [0, 200].
  {
    const hv::BrickGrid g = hv::computeBrickGrid(view, bins, 4, 2, 1);
    const int size = 201;
    std::vector<float> rgb(3 * size, 1.0f);
    std::vector<float> opacity(size, 0.0f);
    opacity[200] = 0.5f;
    hv::TransferTable table;
    table.build(rgb.data(), opacity.data(), size, 0.0, 200.0, 0.5, 1.0);
    HV_CHECK(table.transparentBetween(0.0f, 190.0f));
    HV_CHECK(!table.transparentBetween(0.0f, 199.5f)); // interpolates towards entry 200
    HV_CHECK(!table.transparentBetween(200.0f, 200.0f));
    const std::vector<std::uint8_t> ranges = hv::rangeVisibility(bins, table);
    // A range is visible exactly where it reaches within two entries of the opaque end.
    const int n = hv::ValueBins::Count;
    for (int high = 0; high < n; ++high)
      for (int low = 0; low <= high; ++low)
      {
        const bool reaches = high == n - 1 || bins.binHigh(high) + 2.0 >= 199.0;
        HV_CHECK((ranges[high * n + low] != 0) == reaches);
      }
    HV_CHECK(ranges[0 * n + 1] == 0); // low > high: empty
    for (const hv::BrickLevel* level : { &g.fine, &g.coarse })
    {
      const std::vector<std::uint8_t> visible = hv::brickVisibility(*level, ranges);
      for (std::size_t b = 0; b < level->count(); ++b)
        HV_CHECK((visible[b] != 0) == (level->ranges[2 * b + 1] == bright));
    }
    // Fully transparent: nothing visible, no faces.
    std::fill(opacity.begin(), opacity.end(), 0.0f);
    table.build(rgb.data(), opacity.data(), size, 0.0, 200.0, 0.5, 1.0);
    const std::vector<std::uint8_t> none =
      hv::brickVisibility(g.coarse, hv::rangeVisibility(bins, table));
    HV_CHECK(std::count(none.begin(), none.end(), 1) == 0);
    HV_CHECK(hv::visibleBrickFaces(g.coarse, dims, none, 0.25).empty());
    // Iso values: ranges that hold one.
    const std::vector<std::uint8_t> iso = hv::brickVisibility(
      g.coarse, hv::rangeVisibility(bins, std::vector<double>{ 100.0 }));
    for (std::size_t b = 0; b < g.coarse.count(); ++b)
      HV_CHECK((iso[b] != 0) == (g.coarse.ranges[2 * b + 1] == bright));
  }

  // Faces: one visible brick has six (12 triangles), two adjacent ones ten (20 triangles), each
  // grown by the margin.
  {
    std::vector<std::uint8_t> zeros(9 * 9 * 9, 0);
    const glm::ivec3 d(9, 9, 9);
    const hv::BrickGrid g = hv::computeBrickGrid(
      hv::VolumeView{ zeros.data(), hv::ScalarType::UInt8, d }, bins, 4, 2, 1);
    std::vector<std::uint8_t> visible(g.coarse.count(), 0);
    visible[g.coarse.index({ 0, 0, 0 })] = 1;
    std::vector<float> faces = hv::visibleBrickFaces(g.coarse, d, visible, 0.25);
    HV_CHECK(faces.size() == 12 * 9);
    float lowest = 1e9f, highest = -1e9f;
    for (float c : faces)
    {
      lowest = std::min(lowest, c);
      highest = std::max(highest, c);
    }
    HV_CHECK_NEAR(lowest, -0.25, 1e-6);
    HV_CHECK_NEAR(highest, 4.25, 1e-6);
    visible[g.coarse.index({ 1, 0, 0 })] = 1;
    faces = hv::visibleBrickFaces(g.coarse, d, visible, 0.25);
    HV_CHECK(faces.size() == 20 * 9);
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

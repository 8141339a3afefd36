// The tail of a ray (RayCastFrame::tailOpacity): once a ray's opacity has reached the threshold,
// what is left of it adds at most 1 - threshold to the pixel. The image with a tail must stay
// within that of the image without one (and differ from it: the tail does something, in fewer
// samples), and leaping in the tail must be lossless: its strides land on the samples the ray
// takes without leaping, bit for bit, also with a jittered lattice, with a tail that starts in the
// first blob and with one from the first sample on; and a step that enters the tail does not
// leap (slabs). Steps in the tail are not refined (a steep table: the refinement threshold changes
// nothing with a tail from the first sample on, and does without a tail). The field is a row of
// blobs along the view with empty space between them, so that rays are well into their tails when
// they leap from one blob to the next. Independent components stride and leap in their tail by
// the same rule: two components of the same field and table, each weighted 1/2 (the model's sum
// is then the one component's), checked the same way.
#include "hvTestCheck.h"
#include "hvTestFields.h"
#include "hvTestRender.h"

#include "hvCulling.h"
#include "hvRayCaster.h"
#include "hvTransferTable.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

namespace
{
constexpr int N = 48;    // points per axis
constexpr int Size = 48; // pixels per image side

using hvtest::Render;
using hvtest::largestDifference;

/// Parallel rays from the side of `towardEye` (slightly oblique by default: steps do not stay
/// in one plane of cells), the view `half` world units either side of the centre; with
/// `components`, as two independent components (each the field and table, weight 1/2).
Render render(const std::vector<std::uint8_t>& values, const hv::TransferTable& table,
  double step, float tail, bool leap, bool jitter,
  const glm::dvec3& towardEye = glm::dvec3(0.08, 0.05, 1.0), double half = 9.0,
  float refinement = hv::RayCastFrame().refinementThreshold, bool components = false)
{
  hv::RayCastFrame frame;
  frame.volume = hv::VolumeView{ values.data(), hv::ScalarType::UInt8, glm::ivec3(N) };
  const glm::dvec3 centre(0.5 * (N - 1));
  const glm::dvec3 eye = centre + 500.0 * glm::normalize(towardEye);
  frame.worldToNdc = glm::ortho(-half, half, -half, half, 1.0, 1000.0) *
    glm::lookAt(eye, centre, glm::dvec3(0, 1, 0));
  frame.width = frame.height = Size;
  frame.table = &table;
  frame.sampleDistance = step;
  frame.unitDistance = 1.0;
  frame.shading.enabled = true;
  frame.shading.ambient = 0.1f;
  frame.shading.diffuse = 0.7f;
  frame.shading.specular = 0.4f;
  frame.shading.specularPower = 20.0f;
  frame.tailOpacity = tail;
  frame.refinementThreshold = refinement;
  frame.jitter = jitter;
  frame.threads = 2;
  hv::BrickGrid grid;
  std::vector<std::uint8_t> visible;
  if (leap)
  {
    grid = hv::computeBrickGrid(frame.volume, hv::ValueBins(0.0, 255.0), 8, 2, 2);
    visible = hv::rangeVisibility(grid.bins, table);
    frame.bricks = &grid;
    frame.rangeVisible = visible.data();
  }
  if (components)
  {
    frame.componentCount = 2;
    for (int c = 0; c < 2; ++c)
    {
      frame.componentVolumes[c] = frame.volume;
      frame.componentTables[c] = &table;
      frame.componentWeights[c] = 0.5f;
      frame.componentShading[c] = frame.shading;
      frame.componentBricks[c] = leap ? &grid : nullptr;
      frame.componentRangeVisible[c] = leap ? visible.data() : nullptr;
    }
  }
  return hvtest::castRays(frame);
}
}

int TestTail(int, char*[])
{
  int failures = 0;
  // Four blobs one behind the other along z, with empty space between them.
  const std::vector<std::uint8_t> values = hvtest::blobField<std::uint8_t>(N,
    { { 23, 24, 6 }, { 24, 23, 18 }, { 23, 23, 30 }, { 24, 24, 42 } }, 250.0, 60.0, 250.0);
  // Smooth: transparent below 40, then an opacity rising with the value, so that a ray reaches
  // its tail inside the first blobs and the rest is dense but not opaque at once.
  const double step = 0.5;
  hv::TransferTable table;
  {
    const int n = 256;
    std::vector<float> rgb(3 * n);
    std::vector<float> alpha(n);
    for (int i = 0; i < n; ++i)
    {
      const double v = i / (n - 1.0);
      rgb[3 * i] = static_cast<float>(0.2 + 0.8 * v);
      rgb[3 * i + 1] = static_cast<float>(0.9 - 0.7 * v);
      rgb[3 * i + 2] = static_cast<float>(0.4 + 0.3 * std::sin(9.0 * v));
      alpha[i] = i < 40 ? 0.0f : static_cast<float>(0.5 * (i - 40) / (n - 41.0));
    }
    table.build(rgb.data(), alpha.data(), n, 0.0, 255.0, step, 1.0);
  }
  const float tail = hv::RayCastFrame().tailOpacity;
  HV_CHECK(tail == 0.95f); // the documented default

  for (const bool components : { false, true })
  {
  std::cout << (components ? "two independent components:\n" : "one component:\n");
  auto cast = [&](float t, bool leap, bool jitter)
  {
    return render(values, table, step, t, leap, jitter, glm::dvec3(0.08, 0.05, 1.0), 9.0,
      hv::RayCastFrame().refinementThreshold, components);
  };
  const Render none = cast(1.0f, true, false);
  const Render withTail = cast(tail, true, false);
  const Render tailNoLeap = cast(tail, false, false);
  std::cout << "samples: no tail " << none.stats.samples << ", tail " << withTail.stats.samples
            << ", tail without leaping " << tailNoLeap.stats.samples << "; bricks leapt "
            << withTail.stats.bricksLeapt << " (no tail " << none.stats.bricksLeapt << ")\n";

  // Rays that reach their tail: the opacity accumulated, and the tail is stepped in strides.
  int deep = 0;
  for (int p = 0; p < Size * Size; ++p)
  {
    deep += none.rgba[4 * p + 3] > 0.99f ? 1 : 0;
  }
  std::cout << "rays past 0.99 opacity: " << deep << "\n";
  HV_CHECK(deep > Size * Size / 10);
  HV_CHECK(withTail.stats.samples < none.stats.samples * 9 / 10);

  // A threshold that is not a number is no tail (a careless setting, not a crash or strides
  // from the first sample on).
  HV_CHECK(largestDifference(cast(std::nanf(""), true, false).rgba, none.rgba) == 0.0f);

  // What the tail changes is weighed by what is left of the ray there: at most 1 - tail.
  const float change = largestDifference(none.rgba, withTail.rgba);
  std::cout << "largest change by the tail: " << change << " (bound " << 1.0f - tail << ")\n";
  HV_CHECK(change > 1e-4f);
  HV_CHECK(change <= (1.0f - tail) + 1e-5f);

  // Leaping in the tail lands on the stride's own samples: bit for bit.
  HV_CHECK(withTail.stats.bricksLeapt > 0);
  HV_CHECK(withTail.stats.samples < tailNoLeap.stats.samples);
  HV_CHECK(largestDifference(withTail.rgba, tailNoLeap.rgba) == 0.0f);
  // Also where the tail starts in the first blob (0.5) and from the first sample on (0: strides
  // of 2, then 4, then 8, from every piece's start), with and without jitter.
  const float tails[] = { tail, 0.5f, 0.001f, 0.0f };
  for (const float t : tails)
  {
    for (const bool jitter : { false, true })
    {
      const Render a = cast(t, true, jitter);
      const Render b = cast(t, false, jitter);
      std::cout << "tail " << t << (jitter ? ", jittered" : "") << ": samples " << a.stats.samples
                << " (without leaping " << b.stats.samples << "), bricks leapt "
                << a.stats.bricksLeapt << "\n";
      HV_CHECK(largestDifference(a.rgba, b.rgba) == 0.0f);
      HV_CHECK(a.stats.bricksLeapt > 0);
      HV_CHECK(t == tail || a.stats.samples < withTail.stats.samples);
      HV_CHECK(!jitter || largestDifference(a.rgba, withTail.rgba) > 0.0f);
    }
  }
  }

  {
    // No refinement in the tail. A steep table (opaque shells around the blobs' cores): without
    // a tail, refinement splits the steps across the shells (more samples, another image); with
    // a tail from the first sample on, it changes nothing, bit for bit and sample for sample.
    const int n = 256;
    std::vector<float> rgb(3 * n);
    std::vector<float> alpha(n);
    for (int i = 0; i < n; ++i)
    {
      rgb[3 * i] = static_cast<float>(i) / (n - 1);
      rgb[3 * i + 1] = 0.6f;
      rgb[3 * i + 2] = 1.0f - static_cast<float>(i) / (n - 1);
      alpha[i] = i < 150 ? 0.0f : 0.9f;
    }
    hv::TransferTable steep;
    steep.build(rgb.data(), alpha.data(), n, 0.0, 255.0, step, 1.0);
    const glm::dvec3 eye(0.08, 0.05, 1.0);
    const Render refined = render(values, steep, step, 1.0f, true, false, eye, 9.0, 1.0f / 16);
    const Render unrefined = render(values, steep, step, 1.0f, true, false, eye, 9.0, 0.0f);
    const Render refinedTail = render(values, steep, step, 0.0f, true, false, eye, 9.0, 1.0f / 16);
    const Render unrefinedTail = render(values, steep, step, 0.0f, true, false, eye, 9.0, 0.0f);
    std::cout << "steep table: samples refined " << refined.stats.samples << ", unrefined "
              << unrefined.stats.samples << "; with a tail from the start "
              << refinedTail.stats.samples << " and " << unrefinedTail.stats.samples << "\n";
    HV_CHECK(refined.stats.samples > unrefined.stats.samples);
    HV_CHECK(largestDifference(refined.rgba, unrefined.rgba) > 1e-3f);
    HV_CHECK(refinedTail.stats.samples == unrefinedTail.stats.samples);
    HV_CHECK(largestDifference(refinedTail.rgba, unrefinedTail.rgba) == 0.0f);
  }

  {
    // A step that enters the tail and ends in an invisible brick: rays along +z, one voxel per
    // step, jittered; values 50 up to z = 19, 200 from 20 to 31 (fine bricks from z = 20 to 30
    // hold only 200), 120 from 32 on, and only 100-150 visible. Where a ray's sample before
    // z = 20 is below 100, the step from it to the next (200, an invisible brick) crosses the
    // visible band and, the tail starting at opacity 0.001, enters the tail: the strides then
    // start at its end, so the ray must not leap to the run's last sample (its parity may
    // differ), or the slab at 120 is sampled elsewhere.
    std::vector<std::uint8_t> slabs(static_cast<std::size_t>(N) * N * N);
    for (int k = 0; k < N; ++k)
    {
      const std::uint8_t v = k <= 19 ? 50 : k <= 31 ? 200 : 120;
      std::fill(slabs.begin() + static_cast<std::size_t>(k) * N * N,
        slabs.begin() + static_cast<std::size_t>(k + 1) * N * N, v);
    }
    const int n = 256;
    std::vector<float> rgb(3 * n, 0.8f);
    std::vector<float> alpha(n);
    for (int i = 0; i < n; ++i)
    {
      rgb[3 * i] = static_cast<float>(i) / (n - 1);
      alpha[i] = i >= 100 && i <= 150 ? 0.3f : 0.0f;
    }
    const double unit = 1.0;
    hv::TransferTable band;
    band.build(rgb.data(), alpha.data(), n, 0.0, 255.0, unit, 1.0);
    const glm::dvec3 fromFront(0.0, 0.0, -1.0); // the eye on the side of z = 0
    for (const bool components : { false, true })
    {
      const float refinement = hv::RayCastFrame().refinementThreshold;
      const Render a =
        render(slabs, band, unit, 0.001f, true, true, fromFront, 20.0, refinement, components);
      const Render b =
        render(slabs, band, unit, 0.001f, false, true, fromFront, 20.0, refinement, components);
      std::cout << (components ? "slabs, two components" : "slabs") << ": samples "
                << a.stats.samples << " (without leaping " << b.stats.samples << "), bricks leapt "
                << a.stats.bricksLeapt << "\n";
      HV_CHECK(a.stats.bricksLeapt > 0);
      HV_CHECK(largestDifference(a.rgba, b.rgba) == 0.0f);
    }
  }
  return failures;
}

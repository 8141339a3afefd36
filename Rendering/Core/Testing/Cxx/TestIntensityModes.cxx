// The intensity blend modes of the ray caster and the reference (optical model, "Blend modes"):
// - closed form: f = x over [0, 4]^3 seen along z, so that f is constant along each ray:
//   maximum = minimum = x, pixel c(x) a(x) with opacity a(x); additive g = min(1, 4 f' a / u);
//   average f' a where x lies in the average range, nothing elsewhere;
// - the extremum between samples: a tent of height 1 along x sampled with a step that misses its
//   top is found within 1%, where the samples alone give 0.95;
// - leaping is lossless: every mode with the brick grid and without, bit-identical, on a field
//   of blobs under an oblique perspective view, with fewer samples;
// - a NaN voxel adds nothing.
#include "hvCulling.h"
#include "hvIntensity.h"
#include "hvRayCaster.h"
#include "hvRayGeometry.h"
#include "hvReference.h"
#include "hvTestCheck.h"
#include "hvTestFields.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <vector>

namespace
{
constexpr int TableSize = 4096;

/// Both tables over [low, high] from functions c(v) (rgb) and a(v).
template <typename Color, typename Opacity>
void buildTables(double low, double high, double step, double unit, double averageLow,
  double averageHigh, Color color, Opacity opacity, hv::TransferTable& table,
  hv::IntensityTable& intensity)
{
  std::vector<float> rgb(3 * TableSize);
  std::vector<float> alpha(TableSize);
  for (int i = 0; i < TableSize; ++i)
  {
    const double v = low + i * (high - low) / (TableSize - 1);
    const glm::dvec3 c = color(v);
    rgb[3 * i] = static_cast<float>(c.r);
    rgb[3 * i + 1] = static_cast<float>(c.g);
    rgb[3 * i + 2] = static_cast<float>(c.b);
    alpha[i] = static_cast<float>(opacity(v));
  }
  table.build(rgb.data(), alpha.data(), TableSize, low, high, step, unit);
  intensity.build(rgb.data(), alpha.data(), TableSize, low, high, unit, averageLow, averageHigh);
}

int closedForm(hv::BlendMode mode)
{
  int failures = 0;
  const int n = 5;
  std::vector<float> values(n * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        values[i + n * (j + n * k)] = static_cast<float>(i);
  const double u = 4.0;
  const double averageLow = 1.0, averageHigh = 3.0;
  auto color = [](double v) { return glm::dvec3(v / 4.0, 0.5, 1.0); };
  auto opacity = [](double v) { return v / 4.0; };
  hv::TransferTable table;
  hv::IntensityTable intensity;
  buildTables(0.0, 4.0, 0.3, u, averageLow, averageHigh, color, opacity, table, intensity);

  const glm::dmat4 down = glm::lookAt(glm::dvec3(2, 2, 10), glm::dvec3(2, 2, 0), glm::dvec3(0, 1, 0));
  const glm::dmat4 worldToNdc = glm::ortho(-3.0, 7.0, -3.0, 7.0, 1.0, 20.0) * down;
  hv::RayCastFrame frame;
  frame.volume = hv::VolumeView{ values.data(), hv::ScalarType::Float32, { n, n, n } };
  frame.worldToNdc = worldToNdc;
  frame.width = frame.height = 20;
  frame.table = &table;
  frame.intensity = &intensity;
  frame.blendMode = mode;
  frame.sampleDistance = 0.3;
  frame.threads = 2;
  std::vector<float> rgba(4 * 400);
  hv::castRays(frame, rgba.data());

  hv::ReferenceFrame reference;
  reference.volume = frame.volume;
  reference.worldToNdc = worldToNdc;
  reference.width = reference.height = 20;
  reference.red = { { 0.0, 4.0 }, { 0.0, 1.0 } };
  reference.green = { { 0.0, 4.0 }, { 0.5, 0.5 } };
  reference.blue = { { 0.0, 4.0 }, { 1.0, 1.0 } };
  reference.opacity = { { 0.0, 4.0 }, { 0.0, 1.0 } };
  reference.unitDistance = u;
  reference.scalarRange[0] = 0.0;
  reference.scalarRange[1] = 4.0;
  reference.blendMode = mode;
  reference.averageRange[0] = averageLow;
  reference.averageRange[1] = averageHigh;
  reference.threads = 2;
  std::vector<float> rgb(3 * 400);
  hv::renderReference(reference, rgb.data());

  const hv::ViewGeometry view(worldToNdc, 20, 20);
  int inside = 0;
  for (int py = 0; py < 20; ++py)
  {
    for (int px = 0; px < 20; ++px)
    {
      const hv::Ray ray = view.pixelRay(px, py);
      double t0 = 0.0, t1 = 0.0;
      glm::dvec4 expected(0.0);
      if (hv::clipSegmentToBox(ray.origin, ray.direction, glm::dvec3(0.0), glm::dvec3(4.0), 0.0,
            ray.length, t0, t1))
      {
        ++inside;
        const double x = ray.origin.x; // f along the ray
        const double f = x / 4.0;      // normalised
        const double a = opacity(x);
        switch (mode)
        {
          case hv::BlendMode::MaximumIntensity:
          case hv::BlendMode::MinimumIntensity:
            expected = glm::dvec4(color(x) * a, a);
            break;
          case hv::BlendMode::Additive:
            expected = glm::dvec4(std::min(1.0, (t1 - t0) * f * a / u));
            break;
          default:
            expected = x >= averageLow && x <= averageHigh ? glm::dvec4(f * a) : glm::dvec4(0.0);
            break;
        }
      }
      const std::size_t p = static_cast<std::size_t>(py) * 20 + px;
      for (int c = 0; c < 4; ++c)
      {
        HV_CHECK_NEAR(rgba[4 * p + c], expected[c], 1e-4);
      }
      for (int c = 0; c < 3; ++c)
      {
        HV_CHECK_NEAR(rgb[3 * p + c], expected[c], 1e-6);
      }
    }
  }
  HV_CHECK(inside >= 60);
  return failures;
}

/// A tent of height 1 at x = 2 (constant in y and z), seen along x with a step of 0.3 whose
/// samples fall 0.05 from its top: the extremum is searched between them.
int peakBetweenSamples(bool maximum)
{
  int failures = 0;
  const int n = 5;
  std::vector<float> values(n * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        values[i + n * (j + n * k)] = maximum ? (i == 2 ? 1.0f : 0.0f) : (i == 2 ? 0.0f : 1.0f);
  hv::TransferTable table;
  hv::IntensityTable intensity;
  buildTables(0.0, 1.0, 0.3, 1.0, 0.0, 1.0, [](double v) { return glm::dvec3(v); },
    [](double) { return 1.0; }, table, intensity);
  const glm::dmat4 side = glm::lookAt(glm::dvec3(10, 2, 2), glm::dvec3(2, 2, 2), glm::dvec3(0, 0, 1));
  hv::RayCastFrame frame;
  frame.volume = hv::VolumeView{ values.data(), hv::ScalarType::Float32, { n, n, n } };
  frame.worldToNdc = glm::ortho(-3.0, 3.0, -3.0, 3.0, 1.0, 20.0) * side;
  frame.width = frame.height = 8;
  frame.table = &table;
  frame.intensity = &intensity;
  frame.blendMode = maximum ? hv::BlendMode::MaximumIntensity : hv::BlendMode::MinimumIntensity;
  frame.sampleDistance = 0.3;
  std::vector<float> rgba(4 * 64);
  hv::castRays(frame, rgba.data());
  int covered = 0;
  for (int p = 0; p < 64; ++p)
  {
    if (rgba[4 * p + 3] > 0.0f)
    {
      ++covered;
      // The samples alone: 0.95 (maximum), 0.05 (minimum).
      HV_CHECK_NEAR(rgba[4 * p], maximum ? 1.0 : 0.0, 0.01);
    }
  }
  HV_CHECK(covered > 20);
  return failures;
}

/// Every mode with leaping and without on blobs under an oblique perspective view.
int leapingIsLossless()
{
  int failures = 0;
  const int n = 40;
  const std::vector<std::uint16_t> values = hvtest::blobField<std::uint16_t>(
    n, { { 10, 12, 30 }, { 28, 25, 12 }, { 20, 30, 22 } }, 1000.0, 18.0);
  const hv::VolumeView view{ values.data(), hv::ScalarType::UInt16, { n, n, n } };
  auto color = [](double v) { return glm::dvec3(v / 1200.0, 1.0 - v / 1200.0, 0.5); };
  const double step = 0.4;
  const hv::BrickGrid grid =
    hv::computeBrickGrid(view, hv::ValueBins(0.0, 1200.0), 8, 2, 2);
  const glm::dmat4 camera =
    glm::lookAt(glm::dvec3(70, 55, 60), glm::dvec3(20, 20, 20), glm::dvec3(0, 0, 1));
  const glm::dmat4 worldToNdc = glm::perspective(glm::radians(35.0), 1.0, 5.0, 200.0) * camera;
  for (hv::BlendMode mode : { hv::BlendMode::MaximumIntensity, hv::BlendMode::MinimumIntensity,
         hv::BlendMode::AverageIntensity, hv::BlendMode::Additive })
  {
    // Transparent below 300 and above 900: bricks of only high values are invisible to composite
    // and additive, and must still count for the maximum. For the minimum (0 outside the blobs),
    // the lowest values are opaque too.
    const bool minimum = mode == hv::BlendMode::MinimumIntensity;
    auto opacity = [minimum](double v)
    {
      return minimum && v < 100.0 ? 0.5
                                  : (v < 300.0 || v > 900.0 ? 0.0 : 0.8 * (v - 300.0) / 600.0);
    };
    hv::TransferTable table;
    hv::IntensityTable intensity;
    buildTables(0.0, 1200.0, step, 5.0, 200.0, 700.0, color, opacity, table, intensity);
    const std::vector<std::uint8_t> visible = mode == hv::BlendMode::AverageIntensity
      ? hv::averageRangeVisibility(grid.bins, intensity)
      : hv::rangeVisibility(grid.bins, table);
    hv::RayCastFrame frame;
    frame.volume = view;
    frame.worldToNdc = worldToNdc;
    frame.width = frame.height = 48;
    frame.table = &table;
    frame.intensity = &intensity;
    frame.blendMode = mode;
    frame.sampleDistance = step;
    frame.threads = 2;
    std::vector<float> plain(4 * 48 * 48);
    std::vector<float> leapt(4 * 48 * 48);
    const hv::RayCastStatistics full = hv::castRays(frame, plain.data());
    frame.bricks = &grid;
    frame.rangeVisible = visible.data();
    const hv::RayCastStatistics skipped = hv::castRays(frame, leapt.data());
    std::cout << "mode " << static_cast<int>(mode) << ": samples " << skipped.samples
              << " leaping vs " << full.samples << ", bricks leapt " << skipped.bricksLeapt << "\n";
    HV_CHECK(std::memcmp(plain.data(), leapt.data(), sizeof(float) * plain.size()) == 0);
    HV_CHECK(skipped.samples < full.samples);
    HV_CHECK(skipped.bricksLeapt > 0);
    float largest = 0.0f;
    for (float v : plain)
    {
      largest = std::max(largest, v);
    }
    HV_CHECK(largest > 0.01f); // the view sees something
  }
  return failures;
}

/// A NaN voxel adds nothing: the maximum of a field of 0.5 with one NaN voxel is 0.5 everywhere.
int nonFinite()
{
  int failures = 0;
  const int n = 5;
  std::vector<float> values(n * n * n, 0.5f);
  values[2 + n * (2 + n * 2)] = std::numeric_limits<float>::quiet_NaN();
  hv::TransferTable table;
  hv::IntensityTable intensity;
  buildTables(0.0, 1.0, 0.3, 1.0, 0.0, 1.0, [](double v) { return glm::dvec3(v); },
    [](double) { return 1.0; }, table, intensity);
  const glm::dmat4 down = glm::lookAt(glm::dvec3(2, 2, 10), glm::dvec3(2, 2, 0), glm::dvec3(0, 1, 0));
  hv::RayCastFrame frame;
  frame.volume = hv::VolumeView{ values.data(), hv::ScalarType::Float32, { n, n, n } };
  frame.worldToNdc = glm::ortho(-1.0, 5.0, -1.0, 5.0, 1.0, 20.0) * down;
  frame.width = frame.height = 12;
  frame.table = &table;
  frame.intensity = &intensity;
  for (hv::BlendMode mode : { hv::BlendMode::MaximumIntensity, hv::BlendMode::MinimumIntensity,
         hv::BlendMode::AverageIntensity })
  {
    frame.blendMode = mode;
    std::vector<float> rgba(4 * 144);
    hv::castRays(frame, rgba.data());
    for (int p = 0; p < 144; ++p)
    {
      HV_CHECK(std::isfinite(rgba[4 * p]));
      if (rgba[4 * p + 3] > 0.0f)
      {
        // average: f' a = 0.5 over the finite part
        HV_CHECK_NEAR(rgba[4 * p], 0.5, 1e-5);
      }
    }
  }
  return failures;
}
}

int TestIntensityModes(int, char*[])
{
  int failures = 0;
  for (hv::BlendMode mode : { hv::BlendMode::MaximumIntensity, hv::BlendMode::MinimumIntensity,
         hv::BlendMode::AverageIntensity, hv::BlendMode::Additive })
  {
    failures += closedForm(mode);
  }
  failures += peakBetweenSamples(true);
  failures += peakBetweenSamples(false);
  failures += leapingIsLossless();
  failures += nonFinite();
  return failures == 0 ? 0 : 1;
}

// Exact ray / trilinear iso-surface intersection: the cubic along a line, the bracketed first
// root, planes of a linear field (exact depths), and grazing rays on a sphere's distance field
// against brute-force sampling (no missed crossing). The iso-surface ray (optical model, "Blend
// modes"): the nearest crossing, shaded, with the opacity at its value (a surface of opacity 0.5
// gives half the opaque pixel, premultiplied, bit for bit), a value of opacity 0 is no surface (the
// one behind it is seen, as if alone), and no opacities is opaque.
#include "hvIsoSurface.h"
#include "hvRayCaster.h"
#include "hvRayGeometry.h"
#include "hvTestCheck.h"
#include "hvTestRender.h"
#include "hvTransferTable.h"

#include <glm/gtc/matrix_transform.hpp>

#include <random>
#include <vector>

namespace
{
/// Shaded iso-surface frames of the distance field of a sphere (n points per axis), seen from an
/// oblique eye: `values` with `opacities` (nullptr: none given).
hvtest::Render isoFrame(const std::vector<float>& distance, int n,
  const std::vector<double>& values, const float* opacities)
{
  hv::RayCastFrame frame;
  frame.volume = hv::VolumeView{ distance.data(), hv::ScalarType::Float32, glm::ivec3(n) };
  const glm::dvec3 centre(0.5 * (n - 1));
  const glm::dvec3 eye = centre + 400.0 * glm::normalize(glm::dvec3(0.3, 0.2, 1.0));
  frame.worldToNdc = glm::ortho(-16.0, 16.0, -16.0, 16.0, 1.0, 1000.0) *
    glm::lookAt(eye, centre, glm::dvec3(0, 1, 0));
  frame.width = frame.height = 40;
  hv::TransferTable table;
  const std::vector<float> rgb(3 * 2, 0.5f);
  const std::vector<float> alpha(2, 0.5f);
  table.build(rgb.data(), alpha.data(), 2, 0.0, 30.0, 0.5, 1.0);
  frame.table = &table;
  frame.sampleDistance = 0.5;
  frame.shading.enabled = true;
  frame.shading.ambient = 0.2f;
  frame.shading.diffuse = 0.7f;
  frame.shading.specular = 0.3f;
  frame.shading.specularPower = 16.0f;
  // (One colour for every value: the frames of other value lists compare pixel for pixel.)
  const std::vector<glm::vec3> colors(values.size(), glm::vec3(0.9f, 0.4f, 0.2f));
  frame.isoValues = values.data();
  frame.isoColors = colors.data();
  frame.isoOpacities = opacities;
  frame.isoCount = static_cast<int>(values.size());
  frame.threads = 2;
  return hvtest::castRays(frame);
}
}

int TestIsoSurface(int, char*[])
{
  int failures = 0;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  // The cubic reproduces the trilinear interpolant along any line through the cell.
  double corners[8];
  for (double& c : corners)
  {
    c = 100.0 * unit(random);
  }
  std::vector<float> cellValues(corners, corners + 8);
  hv::Field<float> cell(hv::VolumeView{ cellValues.data(), hv::ScalarType::Float32, { 2, 2, 2 } });
  for (int trial = 0; trial < 20; ++trial)
  {
    const glm::dvec3 p0(unit(random), unit(random), unit(random));
    const glm::dvec3 d(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
    const hv::Cubic cubic = hv::trilinearAlongLine(corners, p0, d);
    for (double s : { 0.0, 0.1, 0.37, 0.5 })
    {
      const glm::dvec3 p = glm::clamp(p0 + s * d, 0.0, 1.0);
      if (p == p0 + s * d)
      {
        HV_CHECK_NEAR(cubic(s), cell.sample(p), 1e-4);
      }
    }
  }

  // First root of (s - 0.2)(s - 0.5)(s - 0.9) = s^3 - 1.6 s^2 + 0.73 s - 0.09.
  hv::Cubic three;
  three.c[0] = -0.09;
  three.c[1] = 0.73;
  three.c[2] = -1.6;
  three.c[3] = 1.0;
  double root = 0.0;
  HV_CHECK(hv::firstRoot(three, 0.0, 0.0, 1.0, root));
  HV_CHECK_NEAR(root, 0.2, 1e-10);
  HV_CHECK(hv::firstRoot(three, 0.0, 0.3, 1.0, root));
  HV_CHECK_NEAR(root, 0.5, 1e-10);
  HV_CHECK(!hv::firstRoot(three, 0.0, 0.55, 0.85, root));
  HV_CHECK(!hv::firstRoot(three, 5.0, 0.0, 1.0, root));

  // A linear field is reproduced exactly by trilinear interpolation: its iso-surfaces are planes
  // and every crossing depth is known in closed form.
  const int n = 16;
  const glm::dvec3 g(3.0, 5.0, 7.0);
  std::vector<float> ramp(n * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        ramp[i + n * (j + n * k)] = static_cast<float>(glm::dot(g, glm::dvec3(i, j, k)));
  hv::Field<float> linear(hv::VolumeView{ ramp.data(), hv::ScalarType::Float32, { n, n, n } });
  const double iso[2] = { 60.0, 140.0 };
  double worst = 0.0;
  int hits = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const glm::dvec3 origin(-5.0 + 25.0 * unit(random), -5.0 + 25.0 * unit(random), -8.0);
    const glm::dvec3 direction =
      glm::normalize(glm::dvec3(unit(random) - 0.5, unit(random) - 0.5, 0.2 + unit(random)));
    double t0 = 0.0, t1 = 0.0;
    if (!hv::clipSegmentToBox(
          origin, direction, glm::dvec3(0.0), glm::dvec3(n - 1), 0.0, 100.0, t0, t1))
    {
      continue;
    }
    const hv::IsoHit hit = hv::firstIsoCrossing(linear, origin, direction, t0, t1, iso, 2);
    // Closed form: the nearest of the planes g.p = iso inside [t0, t1].
    double expected = -1.0;
    for (double value : iso)
    {
      const double t = (value - glm::dot(g, origin)) / glm::dot(g, direction);
      if (t >= t0 && t <= t1 && (expected < 0.0 || t < expected))
      {
        expected = t;
      }
    }
    HV_CHECK(hit.found == (expected >= 0.0));
    if (hit.found && expected >= 0.0)
    {
      worst = std::max(worst, std::abs(hit.t - expected)); // unit direction: voxels
      ++hits;
    }
  }
  std::cout << "linear field: " << hits << " crossings, worst depth error " << worst << " voxel\n";
  HV_CHECK(hits > 500);
  HV_CHECK(worst < 1e-4);

  // Grazing rays on the distance field of a sphere: every crossing that dense sampling finds is
  // found, at the same depth, and only those.
  const int m = 24;
  const glm::dvec3 centre(11.5, 11.7, 11.3);
  const double radius = 7.3;
  std::vector<float> distance(m * m * m);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        distance[i + m * (j + m * k)] =
          static_cast<float>(glm::length(glm::dvec3(i, j, k) - centre));
  hv::Field<float> sphere(hv::VolumeView{ distance.data(), hv::ScalarType::Float32, { m, m, m } });
  int grazing = 0, missed = 0, spurious = 0;
  double worstGrazing = 0.0;
  for (int trial = 0; trial < 400; ++trial)
  {
    // A ray along a random direction whose closest approach to the centre is radius +- 0.3.
    const glm::dvec3 direction =
      glm::normalize(glm::dvec3(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5));
    glm::dvec3 side = glm::normalize(glm::cross(direction, glm::dvec3(0.3, 0.5, 0.8)));
    const double offset = radius + 0.6 * (unit(random) - 0.5);
    const glm::dvec3 origin = centre + offset * side - 20.0 * direction;
    const double t0 = 5.0, t1 = 35.0;
    const hv::IsoHit hit = hv::firstIsoCrossing(sphere, origin, direction, t0, t1, &radius, 1);
    double brute = -1.0;
    const double step = 1e-3;
    double previous = sphere.sample(origin + t0 * direction) - radius;
    for (double t = t0 + step; t <= t1; t += step)
    {
      const double current = sphere.sample(origin + t * direction) - radius;
      if ((previous < 0.0) != (current < 0.0))
      {
        brute = t;
        break;
      }
      previous = current;
    }
    ++grazing;
    if (brute >= 0.0 && !hit.found)
    {
      ++missed;
    }
    if (brute < 0.0 && hit.found)
    {
      // Allowed only where the crossing pair is closer than the brute step (a tangent chord).
      const double f = sphere.sample(origin + hit.t * direction) - radius;
      if (std::abs(f) > 1e-6)
      {
        ++spurious;
      }
    }
    if (brute >= 0.0 && hit.found)
    {
      worstGrazing = std::max(worstGrazing, std::abs(hit.t - brute));
      HV_CHECK_NEAR(sphere.sample(origin + hit.t * direction), radius, 1e-5);
    }
  }
  std::cout << "sphere: " << grazing << " grazing rays, " << missed << " missed, " << spurious
            << " spurious, worst depth difference to dense sampling " << worstGrazing << "\n";
  HV_CHECK(missed == 0);
  HV_CHECK(spurious == 0);
  HV_CHECK(worstGrazing <= 1.01e-3);

  {
    // The iso-surface ray's opacity. Spheres of radius 12 (outer) and 7 (inner) of a distance
    // field.
    const int n = 32;
    std::vector<float> field(static_cast<std::size_t>(n) * n * n);
    const glm::dvec3 middle(0.5 * (n - 1));
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          field[i + n * (j + n * k)] = static_cast<float>(glm::length(glm::dvec3(i, j, k) - middle));
    const float opaque[2] = { 1.0f, 1.0f };
    const float half[2] = { 0.5f, 1.0f };
    const float hidden[2] = { 0.0f, 1.0f };
    const hvtest::Render outer = isoFrame(field, n, { 12.0 }, opaque);
    const hvtest::Render outerHalf = isoFrame(field, n, { 12.0 }, half);
    const hvtest::Render outerDefault = isoFrame(field, n, { 12.0 }, nullptr);
    const hvtest::Render both = isoFrame(field, n, { 12.0, 7.0 }, hidden);
    const hvtest::Render inner = isoFrame(field, n, { 7.0 }, opaque + 1);
    int hits = 0;
    int halves = 0;
    int innerHits = 0;
    for (std::size_t p = 0; p < outer.rgba.size() / 4; ++p)
    {
      const float* a = &outer.rgba[4 * p];
      const float* b = &outerHalf.rgba[4 * p];
      hits += a[3] == 1.0f ? 1 : 0;
      innerHits += inner.rgba[4 * p + 3] == 1.0f ? 1 : 0;
      halves += (a[3] == 0.0f && b[3] == 0.0f) ||
          (a[3] == 1.0f && b[3] == 0.5f && b[0] == 0.5f * a[0] && b[1] == 0.5f * a[1] &&
            b[2] == 0.5f * a[2])
        ? 1
        : 0;
    }
    std::cout << "iso opacity: " << hits << " pixels on the outer sphere, " << halves << " of "
              << outer.rgba.size() / 4 << " half the opaque pixel at opacity 0.5; " << innerHits
              << " on the inner sphere\n";
    HV_CHECK(hits > 400);
    HV_CHECK(halves == static_cast<int>(outer.rgba.size() / 4));
    HV_CHECK(outerHalf.stats.samples == outer.stats.samples);
    HV_CHECK(hvtest::largestDifference(outerDefault.rgba, outer.rgba) == 0.0f);
    HV_CHECK(innerHits > 100 && innerHits < hits);
    HV_CHECK(hvtest::largestDifference(both.rgba, inner.rgba) == 0.0f);
    HV_CHECK(both.stats.samples == inner.stats.samples);
  }
  return failures == 0 ? 0 : 1;
}

// Exact ray / trilinear iso-surface intersection: the cubic along a line, the bracketed first
// root, planes of a linear field (exact depths), and grazing rays on a sphere's distance field
// against brute-force sampling (no missed crossing).
#include "hvIsoSurface.h"
#include "hvRayGeometry.h"
#include "hvTestCheck.h"

#include <random>
#include <vector>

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
  return failures == 0 ? 0 : 1;
}

// The reference integrator on a constant-density box, whose transmittance is known in closed
// form: T = (1 - a)^(L / u) for a path of length L, pixel = c (1 - T) + T background. Parallel
// (axis-aligned) and perspective (oblique) views, shading off and on (for a constant field the
// gradient vanishes: ambient + diffuse).
#include "hvRayGeometry.h"
#include "hvReference.h"
#include "hvTestCheck.h"

#include <glm/gtc/matrix_transform.hpp>

#include <vector>

namespace
{
int checkView(const glm::dmat4& worldToNdc, bool shade)
{
  int failures = 0;
  const int n = 5; // box [0, 4]^3 with spacing 1
  std::vector<float> values(n * n * n, 1.0f);
  hv::ReferenceFrame frame;
  frame.volume = hv::VolumeView{ values.data(), hv::ScalarType::Float32, { n, n, n } };
  frame.indexToWorld = glm::dmat4(1.0);
  frame.worldToNdc = worldToNdc;
  frame.width = 24;
  frame.height = 20;
  const double a = 0.3, u = 1.5;
  const glm::dvec3 c(0.8, 0.4, 0.2), background(0.1, 0.2, 0.3);
  frame.opacity = { { 0.0, 2.0 }, { a, a } };
  frame.red = { { 0.0, 2.0 }, { c.r, c.r } };
  frame.green = { { 0.0, 2.0 }, { c.g, c.g } };
  frame.blue = { { 0.0, 2.0 }, { c.b, c.b } };
  frame.unitDistance = u;
  frame.background = background;
  frame.shading.enabled = shade;
  frame.shading.ambient = 0.3;
  frame.shading.diffuse = 0.5;
  frame.scalarRange[0] = 0.0;
  frame.scalarRange[1] = 1.0;
  frame.threads = 2;
  std::vector<float> rgb(3 * frame.width * frame.height);
  hv::renderReference(frame, rgb.data());

  const double shading = shade ? frame.shading.ambient + frame.shading.diffuse : 1.0;
  const hv::ViewGeometry view(worldToNdc, frame.width, frame.height);
  int inside = 0;
  for (int py = 0; py < frame.height; ++py)
  {
    for (int px = 0; px < frame.width; ++px)
    {
      const hv::Ray ray = view.pixelRay(px, py);
      double t0 = 0.0, t1 = 0.0;
      double length = 0.0;
      if (hv::clipSegmentToBox(
            ray.origin, ray.direction, glm::dvec3(0.0), glm::dvec3(4.0), 0.0, ray.length, t0, t1))
      {
        length = t1 - t0;
        ++inside;
      }
      const double transmittance = std::pow(1.0 - a, length / u);
      const glm::dvec3 expected = c * shading * (1.0 - transmittance) + transmittance * background;
      for (int channel = 0; channel < 3; ++channel)
      {
        HV_CHECK_NEAR(rgb[3 * (py * frame.width + px) + channel], expected[channel], 2e-6);
      }
    }
  }
  HV_CHECK(inside > 50); // the view does see the box
  return failures;
}
}

int TestReferenceClosedForm(int, char*[])
{
  int failures = 0;
  // Axis-aligned parallel view down -z: every path through the box is 4 long.
  const glm::dmat4 down =
    glm::lookAt(glm::dvec3(2, 2, 10), glm::dvec3(2, 2, 0), glm::dvec3(0, 1, 0));
  failures += checkView(glm::ortho(-4.0, 8.0, -3.0, 7.0, 1.0, 20.0) * down, false);
  // Oblique perspective view: paths of every length, entering through several faces.
  const glm::dmat4 oblique =
    glm::lookAt(glm::dvec3(9, 7, 11), glm::dvec3(2, 2, 2), glm::dvec3(0, 1, 0));
  const glm::dmat4 perspective = glm::perspective(glm::radians(40.0), 24.0 / 20.0, 1.0, 40.0);
  failures += checkView(perspective * oblique, false);
  failures += checkView(perspective * oblique, true);
  return failures == 0 ? 0 : 1;
}

// Pixel rays and the depth <-> distance round trip (the paper's S (PM)^-1 V, section 3.1), under
// perspective and parallel projection.
#include "hvRayGeometry.h"
#include "hvTestCheck.h"

#include <glm/gtc/matrix_transform.hpp>

namespace
{
int checkView(const glm::dmat4& worldToNdc, const glm::dvec3& eye, bool perspective)
{
  int failures = 0;
  const int width = 64, height = 48;
  const hv::ViewGeometry view(worldToNdc, width, height);
  const int pixels[3][2] = { { 0, 0 }, { 31, 20 }, { 63, 47 } };
  for (const auto& px : pixels)
  {
    const hv::Ray ray = view.pixelRay(px[0], px[1]);
    HV_CHECK_NEAR(glm::length(ray.direction), 1.0, 1e-12);
    // The ray's ends project back onto the pixel centre at window depths 0 and 1.
    for (double depth : { 0.0, 0.25, 0.5, 0.9, 1.0 })
    {
      const double distance = view.depthToDistance(ray, px[0], px[1], depth);
      HV_CHECK_NEAR(view.distanceToDepth(ray, distance), depth, 1e-9);
      const glm::dvec4 clip = worldToNdc * glm::dvec4(ray.origin + distance * ray.direction, 1.0);
      HV_CHECK_NEAR(clip.x / clip.w, 2.0 * (px[0] + 0.5) / width - 1.0, 1e-9);
      HV_CHECK_NEAR(clip.y / clip.w, 2.0 * (px[1] + 0.5) / height - 1.0, 1e-9);
    }
    HV_CHECK_NEAR(view.depthToDistance(ray, px[0], px[1], 1.0), ray.length, 1e-9 * ray.length);
    if (perspective)
    {
      // Perspective rays start on the near plane and point away from the eye.
      const glm::dvec3 fromEye = glm::normalize(ray.origin - eye);
      HV_CHECK_NEAR(glm::dot(fromEye, ray.direction), 1.0, 1e-9);
    }
  }
  return failures;
}
}

int TestUnprojection(int, char*[])
{
  int failures = 0;
  const glm::dvec3 eye(3.0, -2.0, 10.0);
  const glm::dmat4 viewMatrix = glm::lookAt(eye, glm::dvec3(0.5, 0.2, 0.0), glm::dvec3(0, 1, 0));
  const double aspect = 64.0 / 48.0;
  failures +=
    checkView(glm::perspective(glm::radians(30.0), aspect, 0.5, 40.0) * viewMatrix, eye, true);
  failures += checkView(glm::ortho(-4.0, 4.0, -3.0, 3.0, 1.0, 30.0) * viewMatrix, eye, false);

  // A parallel view's rays are all parallel to the view direction.
  const hv::ViewGeometry ortho(glm::ortho(-4.0, 4.0, -3.0, 3.0, 1.0, 30.0) * viewMatrix, 64, 48);
  const glm::dvec3 forward = glm::normalize(glm::dvec3(0.5, 0.2, 0.0) - eye);
  HV_CHECK_NEAR(glm::dot(ortho.pixelRay(0, 0).direction, forward), 1.0, 1e-12);
  HV_CHECK_NEAR(glm::dot(ortho.pixelRay(63, 47).direction, forward), 1.0, 1e-12);
  HV_CHECK_NEAR(ortho.pixelRay(10, 10).length, 29.0, 1e-9);
  return failures == 0 ? 0 : 1;
}

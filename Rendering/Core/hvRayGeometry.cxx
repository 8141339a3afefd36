#include "hvRayGeometry.h"

#include <algorithm>
#include <limits>

namespace hv
{
ViewGeometry::ViewGeometry(const glm::dmat4& worldToNdc, int width, int height)
  : WorldToNdc(worldToNdc)
  , NdcToWorld(glm::inverse(worldToNdc))
  , Width(width)
  , Height(height)
{
}

glm::dvec3 ViewGeometry::unproject(int px, int py, double depth) const
{
  const glm::dvec4 ndc(2.0 * (px + 0.5) / this->Width - 1.0, 2.0 * (py + 0.5) / this->Height - 1.0,
    2.0 * depth - 1.0, 1.0);
  const glm::dvec4 world = this->NdcToWorld * ndc;
  return glm::dvec3(world) / world.w;
}

Ray ViewGeometry::pixelRay(int px, int py) const
{
  const glm::dvec3 nearPoint = this->unproject(px, py, 0.0);
  const glm::dvec3 farPoint = this->unproject(px, py, 1.0);
  Ray ray;
  ray.origin = nearPoint;
  ray.length = glm::length(farPoint - nearPoint);
  ray.direction = ray.length > 0.0 ? (farPoint - nearPoint) / ray.length : glm::dvec3(0, 0, -1);
  return ray;
}

double ViewGeometry::depthToDistance(const Ray& ray, int px, int py, double depth) const
{
  return glm::dot(this->unproject(px, py, depth) - ray.origin, ray.direction);
}

double ViewGeometry::distanceToDepth(const Ray& ray, double distance) const
{
  const glm::dvec4 clip = this->WorldToNdc * glm::dvec4(ray.origin + distance * ray.direction, 1.0);
  return 0.5 * (clip.z / clip.w) + 0.5;
}

bool clipSegmentToBox(const glm::dvec3& origin, const glm::dvec3& direction,
  const glm::dvec3& boxMin, const glm::dvec3& boxMax, double tMin, double tMax, double& tEnter,
  double& tExit)
{
  double t0 = tMin;
  double t1 = tMax;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (direction[axis] == 0.0)
    {
      if (origin[axis] < boxMin[axis] || origin[axis] > boxMax[axis])
      {
        return false;
      }
      continue;
    }
    const double inverse = 1.0 / direction[axis];
    double tNear = (boxMin[axis] - origin[axis]) * inverse;
    double tFar = (boxMax[axis] - origin[axis]) * inverse;
    if (tNear > tFar)
    {
      std::swap(tNear, tFar);
    }
    t0 = std::max(t0, tNear);
    t1 = std::min(t1, tFar);
    if (t0 > t1)
    {
      return false;
    }
  }
  tEnter = t0;
  tExit = t1;
  return true;
}
}

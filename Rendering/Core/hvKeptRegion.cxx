#include "hvKeptRegion.h"

#include <algorithm>

namespace hv
{
IndexKeptRegion::IndexKeptRegion(const KeptRegion& region, const glm::dmat4& indexToWorld)
  : Cropping(region.cropping)
  , Flags(region.croppingFlags)
{
  if (this->Cropping)
  {
    const glm::dmat4& m = region.indexToCropping;
    for (int a = 0; a < 3; ++a)
    {
      // Row a of the (column-major) matrix: cropping coordinate a of index point p.
      this->CroppingAxes[a] = glm::dvec4(m[0][a], m[1][a], m[2][a], m[3][a]);
      this->Low[a] = region.croppingPlanes[2 * a];
      this->High[a] = std::max(region.croppingPlanes[2 * a], region.croppingPlanes[2 * a + 1]);
    }
  }
  // World plane (n, w) at x = A p + b: dot(A^T n, p) + dot(n, b) + w.
  const glm::dmat3 linear(indexToWorld);
  const glm::dvec3 offset(indexToWorld[3]);
  for (const glm::dvec4& plane : region.clippingPlanes)
  {
    const glm::dvec3 normal(plane);
    this->Planes.emplace_back(glm::transpose(linear) * normal, glm::dot(normal, offset) + plane.w);
  }
}

int IndexKeptRegion::intervals(const glm::dvec3& origin, const glm::dvec3& direction, double t0,
  double t1, KeptInterval* out) const
{
  // The clipping planes cut the segment to one (convex) piece.
  double lo = t0;
  double hi = t1;
  for (const glm::dvec4& plane : this->Planes)
  {
    const glm::dvec3 normal(plane);
    const double atOrigin = glm::dot(normal, origin) + plane.w;
    const double rate = glm::dot(normal, direction);
    if (rate == 0.0)
    {
      if (!(atOrigin >= 0.0))
      {
        return 0;
      }
      continue;
    }
    const double crossing = -atOrigin / rate;
    if (rate > 0.0)
    {
      lo = std::max(lo, crossing);
    }
    else
    {
      hi = std::min(hi, crossing);
    }
  }
  if (!(hi > lo))
  {
    return 0;
  }
  if (!this->Cropping)
  {
    out[0] = { lo, hi };
    return 1;
  }
  // The cropping planes the piece crosses (each of the three pairs at most twice) split it into
  // at most seven parts, each inside one region; a part is kept where its region's flag is set.
  double atOrigin[3];
  double rate[3];
  double cuts[8];
  int cutCount = 0;
  cuts[cutCount++] = lo;
  for (int a = 0; a < 3; ++a)
  {
    const glm::dvec3 axis(this->CroppingAxes[a]);
    atOrigin[a] = glm::dot(axis, origin) + this->CroppingAxes[a].w;
    rate[a] = glm::dot(axis, direction);
    if (rate[a] == 0.0)
    {
      continue;
    }
    for (const double value : { this->Low[a], this->High[a] })
    {
      const double t = (value - atOrigin[a]) / rate[a];
      if (t > lo && t < hi)
      {
        cuts[cutCount++] = t;
      }
    }
  }
  std::sort(cuts + 1, cuts + cutCount);
  cuts[cutCount++] = hi;
  int count = 0;
  bool open = false; // the last piece written ends where the current part starts
  for (int i = 0; i + 1 < cutCount; ++i)
  {
    const double a = cuts[i];
    const double b = cuts[i + 1];
    if (!(b > a))
    {
      continue;
    }
    const double middle = 0.5 * (a + b);
    int region = 0;
    for (int axis = 2; axis >= 0; --axis)
    {
      region = 3 * region + this->croppingRegion(axis, atOrigin[axis] + middle * rate[axis]);
    }
    if ((this->Flags >> region) & 1u)
    {
      if (open)
      {
        out[count - 1].stop = b;
      }
      else
      {
        out[count++] = { a, b };
      }
      open = true;
    }
    else
    {
      open = false;
    }
  }
  return count;
}

bool IndexKeptRegion::contains(const glm::dvec3& p) const
{
  for (const glm::dvec4& plane : this->Planes)
  {
    if (!(glm::dot(glm::dvec3(plane), p) + plane.w >= 0.0))
    {
      return false;
    }
  }
  if (!this->Cropping)
  {
    return true;
  }
  int region = 0;
  for (int axis = 2; axis >= 0; --axis)
  {
    const glm::dvec4& f = this->CroppingAxes[axis];
    region = 3 * region + this->croppingRegion(axis, glm::dot(glm::dvec3(f), p) + f.w);
  }
  return ((this->Flags >> region) & 1u) != 0;
}

namespace
{
/// The range of the affine function dot(xyz, p) + w over the box [lo, hi].
void affineRange(
  const glm::dvec4& f, const glm::dvec3& lo, const glm::dvec3& hi, double& least, double& most)
{
  least = most = f.w;
  for (int j = 0; j < 3; ++j)
  {
    const double a = f[j] * lo[j];
    const double b = f[j] * hi[j];
    least += std::min(a, b);
    most += std::max(a, b);
  }
}
}

bool IndexKeptRegion::mayKeep(const glm::dvec3& lo, const glm::dvec3& hi) const
{
  double least = 0.0;
  double most = 0.0;
  for (const glm::dvec4& plane : this->Planes)
  {
    affineRange(plane, lo, hi, least, most);
    if (most < 0.0)
    {
      return false; // the whole box is on the clipped side of this plane
    }
  }
  if (!this->Cropping)
  {
    return true;
  }
  // The regions the box's range of cropping coordinates reaches, along each axis.
  int first[3];
  int last[3];
  for (int a = 0; a < 3; ++a)
  {
    affineRange(this->CroppingAxes[a], lo, hi, least, most);
    first[a] = this->croppingRegion(a, least);
    last[a] = this->croppingRegion(a, most);
  }
  for (int z = first[2]; z <= last[2]; ++z)
  {
    for (int y = first[1]; y <= last[1]; ++y)
    {
      for (int x = first[0]; x <= last[0]; ++x)
      {
        if ((this->Flags >> (x + 3 * y + 9 * z)) & 1u)
        {
          return true;
        }
      }
    }
  }
  return false;
}
}

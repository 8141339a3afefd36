// Exact ray / trilinear iso-surface intersection (Parker et al. 1998, as the paper's section 4
// uses it): cell traversal, the cubic of the field along the ray inside a cell, a bracketed root.
#ifndef hvIsoSurface_h
#define hvIsoSurface_h

#include "hvRenderingCoreModule.h"
#include "hvVolume.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hv
{
/// c0 + c1 s + c2 s^2 + c3 s^3.
struct Cubic
{
  double c[4] = { 0.0, 0.0, 0.0, 0.0 };
  double operator()(double s) const
  {
    return ((this->c[3] * s + this->c[2]) * s + this->c[1]) * s + this->c[0];
  }
};

/**
 * The trilinear interpolant of a cell's corners (corner a + 2 b + 4 c at local (a, b, c)) along
 * the local line p0 + s d: a cubic in s, exact.
 */
HVRENDERINGCORE_EXPORT Cubic trilinearAlongLine(
  const double corners[8], const glm::dvec3& p0, const glm::dvec3& d);

/**
 * The smallest s in [s0, s1] where `cubic`(s) = value, found by splitting the interval at the
 * cubic's turning points into monotonic pieces and bracketing the first piece whose ends straddle
 * the value (Illinois regula falsi, always convergent). False where the cubic does not reach the
 * value there.
 */
HVRENDERINGCORE_EXPORT bool firstRoot(
  const Cubic& cubic, double value, double s0, double s1, double& root);

/// The first crossing of an iso-surface along a ray, and the work it took.
struct IsoHit
{
  bool found = false;
  double t = 0.0;      ///< ray parameter of the crossing
  int isoIndex = -1;   ///< which iso value
  long long cells = 0; ///< cells visited
};

/**
 * Walks the cells of `field` along origin + t direction (index space) for t in [t0, t1] and
 * returns the nearest crossing of any of the `count` iso values: per cell, only values within the
 * range of its eight corners are solved for, exactly (trilinearAlongLine, firstRoot). A crossing is
 * a change of sign of f - value; a ray that only touches a surface tangentially does not cross it.
 */
template <typename T>
IsoHit firstIsoCrossing(const Field<T>& field, const glm::dvec3& origin,
  const glm::dvec3& direction, double t0, double t1, const double* isoValues, int count)
{
  IsoHit hit;
  const glm::ivec3 dims = field.dims();
  const glm::dvec3 start = origin + t0 * direction;
  glm::ivec3 cell;
  glm::ivec3 stepDirection;
  glm::dvec3 tNext;
  glm::dvec3 tDelta;
  int major = 0;
  for (int a = 0; a < 3; ++a)
  {
    cell[a] = std::min(std::max(static_cast<int>(std::floor(start[a])), 0), dims[a] - 2);
    if (direction[a] > 0.0)
    {
      stepDirection[a] = 1;
      tNext[a] = (cell[a] + 1 - origin[a]) / direction[a];
      tDelta[a] = 1.0 / direction[a];
    }
    else if (direction[a] < 0.0)
    {
      stepDirection[a] = -1;
      tNext[a] = (cell[a] - origin[a]) / direction[a];
      tDelta[a] = -1.0 / direction[a];
    }
    else
    {
      stepDirection[a] = 0;
      tNext[a] = std::numeric_limits<double>::infinity();
      tDelta[a] = std::numeric_limits<double>::infinity();
    }
    if (std::abs(direction[a]) > std::abs(direction[major]))
    {
      major = a;
    }
  }
  double tCell = t0;
  while (tCell < t1)
  {
    const double tCellEnd = std::min({ tNext.x, tNext.y, tNext.z, t1 });
    ++hit.cells;
    double corners[8];
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    bool finite = true;
    for (int corner = 0; corner < 8; ++corner)
    {
      corners[corner] =
        field.value(cell.x + (corner & 1), cell.y + ((corner >> 1) & 1), cell.z + (corner >> 2));
      low = std::min(low, corners[corner]);
      high = std::max(high, corners[corner]);
      finite = finite && std::isfinite(corners[corner]);
    }
    // A cell with a non-finite corner is not finite anywhere inside: it holds no surface.
    if (!finite)
    {
      low = std::numeric_limits<double>::infinity();
    }
    // The cubic is expanded about where the ray enters the cell's slab along its major axis: a
    // reference that depends only on the ray and the cell, never on where traversal started.
    const double tReference =
      (cell[major] + (direction[major] > 0.0 ? 0 : 1) - origin[major]) / direction[major];
    Cubic cubic;
    bool cubicReady = false;
    for (int i = 0; i < count; ++i)
    {
      if (isoValues[i] < low || isoValues[i] > high)
      {
        continue;
      }
      if (!cubicReady)
      {
        const glm::dvec3 local = origin + tReference * direction - glm::dvec3(cell);
        cubic = trilinearAlongLine(corners, local, direction);
        cubicReady = true;
      }
      const double upper = hit.found ? hit.t - tReference : tCellEnd - tReference;
      double s = 0.0;
      if (firstRoot(cubic, isoValues[i], tCell - tReference, upper, s))
      {
        hit.found = true;
        hit.t = tReference + s;
        hit.isoIndex = i;
      }
    }
    if (hit.found)
    {
      return hit;
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
      if (tNext[a] < tNext[axis])
      {
        axis = a;
      }
    }
    cell[axis] += stepDirection[axis];
    if (cell[axis] < 0 || cell[axis] > dims[axis] - 2)
    {
      break;
    }
    tCell = tNext[axis];
    tNext[axis] += tDelta[axis];
  }
  return hit;
}
}

#endif

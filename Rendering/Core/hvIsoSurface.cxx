#include "hvIsoSurface.h"

namespace hv
{
Cubic trilinearAlongLine(const double corners[8], const glm::dvec3& p0, const glm::dvec3& d)
{
  // Each corner's weight is a product of three linear factors (a + b s): X0 = 1 - x, X1 = x.
  Cubic result;
  for (int corner = 0; corner < 8; ++corner)
  {
    double a[3];
    double b[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      const bool upper = (corner >> axis) & 1;
      a[axis] = upper ? p0[axis] : 1.0 - p0[axis];
      b[axis] = upper ? d[axis] : -d[axis];
    }
    const double v = corners[corner];
    result.c[0] += v * a[0] * a[1] * a[2];
    result.c[1] += v * (b[0] * a[1] * a[2] + a[0] * b[1] * a[2] + a[0] * a[1] * b[2]);
    result.c[2] += v * (b[0] * b[1] * a[2] + b[0] * a[1] * b[2] + a[0] * b[1] * b[2]);
    result.c[3] += v * b[0] * b[1] * b[2];
  }
  return result;
}

namespace
{
/// Illinois regula falsi on [a, b] where g(a) and g(b) have opposite signs.
double illinois(const Cubic& cubic, double value, double a, double b, double ga, double gb)
{
  int side = 0;
  for (int iteration = 0; iteration < 100 && std::abs(b - a) > 1e-12 * (1.0 + std::abs(a));
       ++iteration)
  {
    const double c = (a * gb - b * ga) / (gb - ga);
    const double gc = cubic(c) - value;
    if (gc == 0.0)
    {
      return c;
    }
    if ((gc < 0.0) == (gb < 0.0))
    {
      b = c;
      gb = gc;
      if (side == -1)
      {
        ga *= 0.5;
      }
      side = -1;
    }
    else
    {
      a = c;
      ga = gc;
      if (side == 1)
      {
        gb *= 0.5;
      }
      side = 1;
    }
  }
  return 0.5 * (a + b);
}
}

bool firstRoot(const Cubic& cubic, double value, double s0, double s1, double& root)
{
  if (!(s1 > s0))
  {
    return false;
  }
  // Knots: the ends and the turning points (roots of 3 c3 s^2 + 2 c2 s + c1) between them.
  double knots[4] = { s0, s1, s1, s1 };
  int knotCount = 1;
  const double qa = 3.0 * cubic.c[3];
  const double qb = 2.0 * cubic.c[2];
  const double qc = cubic.c[1];
  double turning[2];
  int turningCount = 0;
  if (qa != 0.0)
  {
    const double discriminant = qb * qb - 4.0 * qa * qc;
    if (discriminant > 0.0)
    {
      // The numerically stable pair of roots.
      const double q = -0.5 * (qb + std::copysign(std::sqrt(discriminant), qb));
      turning[turningCount++] = q / qa;
      if (q != 0.0)
      {
        turning[turningCount++] = qc / q;
      }
    }
  }
  else if (qb != 0.0)
  {
    turning[turningCount++] = -qc / qb;
  }
  std::sort(turning, turning + turningCount);
  for (int i = 0; i < turningCount; ++i)
  {
    if (turning[i] > s0 && turning[i] < s1)
    {
      knots[knotCount++] = turning[i];
    }
  }
  knots[knotCount++] = s1;
  double left = cubic(knots[0]) - value;
  for (int k = 0; k + 1 < knotCount; ++k)
  {
    const double right = cubic(knots[k + 1]) - value;
    if (left == 0.0)
    {
      root = knots[k];
      return true;
    }
    if ((left < 0.0) != (right < 0.0))
    {
      root =
        right == 0.0 ? knots[k + 1] : illinois(cubic, value, knots[k], knots[k + 1], left, right);
      return true;
    }
    left = right;
  }
  return false;
}
}

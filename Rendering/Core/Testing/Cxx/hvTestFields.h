// Synthetic fields shared by the core tests.
#ifndef hvTestFields_h
#define hvTestFields_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <vector>

namespace hvtest
{
/// n^3 voxels (x fastest): the sum of Gaussian blobs amplitude exp(-r^2 / spread) around
/// `centres`, capped at `ceiling` (saturated plateaus where it is below the peaks), as type T.
template <typename T>
std::vector<T> blobField(int n, std::initializer_list<glm::dvec3> centres, double amplitude,
  double spread, double ceiling = std::numeric_limits<double>::infinity())
{
  std::vector<T> values(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        double v = 0.0;
        for (const glm::dvec3& c : centres)
        {
          const double r = glm::length(glm::dvec3(i, j, k) - c);
          v += amplitude * std::exp(-r * r / spread);
        }
        values[i + static_cast<std::size_t>(n) * (j + static_cast<std::size_t>(n) * k)] =
          static_cast<T>(std::min(v, ceiling));
      }
  return values;
}
}

#endif

// A ray-cast image and its statistics, shared by the core tests that compare images.
#ifndef hvTestRender_h
#define hvTestRender_h

#include "hvRayCaster.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace hvtest
{
/// castRays' premultiplied RGBA floats of a frame and the statistics it returned.
struct Render
{
  std::vector<float> rgba;
  hv::RayCastStatistics stats;
};

inline Render castRays(const hv::RayCastFrame& frame)
{
  Render out;
  out.rgba.assign(4 * static_cast<std::size_t>(frame.width) * frame.height, 0.0f);
  out.stats = hv::castRays(frame, out.rgba.data());
  return out;
}

/// The largest difference of two images' channels (the same size).
inline float largestDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  float largest = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    largest = std::max(largest, std::abs(a[i] - b[i]));
  }
  return largest;
}
}

#endif

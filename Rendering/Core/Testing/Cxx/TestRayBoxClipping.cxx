// Ray-box clipping (slab method): hits, misses, axis-parallel rays, rays starting inside.
#include "hvRayGeometry.h"
#include "hvTestCheck.h"

int TestRayBoxClipping(int, char*[])
{
  int failures = 0;
  const glm::dvec3 lo(0.0), hi(2.0, 4.0, 6.0);
  double t0 = 0.0, t1 = 0.0;

  // Straight through along x from outside: enters at x = 0, leaves at x = 2.
  HV_CHECK(hv::clipSegmentToBox({ -1, 1, 1 }, { 1, 0, 0 }, lo, hi, 0, 10, t0, t1));
  HV_CHECK_NEAR(t0, 1.0, 1e-12);
  HV_CHECK_NEAR(t1, 3.0, 1e-12);

  // Diagonal ray: (-1,-1,-1) + t (1,1,1)/sqrt(3) enters at the corner (0,0,0), leaves at x = 2.
  const double s = 1.0 / std::sqrt(3.0);
  HV_CHECK(hv::clipSegmentToBox({ -1, -1, -1 }, { s, s, s }, lo, hi, 0, 100, t0, t1));
  HV_CHECK_NEAR(t0, std::sqrt(3.0), 1e-12);
  HV_CHECK_NEAR(t1, 3.0 * std::sqrt(3.0), 1e-12);

  // Parallel to an axis but outside the slab in another axis: a miss.
  HV_CHECK(!hv::clipSegmentToBox({ -1, 5, 1 }, { 1, 0, 0 }, lo, hi, 0, 10, t0, t1));
  // Pointing away from the box: a miss.
  HV_CHECK(!hv::clipSegmentToBox({ -1, 1, 1 }, { -1, 0, 0 }, lo, hi, 0, 10, t0, t1));
  // Segment too short to reach the box: a miss.
  HV_CHECK(!hv::clipSegmentToBox({ -1, 1, 1 }, { 1, 0, 0 }, lo, hi, 0, 0.5, t0, t1));

  // Starting inside: the segment starts at tMin, ends at the exit.
  HV_CHECK(hv::clipSegmentToBox({ 1, 1, 1 }, { 0, 0, 1 }, lo, hi, 0, 10, t0, t1));
  HV_CHECK_NEAR(t0, 0.0, 1e-12);
  HV_CHECK_NEAR(t1, 5.0, 1e-12);

  // Ending inside: the far end clips it.
  HV_CHECK(hv::clipSegmentToBox({ 1, 1, -2 }, { 0, 0, 1 }, lo, hi, 0, 3, t0, t1));
  HV_CHECK_NEAR(t0, 2.0, 1e-12);
  HV_CHECK_NEAR(t1, 3.0, 1e-12);
  return failures == 0 ? 0 : 1;
}

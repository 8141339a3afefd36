// The first-sample formula of section 3.2 (e + floor(t/s) s d): skipping never moves a sample.
#include "hvRayGeometry.h"
#include "hvTestCheck.h"

int TestFirstSampleAlignment(int, char*[])
{
  int failures = 0;
  HV_CHECK(hv::firstSampleIndex(0.0, 0.5) == 0);
  HV_CHECK(hv::firstSampleIndex(-3.0, 0.5) == 0); // a start before the entry clamps to it
  HV_CHECK(hv::firstSampleIndex(0.49, 0.5) == 0);
  HV_CHECK(hv::firstSampleIndex(0.5, 0.5) == 1);
  HV_CHECK(hv::firstSampleIndex(7.3, 0.5) == 14);
  HV_CHECK(hv::firstSampleIndex(7.3, 0.25) == 29);

  // For any start, the first sample (at the step midpoint e + (m + 1/2) s) lies within one step
  // of the start, and never more than half a step before it: every sample at or beyond the start
  // that the unskipped ray takes is taken.
  const double step = 0.37;
  for (double start = 0.0; start < 20.0; start += 0.013)
  {
    const long m = hv::firstSampleIndex(start, step);
    const double first = (m + 0.5) * step;
    HV_CHECK(first >= start - 0.5 * step - 1e-12);
    HV_CHECK(first < start + step);
    // The unskipped ray's samples are (k + 1/2) s for k = 0, 1, ...: the same lattice.
    const double k = first / step - 0.5;
    HV_CHECK_NEAR(k, std::round(k), 1e-9);
  }
  return failures == 0 ? 0 : 1;
}

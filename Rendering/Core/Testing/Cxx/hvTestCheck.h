// A minimal check macro for the core's unit tests: prints the failed expression and location.
#ifndef hvTestCheck_h
#define hvTestCheck_h

#include <cmath>
#include <iostream>

#define HV_CHECK(condition)                                                                        \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition "\n";              \
      ++failures;                                                                                  \
    }                                                                                              \
  } while (false)

#define HV_CHECK_NEAR(actual, expected, tolerance)                                                 \
  do                                                                                               \
  {                                                                                                \
    const double hvActual = (actual);                                                              \
    const double hvExpected = (expected);                                                          \
    if (!(std::abs(hvActual - hvExpected) <= (tolerance)))                                         \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": " #actual " = " << hvActual << ", expected "  \
                << hvExpected << " +- " << (tolerance) << "\n";                                    \
      ++failures;                                                                                  \
    }                                                                                              \
  } while (false)

#endif

#include "hvRayCaster.h"

#include "hvIsoSurface.h"
#include "hvParallel.h"
#include "hvRayGeometry.h"
#include "hvStepQuadrature.h"
#include "hvTransferTable.h"
#include "hvVolume.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>


// The per-sample lambdas of the composite ray stay inlined into its loop (HV_ALWAYS_INLINE,
// hvTransferTable.h: GCC and Clang would otherwise outline them as the loop grows, and their
// hoisted loads with them).

// The kernel (hvRayCasterKernel.inl) is compiled twice where the compiler can target x86-64-v3
// function by function (GCC on x86-64, building for the baseline) and the build asks for it
// (HYBRIDVOLUME_X86_64_V3_KERNEL): for x86-64's baseline (SSE2) and for x86-64-v3 (AVX2, FMA).
// castRays runs the second where the CPU has it.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
  !(defined(__AVX2__) && defined(__FMA__)) && !defined(HV_RAY_CAST_KERNEL_BASELINE_ONLY)
#define HV_RAY_CAST_KERNEL_X86_64_V3 1
#else
#define HV_RAY_CAST_KERNEL_X86_64_V3 0
#endif

namespace hv
{
namespace
{

// HV_KERNEL_AVX2: whether the copy being compiled uses the headers' AVX2 helpers (hvInline.h):
// the baseline's only where the whole build targets AVX2 and FMA.
#if HV_VOLUME_AVX2 && HV_TRANSFER_TABLE_AVX2 && defined(__AVX2__) && defined(__FMA__)
#define HV_KERNEL_AVX2 1
#else
#define HV_KERNEL_AVX2 0
#endif
namespace baseline
{
#include "hvRayCasterKernel.inl"
}
#undef HV_KERNEL_AVX2

#if HV_RAY_CAST_KERNEL_X86_64_V3
// Every function defined from here to pop_options (the kernel's, its lambdas included) is
// compiled for x86-64-v3; the headers' inline functions it calls were compiled before, for the
// baseline, and are inlined into it (or called as they are). Floating-point contraction is
// GCC's default here (-ffp-contract=fast for C++): a * b + c becomes one FMA, rounded once.
#pragma GCC push_options
#pragma GCC target("avx2,fma,bmi,bmi2,lzcnt,movbe,popcnt,f16c,sse4.2")
#define HV_KERNEL_AVX2 (HV_VOLUME_AVX2 && HV_TRANSFER_TABLE_AVX2)
namespace x86_64_v3
{
#include "hvRayCasterKernel.inl"
}
#undef HV_KERNEL_AVX2
#pragma GCC pop_options
#endif

/// What RayCastKernel::Automatic runs: x86-64-v3 where it is compiled and the CPU has AVX2 and
/// FMA, unless the environment's HYBRIDVOLUME_RAY_CAST_KERNEL says "baseline".
RayCastKernel automaticKernel()
{
  static const RayCastKernel kernel = []
  {
    const char* asked = std::getenv("HYBRIDVOLUME_RAY_CAST_KERNEL");
    if (asked && std::strcmp(asked, "baseline") == 0)
    {
      return RayCastKernel::Baseline;
    }
    return rayCastKernelAvailable(RayCastKernel::X86_64_V3) ? RayCastKernel::X86_64_V3
                                                             : RayCastKernel::Baseline;
  }();
  return kernel;
}
}

bool rayCastKernelAvailable(RayCastKernel kernel)
{
  switch (kernel)
  {
    case RayCastKernel::Automatic:
    case RayCastKernel::Baseline:
      return true;
    case RayCastKernel::X86_64_V3:
#if HV_RAY_CAST_KERNEL_X86_64_V3
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
        __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") &&
        __builtin_cpu_supports("popcnt") && __builtin_cpu_supports("sse4.2");
#else
      return false;
#endif
  }
  return false;
}

RayCastKernel resolveRayCastKernel(RayCastKernel kernel)
{
  if (kernel == RayCastKernel::Automatic)
  {
    return automaticKernel();
  }
  return rayCastKernelAvailable(kernel) ? kernel : RayCastKernel::Baseline;
}

const char* rayCastKernelName(RayCastKernel kernel)
{
  switch (kernel)
  {
    case RayCastKernel::Automatic:
      return "automatic";
    case RayCastKernel::Baseline:
      return "baseline";
    case RayCastKernel::X86_64_V3:
      return "x86-64-v3";
  }
  return "unknown";
}


double jitterOffset(int px, int py)
{
  // A 32-bit integer mix of the pixel's coordinates (no state: the same offset in every frame
  // and thread); its top 24 bits, plus one, over 2^24: in (0, 1].
  std::uint32_t h = static_cast<std::uint32_t>(px) * 0x9E3779B1u ^
    (static_cast<std::uint32_t>(py) + 0x7F4A7C15u) * 0x85EBCA77u;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return static_cast<double>((h >> 8) + 1u) / 16777216.0;
}

RayCastStatistics castRays(const RayCastFrame& frame, float* rgba)
{
  RayCastStatistics total;
  total.kernel = resolveRayCastKernel(frame.kernel);
  if (frame.width <= 0 || frame.height <= 0)
  {
    return total;
  }
  if (!frame.table || frame.table->empty())
  {
    // Nothing to classify with: a transparent image, no hits.
    const std::size_t pixels = static_cast<std::size_t>(frame.width) * frame.height;
    std::fill(rgba, rgba + 4 * pixels, 0.0f);
    if (frame.firstHitDistance)
    {
      std::fill(frame.firstHitDistance, frame.firstHitDistance + pixels, -1.0f);
    }
    return total;
  }
#if HV_RAY_CAST_KERNEL_X86_64_V3
  if (total.kernel == RayCastKernel::X86_64_V3)
  {
    total = x86_64_v3::castFrame(frame, rgba);
    total.kernel = RayCastKernel::X86_64_V3;
    return total;
  }
#endif
  total = baseline::castFrame(frame, rgba);
  total.kernel = RayCastKernel::Baseline;
  return total;
}
}

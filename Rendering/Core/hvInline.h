// HV_ALWAYS_INLINE: forces a small function inline into the ray caster's loop (GCC and Clang
// otherwise call some of them out of line from the large loop: the table's accessors once per
// sample, the gradient and the shading once or twice per visible step; and they outline the
// loop's lambdas as it grows). Field's sampling and gradient members and its voxel readers
// (hvVolume.h) are forced inline for a second reason: where the ray caster has two kernels
// (hvRayCaster.cxx: the baseline's and x86-64-v3's), each must compute every sample and gradient
// with its own instructions on every path (FMA in one path and a call to the baseline's
// out-of-line copy in another broke bit-for-bit skipping).
#ifndef hvInline_h
#define hvInline_h

// HV_NO_FORCED_INLINE (the sanitizer build) leaves every such choice to the compiler: the
// instrumented kernel, every lambda forced into its loop, took most of that test's ten minutes to
// compile.
#if defined(__GNUC__) && !defined(HV_NO_FORCED_INLINE)
#define HV_ALWAYS_INLINE __attribute__((always_inline))
#else
#define HV_ALWAYS_INLINE
#endif

#endif

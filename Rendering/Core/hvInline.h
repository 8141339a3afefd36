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

// HV_NOINLINE: never inlined. Keeps a rarely taken path (a lambda: after its parameter list) out
// of the hot loop around it (the ray caster's integrateVisible), and gives the few members on
// rare paths that are not forced inline (Field's gradient at the volume's border) one copy and
// one rounding for every caller: left to the compiler, a call site that it inlines contracts
// products into FMA where the out-of-line copy, which other call sites and the other kernel
// call, does not (a float field then rendered 1 ulp away from the same values as bytes).
#if defined(__GNUC__)
#define HV_NOINLINE __attribute__((noinline))
#else
#define HV_NOINLINE
#endif

// HV_AVX2: the headers' AVX2 helpers (Field::gradientPairAvx2, TransferTable::meanColorAvx2) for
// the x86-64-v3 ray-casting kernel (hvRayCaster.cxx), where GCC compiles such functions one by
// one (target attribute) while the rest builds for the baseline. Only code compiled for AVX2 and
// FMA may call them (the kernel's, or a function with HV_TARGET_AVX2). GCC's target pragma
// defines no __AVX2__, so the kernel tells its two copies apart by HV_KERNEL_AVX2 (hvRayCaster.cxx).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define HV_AVX2 1
#define HV_TARGET_AVX2 __attribute__((target("avx2,fma")))
#else
#define HV_AVX2 0
#define HV_TARGET_AVX2
#endif

#endif

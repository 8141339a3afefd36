// HV_ALWAYS_INLINE: forces a small function inline into the ray caster's loop (GCC and Clang
// otherwise call some of them out of line from the large loop: the table's accessors once per
// sample, the gradient and the shading once or twice per visible step; and they outline the
// loop's lambdas as it grows).
#ifndef hvInline_h
#define hvInline_h

#if defined(__GNUC__)
#define HV_ALWAYS_INLINE __attribute__((always_inline))
#else
#define HV_ALWAYS_INLINE
#endif

#endif

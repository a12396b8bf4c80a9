// The contact pieces are small functions for clarity and tests; in the kernel they must inline,
// which GCC does not always decide on its own for Eigen-heavy bodies (seen in perf: 30% of the
// time in out-of-line calls). A sanitizer build defines GSDEM_NO_FORCED_INLINE: instrumented and
// flattened, the kernels take GCC a quarter of an hour to compile.
#pragma once
#if defined(__GNUC__) && !defined(GSDEM_NO_FORCED_INLINE)
#define GSDEM_INLINE inline __attribute__((always_inline))
// On the kernel itself: everything it calls is inlined into it (the wall lambda and the Eigen
// operations inside it were still out-of-line calls, 6% of a squeeze's time).
#define GSDEM_FLATTEN __attribute__((flatten))
#else
#define GSDEM_INLINE inline
#define GSDEM_FLATTEN
#endif

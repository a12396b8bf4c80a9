// The contact pieces are small functions for clarity and tests; in the kernel they must inline,
// which GCC does not always decide on its own for Eigen-heavy bodies (seen in perf: 30% of the
// time in out-of-line calls).
#pragma once
#if defined(__GNUC__)
#define GSDEM_INLINE inline __attribute__((always_inline))
#else
#define GSDEM_INLINE inline
#endif

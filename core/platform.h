// Every compiler-specific construct the library uses, in one place.
//
// gcc and clang (and every compiler built on them: mingw-w64's gcc, emscripten's clang, clang-cl)
// take the GNU forms. MSVC takes the documented intrinsic or plain C++ equivalent of each. MSVC
// cannot be run where mfp is tested (README: Platforms), so its branches are kept to those
// one-line equivalents. None of these changes a result: they only steer the optimiser, or name
// the same arithmetic, so every build gives the same bits.
#pragma once

#include <stdint.h>

#if defined(__GNUC__) || defined(__clang__)
#define MFP_GNU_COMPILER 1
#elif defined(_MSC_VER)
#define MFP_MSVC_COMPILER 1
#include <intrin.h>
#else
#error "mfp: core/platform.h knows gcc, clang and MSVC; add this compiler's forms here"
#endif

#if MFP_GNU_COMPILER
#define MFP_PRAGMA(text) _Pragma(#text)
// Fully unrolls the short loop that follows (the 3 or 4 components of a vector): -O2 does not,
// and its loop overhead was a third of a normalisation.
#define MFP_UNROLL(count) MFP_PRAGMA(GCC unroll count)
// Inlines a helper the compiler would keep out of line at -O2, where the call's cost is on the
// critical path: an argument passed through the stack, or a chain of calls handing arrays on.
#define MFP_ALWAYS_INLINE __attribute__((always_inline)) inline
// The condition is expected to hold: the branch that follows is the hot path.
#define MFP_LIKELY(condition) __builtin_expect(!!(condition), 1)
// A function for a rare case (a degenerate input's fallback), kept out of line and apart from
// the hot code it would otherwise be inlined into.
#define MFP_COLD __attribute__((noinline, cold))
#else
#define MFP_UNROLL(count)
#define MFP_ALWAYS_INLINE __forceinline
#define MFP_LIKELY(condition) (condition)
#define MFP_COLD __declspec(noinline)
#endif

// Always inline under clang only: clang kept normalize_components out of line, its components
// passed through memory (two-bone 7% slower at -O3); gcc inlines it where it pays, and forced it
// was 7% slower at -O2.
#if defined(__clang__)
#define MFP_ALWAYS_INLINE_UNDER_CLANG MFP_ALWAYS_INLINE
#else
#define MFP_ALWAYS_INLINE_UNDER_CLANG inline
#endif

namespace mfp::core {

// The number of leading zero bits of v, for v != 0 (0..63).
inline int count_leading_zeros(uint64_t v) {
#if MFP_GNU_COMPILER
  return __builtin_clzll(v);
#elif defined(_M_X64) || defined(_M_ARM64)
  unsigned long top;  // the index of the highest set bit
  _BitScanReverse64(&top, v);
  return 63 - (int)top;
#else
  unsigned long top;
  if (_BitScanReverse(&top, (unsigned long)(v >> 32))) return 31 - (int)top;
  _BitScanReverse(&top, (unsigned long)v);
  return 63 - (int)top;
#endif
}

// *sum = a + b; true when the exact sum does not fit in int32 (*sum then holds it wrapped).
inline bool add_overflows(int32_t a, int32_t b, int32_t *sum) {
#if MFP_GNU_COMPILER
  return __builtin_add_overflow(a, b, sum);
#else
  const int64_t exact = (int64_t)a + b;
  *sum = (int32_t)(uint32_t)exact;
  return exact < INT32_MIN || exact > INT32_MAX;
#endif
}

// *difference = a - b; true when the exact difference does not fit in int32.
inline bool sub_overflows(int32_t a, int32_t b, int32_t *difference) {
#if MFP_GNU_COMPILER
  return __builtin_sub_overflow(a, b, difference);
#else
  const int64_t exact = (int64_t)a - b;
  *difference = (int32_t)(uint32_t)exact;
  return exact < INT32_MIN || exact > INT32_MAX;
#endif
}

}  // namespace mfp::core

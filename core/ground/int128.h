// Signed 128-bit integers, just enough for exact geometric predicates.
//
// The exact ray-triangle test multiplies three 32-bit coordinates (and the
// box test compares fractions of 62-bit and 47-bit values), which does not fit
// in 64 bits. __int128 is not available on i686 and armhf, so this is a
// portable two's-complement pair of 64-bit words: add, negate, 64x64->128
// multiply, sign, and a rounded right shift back to 64 bits.
#pragma once

#include <stdint.h>

namespace mfp::core {

struct i128 {
  uint64_t lo;
  uint64_t hi;  // two's complement: the value is (int64)hi * 2^64 + lo
};

inline i128 make_i128(int64_t v) { return {(uint64_t)v, v < 0 ? ~(uint64_t)0 : 0}; }

inline i128 operator+(i128 a, i128 b) {
  uint64_t lo = a.lo + b.lo;
  return {lo, a.hi + b.hi + (lo < a.lo ? 1u : 0u)};
}

inline i128 operator-(i128 a) {
  uint64_t lo = ~a.lo + 1;
  return {lo, ~a.hi + (lo == 0 ? 1u : 0u)};
}

inline i128 operator-(i128 a, i128 b) { return a + (-b); }

inline bool is_negative(i128 a) { return (a.hi >> 63) != 0; }

inline int sign(i128 a) { return is_negative(a) ? -1 : (a.hi == 0 && a.lo == 0 ? 0 : 1); }

// Exact product of two 64-bit integers.
inline i128 mul_wide(int64_t a, int64_t b) {
  uint64_t ua = a < 0 ? (uint64_t)0 - (uint64_t)a : (uint64_t)a;
  uint64_t ub = b < 0 ? (uint64_t)0 - (uint64_t)b : (uint64_t)b;
  uint64_t a0 = ua & 0xFFFFFFFFu, a1 = ua >> 32, b0 = ub & 0xFFFFFFFFu, b1 = ub >> 32;
  uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
  i128 r = {(p00 & 0xFFFFFFFFu) | (mid << 32), p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32)};
  return (a < 0) != (b < 0) ? -r : r;
}

// a < b, for values well inside the 128-bit range (all our uses are below 2^120).
inline bool less(i128 a, i128 b) { return is_negative(a - b); }

// Number of significant bits of |a| (0 for 0).
int bit_length(i128 a);

// a / 2^shift rounded half away from zero, 0 <= shift < 128. The caller
// guarantees the result fits in 64 bits.
int64_t shift_round(i128 a, int shift);

}  // namespace mfp::core

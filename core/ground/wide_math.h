// Integer helpers shared by the shape tests: exact Q16.16 quotients of wide
// values, floor division, and scaling an exact normal down to 28 bits.
#pragma once

#include <stdint.h>

#include "int128.h"
#include "math/vec3.h"

namespace mfp::core {

// Normals used in plane equations are kept with at most this many bits per
// component, so that normal . (point - origin) fits in 64 bits for any two
// points the C layer admits (|difference| < 2^32.5 raw).
constexpr int kNormalBits = 28;

// The vector scaled by a power of two, rounded half away from zero, so that
// no component exceeds 2^kNormalBits in magnitude; unchanged when it already
// fits. The direction changes by at most 2^-27 radians.
wide3 reduce_normal(i128 x, i128 y, i128 z);

// For v > 0.
inline bool is_power_of_two(int64_t v) { return (v & (v - 1)) == 0; }

// n / d rounded half up, for n >= 0 and d a power of two: div_round(n, d) without a division
// (a unit ray straight down onto level ground, whose normal is unit too, divides by 2^16 * 2^16).
inline int64_t shift_round_up(int64_t n, int64_t d) {
  const int k = 63 - count_leading_zeros((uint64_t)d);
  // floor((n + d/2) / d) is the quotient plus one exactly when the remainder is d/2 or more; in
  // unsigned arithmetic the sum cannot overflow (n < 2^63, d/2 < 2^62).
  return (int64_t)(((uint64_t)n + ((uint64_t)d >> 1)) >> k);
}

// round(num * 2^16 / den) for num >= 0 and 0 < den < 2^47, into *out. False
// (and *out untouched) when the result exceeds limit (limit < 2^46). Inline, and without a call
// in it: it is in every ray's plane test.
inline bool div_q16(int64_t num, int64_t den, int64_t limit, int64_t *out) {
  int64_t t;
  if (MFP_LIKELY(num < ((int64_t)1 << 47))) {
    // One division: num * 2^16 fits, and the whole part below is an integer times 2^16, so
    // rounding the whole quotient rounds only the remainder's part, as below. (A result past
    // limit fails either way: the whole-part test below only guards the product.)
    t = is_power_of_two(den) ? shift_round_up(num * 65536, den) : div_round(num * 65536, den);
  } else {
    int64_t whole = num / den;
    if (whole > limit / 65536 + 1) return false;  // also keeps whole * 65536 in range
    int64_t rest = num - whole * den;             // < den < 2^47: rest * 65536 fits
    t = whole * 65536 + div_round(rest * 65536, den);
  }
  if (t > limit) return false;
  *out = t;
  return true;
}

// floor(a / b), b != 0.
int64_t floor_div(int64_t a, int64_t b);

// num / den rounded half away from zero, for 0 < den < 2^63. The caller
// guarantees that the quotient fits in 64 bits.
int64_t div_round_wide(i128 num, int64_t den);

// floor(sqrt(v)) for v >= 0 below 2^64; above, the root of v with its low bits
// dropped (an even number of them, so that 62 remain): within 2^(bits/2 - 31)
// of the truth, relatively 2^-30.
uint64_t isqrt_wide(i128 v);

// r * |n| rounded, for 0 <= r <= 2^31 and components of n within 2^28: the
// length to a relative 2^-30, so that a sphere's reach along a plane's normal
// stays exact to a fraction of a raw unit even where a ray grazes the plane
// (where an error in it is multiplied by 1 / cos of the angle of incidence).
int64_t times_length(int64_t r, wide3 n);

// d . (a x b), exactly. Each d[i] * a[j] must fit in 64 bits (the caller's
// bounds), each full term then fits in 128.
i128 triple_product(const int64_t d[3], const int64_t a[3], const int64_t b[3]);

}  // namespace mfp::core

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

// round(num * 2^16 / den) for num >= 0 and 0 < den < 2^47, into *out. False
// (and *out untouched) when the result exceeds limit (limit < 2^46).
bool div_q16(int64_t num, int64_t den, int64_t limit, int64_t *out);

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

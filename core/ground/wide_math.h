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

}  // namespace mfp::core

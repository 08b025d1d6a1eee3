// The ranges mfp accepts (docs/DESIGN.md, "Input ranges": inputs are range-checked so that no
// internal product overflows). The C header publishes the same numbers.
#pragma once

#include "math/quat.h"

namespace mfp::core {

constexpr fx kMaxCoordinate = from_int(16384);  // |position component|
constexpr fx kMaxLimbReach = from_int(64);      // limb joint from the root, per axis
constexpr fx kMaxLength = from_int(64);         // lengths and distances in definitions

inline bool in_range(fx v, fx lo, fx hi) { return v >= lo && v <= hi; }
inline bool is_length(fx v) { return in_range(v, 0, kMaxLength); }
inline bool is_position(vec3 p) {
  return in_range(p.x, -kMaxCoordinate, kMaxCoordinate) && in_range(p.y, -kMaxCoordinate, kMaxCoordinate) &&
         in_range(p.z, -kMaxCoordinate, kMaxCoordinate);
}

// Non-zero and within 10% of unit length: |q|^2 in [0.81, 1.21]. A float
// quaternion from an engine is always well inside; garbage is not.
inline bool is_rotation(quat q) {
  // Q32.32, unsigned: each square is at most 2^62, so the sum wraps only when all four are
  // INT32_MIN's (to 0, rejected); any other component beyond 1.1 alone puts it past the upper
  // bound, as the check of each component before the sum did.
  const uint64_t n = (uint64_t)((int64_t)q.x * q.x) + (uint64_t)((int64_t)q.y * q.y) +
                     (uint64_t)((int64_t)q.z * q.z) + (uint64_t)((int64_t)q.w * q.w);
  const uint64_t one = (uint64_t)1 << 32;
  return n >= one * 81 / 100 && n <= one * 121 / 100;
}

}  // namespace mfp::core

// Conversions and range checks at the C boundary. Only the C layer knows
// about mfp_* types and status codes; the core sees its own types.
#pragma once

#include "mfp.h"

#include "allocator.h"
#include "input_limits.h"
#include "math/quat.h"
#include "ray.h"
#include "math/vec3.h"

namespace mfp::core {

inline vec3 to_core(mfp_vec3 v) { return {v.x, v.y, v.z}; }
inline quat to_core(mfp_quat q) { return {q.x, q.y, q.z, q.w}; }
inline mfp_vec3 to_c(vec3 v) { return {v.x, v.y, v.z}; }
inline mfp_quat to_c(quat q) { return {q.x, q.y, q.z, q.w}; }

// The range predicates (in_range, is_length, is_position, is_rotation) are
// the core's (input_limits.h), with the same numbers as the header.
static_assert(kMaxCoordinate == from_int(MFP_MAX_COORDINATE), "mfp.h and core/input_limits.h disagree");
static_assert(kMaxLimbReach == from_int(MFP_MAX_LIMB_REACH), "mfp.h and core/input_limits.h disagree");
static_assert(kMaxLength == from_int(MFP_MAX_LENGTH), "mfp.h and core/input_limits.h disagree");

inline bool is_flag(int32_t v) { return v == 0 || v == 1; }
inline bool is_zero(vec3 v) { return v.x == 0 && v.y == 0 && v.z == 0; }
// v outside [-limit, limit], as one unsigned comparison of 32 bits, for range tests made side by
// side and combined with | rather than a branch each (mfp_solve_two_bone's). For v a coordinate
// less another, with both within kMaxCoordinate (2^30 raw), the difference lies within 2^31,
// where none of its wrapped values lands in [0, 2 limit] for a limit below 2^30: so the test is
// exact wherever the coordinates' own tests pass, and those decide where they fail.
inline uint32_t outside(uint32_t v, uint32_t limit) { return v + limit > 2 * limit; }

// Each component within +-limit of the same component of center.
inline bool is_within(vec3 p, vec3 center, fx limit) {
  int64_t dx = (int64_t)p.x - center.x, dy = (int64_t)p.y - center.y, dz = (int64_t)p.z - center.z;
  return dx >= -limit && dx <= limit && dy >= -limit && dy <= limit && dz >= -limit && dz <= limit;
}

// Copies an optional C allocator (NULL: malloc/free). False when it is
// incomplete.
inline bool to_core(const mfp_allocator *a, Allocator *out) {
  if (!a) {
    *out = default_allocator();
    return true;
  }
  if (!a->alloc || !a->free) return false;
  *out = Allocator{a->alloc, a->free, a->user};
  return true;
}

}  // namespace mfp::core

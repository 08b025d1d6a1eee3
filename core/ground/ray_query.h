// A ray as the shape tests see it.
//
// Every shape test works with the ray origin o and a direction d whose
// components are at most 2^17 raw (a direction with a component of 2 m or
// more is scaled down by a power of two; any other is used exactly as
// given), and finds the parameter t (Q16.16, in units of d) of the hit
// o + d * t. With the shapes inside +-2^30 raw and the origin inside +-2^31
// raw, these bounds keep every product the tests form inside 64 bits, or
// inside 128 where the comment says so.
#pragma once

#include <stdint.h>

#include "ray.h"
#include "math/vec3.h"

namespace mfp::core {

// The longest parameter range a test sees. A scaled-down direction has a
// component of at least 2^16 raw, and representable points are less than
// 2^33 raw apart, so no representable hit lies beyond this along it; an
// unscaled ray is limited by its max_distance (< 2^31) anyway.
constexpr int64_t kMaxParam = (int64_t)1 << 35;

struct Bounds {
  int64_t lo[3], hi[3];  // inclusive, raw
};

struct RayQuery {
  int64_t o[3];
  int64_t d[3];      // |d[i]| <= 2^17
  int shift;         // the ray's direction is d * 2^shift (up to rounding)
  int64_t tmax;      // max_distance in units of d, Q16.16, 0..kMaxParam
  vec3 direction;    // the ray's direction as given
  uint32_t layer_mask;
};

// False when the ray cannot hit anything: zero direction, negative length.
bool prepare_ray(const Ray &ray, RayQuery *q);

// floor of coordinate `axis` of o + d * t.
inline int64_t coordinate_at(const RayQuery &q, int axis, int64_t t) {
  return q.o[axis] + ((q.d[axis] * t) >> 16);
}

// Narrows [*enter, *leave] to the parameters at which coordinate `axis` of
// the ray lies in [lo, hi] (conservative by a parameter unit either side).
// False when the range becomes empty.
bool narrow_to_slab(const RayQuery &q, int axis, int64_t lo, int64_t hi, int64_t *enter, int64_t *leave);

// A parameter range [*t0, *t1] within [0, limit] that contains every t at
// which the ray is inside the box b (conservative by a parameter unit). False
// when the ray certainly misses the box.
bool clip_to_bounds(const RayQuery &q, const Bounds &b, int64_t limit, int64_t *t0, int64_t *t1);

// Bounds that contain the ray's points for t in [t0, t1].
Bounds segment_bounds(const RayQuery &q, int64_t t0, int64_t t1);

// False when the two boxes are certainly apart.
inline bool overlap(const Bounds &a, const Bounds &b) {
  for (int i = 0; i < 3; ++i)
    if (a.hi[i] < b.lo[i] || b.hi[i] < a.lo[i]) return false;
  return true;
}

}  // namespace mfp::core

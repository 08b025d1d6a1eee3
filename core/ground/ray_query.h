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

// False when the ray cannot hit anything: zero direction, negative length. The general form, for
// any direction (out of line: every direction mfp casts is unit, and takes prepare_ray's
// shortcut, prepare_unit_ray).
bool prepare_any_ray(const Ray &ray, RayQuery *q);

// Whether |v| < 2^17: a direction whose every component is needs no scaling.
inline bool below_2_17(int64_t v) {
  const int64_t limit = ((int64_t)1 << 17) - 1;
  return (uint64_t)(v + limit) <= (uint64_t)(2 * limit);
}

// Whether a direction needs no scaling (every component below 2^17, as in any unit direction),
// so that prepare_unit_ray prepares the ray.
inline bool is_unscaled(vec3 d) { return below_2_17(d.x) && below_2_17(d.y) && below_2_17(d.z); }

// prepare_any_ray for a ray whose direction is_unscaled: shift 0, the direction as given. Of a
// Ray, or of any struct with its fields (the C layer's mfp_ray, read where it lies).
template <typename RayFields>
inline bool prepare_unit_ray(const RayFields &ray, RayQuery *q) {
  const vec3 d = {ray.direction.x, ray.direction.y, ray.direction.z};
  if (ray.max_distance < 0 || (d.x == 0 && d.y == 0 && d.z == 0)) return false;
  q->o[0] = ray.origin.x;
  q->o[1] = ray.origin.y;
  q->o[2] = ray.origin.z;
  q->d[0] = d.x;
  q->d[1] = d.y;
  q->d[2] = d.z;
  q->shift = 0;
  q->tmax = ray.max_distance;  // below 2^31, so below kMaxParam
  q->direction = d;
  q->layer_mask = ray.layer_mask;
  return true;
}

// prepare_any_ray, for a Ray or any struct with its fields, inline for the directions mfp casts.
template <typename RayFields>
inline bool prepare_ray(const RayFields &ray, RayQuery *q) {
  const vec3 d = {ray.direction.x, ray.direction.y, ray.direction.z};
  if (is_unscaled(d)) return prepare_unit_ray(ray, q);
  Ray copy = {};  // the fields prepare_any_ray reads
  copy.origin = {ray.origin.x, ray.origin.y, ray.origin.z};
  copy.direction = d;
  copy.max_distance = ray.max_distance;
  copy.layer_mask = ray.layer_mask;
  return prepare_any_ray(copy, q);
}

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

// Writing the reference ground's answer for one ray: its hit, or a miss.
//
// Field by field into any struct with Hit's fields (Hit itself, or the C layer's mfp_hit straight
// from mfp_ground_raycast), so that no copy of the hit is built and read back: a wide read of
// narrower writes still in flight stalls until they land, which cost more than a ray's plane test.
#pragma once

#include <stdint.h>

#include "ray.h"
#include "ray_query.h"
#include "math/vec3.h"

namespace mfp::core {

// hit 1 with its fields, or 0 with every field 0.
template <typename HitFields>
inline void write_hit(int32_t hit, int64_t distance, const int64_t point[3], vec3 normal, vec3 velocity,
                      HitFields *out) {
  out->hit = hit;
  out->distance = (fx)distance;
  out->point.x = (fx)point[0];
  out->point.y = (fx)point[1];
  out->point.z = (fx)point[2];
  out->normal.x = normal.x;
  out->normal.y = normal.y;
  out->normal.z = normal.z;
  out->surface_velocity.x = velocity.x;
  out->surface_velocity.y = velocity.y;
  out->surface_velocity.z = velocity.z;
}

// kMiss.
template <typename HitFields>
inline void write_miss(HitFields *out) {
  const int64_t origin[3] = {0, 0, 0};
  write_hit(0, 0, origin, kZero3, kZero3, out);
}

// v * t / 2^16 rounded half away from zero, without saturating.
inline int64_t scaled(int64_t v, int64_t t) {
  return shift_round_half_away(v * t, 16);
}

// The hit at parameter t (in units of the query's direction) of the ray q was made from: its
// distance, and its point (on the ray, or a swept sphere's contact if given). A miss when the
// point does not fit in Q16.16.
template <typename HitFields>
inline void write_hit_at(const RayQuery &q, int64_t t, const int64_t *contact, vec3 normal, vec3 velocity,
                         HitFields *out) {
  // Back to units of the ray's own direction; t <= max_distance << shift, so
  // the rounded distance is still within max_distance.
  if (q.shift) t = (t + ((int64_t)1 << (q.shift - 1))) >> q.shift;
  const int64_t dir[3] = {q.direction.x, q.direction.y, q.direction.z};
  int64_t p[3];
  MFP_UNROLL(4) for (int i = 0; i < 3; ++i) {
    // A ray's point is on it; a sphere's is the contact, about r from its centre.
    p[i] = contact ? contact[i] : q.o[i] + scaled(dir[i], t);
    if (p[i] < kMin || p[i] > kMax) return write_miss(out);
  }
  write_hit(1, t, p, normal, velocity, out);
}

}  // namespace mfp::core

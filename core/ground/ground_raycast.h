// The reference ground's nearest-hit query.
#pragma once

#include "ground.h"
#include "general_cast.h"
#include "plane_ground.h"

namespace mfp::core {

// The nearest hit within max_distance among the layers in the ray's mask,
// kMiss if none, with the velocity of the shape hit. The hit satisfies the
// raycast contract: 0 <= distance <= max_distance, unit normal with
// dot(normal, direction) < 0, and for a ray (radius 0) point = origin +
// direction * distance rounded. A ray with radius > 0 sweeps a sphere
// (sphere_sweep.h): point is the contact on the surface. A negative radius,
// one above kMaxLength, or a sphere whose direction is not unit within 1/64,
// is a miss. A hit whose point does not fit in
// Q16.16 is a miss.
//
// The general query (general_cast.h) for every shape and sphere, out of line: what the fast path
// is held to (tests/test_ground_fast_path.cpp).
Hit ground_raycast_general(const Ground &g, const Ray &ray);

// The same answer for a Ray or any struct with its fields (the C layer's mfp_ray), written field
// by field into *out (a Hit, or any struct with its fields: hit_fields.h): the fast path of a ray
// on a ground of planes (plane_ground.h), which mfp_ground_raycast's loop keeps in registers,
// else the general query (general_cast.h), both reading the ray where it lies and writing the
// hit where it goes.
template <typename RayFields, typename HitFields>
inline void ground_raycast(const Ground &g, const RayFields &ray, HitFields *out) {
  if (casts_at_planes(g, ray)) return cast_at_planes(g, ray, out);
  cast_general(g, ray, out);
}

// ground_raycast of rays[0..count) into hits[0..count). On a level floor (plane_ground.h), a ray
// straight along y takes cast_at_level_floor's shortcut, the same answer, with the floor's
// values read once for all the rays (they would be read again after each hit's stores, which
// may alias them): a standing character's rays on a flat floor, the commonest there are.
template <typename RayFields, typename HitFields>
inline void ground_raycast_all(const Ground &g, const RayFields *rays, HitFields *hits, int32_t count) {
  if (is_level_floor(g)) {
    const LevelFloor floor = level_floor(g);
    for (int32_t k = 0; k < count; ++k) {
      if (rays[k].radius == 0 && is_vertical_unit(rays[k])) cast_at_level_floor(floor, rays[k], &hits[k]);
      else ground_raycast(g, rays[k], &hits[k]);
    }
    return;
  }
  for (int32_t k = 0; k < count; ++k) ground_raycast(g, rays[k], &hits[k]);
}

}  // namespace mfp::core

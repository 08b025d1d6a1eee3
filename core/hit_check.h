// The raycast callback is the caller's code: a hit that contradicts its ray
// is treated as a miss, so nonsense from the engine cannot move a foot.
#pragma once

#include "ray.h"

namespace mfp::core {

// How far a reported point may be from origin + direction * distance, besides the radius of a
// sphere cast (whose contact is on the sphere, not at its centre).
constexpr fx kHitPointTolerance = kOne / 256;

// Whether the hit of a ray of the given radius cast from `cast` along the unit `direction` is one
// mfp uses: not when hit is not 1, the distance is outside 0..max_distance, the point is farther
// than radius + kHitPointTolerance from the centre at that distance, or the normal is
// zero or faces away from the ray. A hit that passes is used as reported (its normal any non-zero
// length); one that fails is a miss. Inline: it runs for every ray of every step.
inline bool hit_is_valid(const CastRay &cast, vec3 direction, fx radius, const Hit &reported) {
  if (reported.hit != 1) return false;
  if (reported.distance < 0 || reported.distance > cast.max_distance) return false;
  const vec3 expected = add(cast.origin, scale(direction, reported.distance));
  if (distance_exceeds(expected, reported.point, radius + kHitPointTolerance)) return false;
  // Only the foot ray's normal is ever used as a direction, so it alone is normalised, later
  // (contact_normal). Facing is judged on the normal as reported, before any rounding.
  return reported.normal != kZero3 && dot_raw(reported.normal, direction) <= 0;
}

// Makes *hit (a valid hit or a miss) the hit the placement uses: its point where the ray came to
// rest. For a ray that is the reported point; for a sphere, its lowest point along the ray,
// origin + direction * (distance + radius), which is where a ray would rest on a flat floor under it.
inline void rest_hit(const CastRay &cast, vec3 direction, fx radius, Hit *hit) {
  if (radius == 0 || !hit->hit) return;
  hit->point = add(cast.origin, scale(direction, add_sat(hit->distance, radius)));
}

}  // namespace mfp::core

// The raycast callback is the caller's code: a hit that contradicts its ray
// is treated as a miss, so nonsense from the engine cannot move a foot.
#pragma once

#include "ray.h"

namespace mfp::core {

// How far a reported point may be from origin + direction * distance.
constexpr fx kHitPointTolerance = kOne / 256;

// The hit as mfp uses it: a miss when hit is not 0 or 1, the distance is
// outside 0..max_distance, the point is off the ray, or the normal is zero or
// faces away from the ray; otherwise the same hit, its normal as reported (any non-zero length).
// Inline: it runs for every ray of every step.
inline Hit checked_hit(const Ray &ray, const Hit &reported) {
  if (reported.hit != 1) return kMiss;
  if (reported.distance < 0 || reported.distance > ray.max_distance) return kMiss;
  const vec3 expected = add(ray.origin, scale(ray.direction, reported.distance));
  if (distance_exceeds(expected, reported.point, kHitPointTolerance)) return kMiss;
  // Only the foot ray's normal is ever used as a direction, so it alone is normalised, later
  // (contact_normal). Facing is judged on the normal as reported, before any rounding.
  if (reported.normal == kZero3 || dot_raw(reported.normal, ray.direction) > 0) return kMiss;
  return reported;
}

}  // namespace mfp::core

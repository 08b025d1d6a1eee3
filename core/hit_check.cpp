#include "hit_check.h"

namespace mfp::core {

Hit checked_hit(const Ray &ray, const Hit &reported) {
  if (reported.hit != 1) return kMiss;
  if (reported.distance < 0 || reported.distance > ray.max_distance) return kMiss;
  vec3 expected = add(ray.origin, scale(ray.direction, reported.distance));
  if (distance_exceeds(expected, reported.point, kHitPointTolerance)) return kMiss;
  // Only the foot ray's normal is ever used as a direction, so it alone is normalised, later
  // (contact_normal). Facing is judged on the normal as reported, before any rounding.
  if (reported.normal == kZero3 || dot_raw(reported.normal, ray.direction) > 0) return kMiss;
  return reported;
}

}  // namespace mfp::core

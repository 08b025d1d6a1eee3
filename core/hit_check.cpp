#include "hit_check.h"

namespace mfp::core {

Hit checked_hit(const Ray &ray, const Hit &reported) {
  if (reported.hit != 1) return kMiss;
  if (reported.distance < 0 || reported.distance > ray.max_distance) return kMiss;
  vec3 expected = add(ray.origin, scale(ray.direction, reported.distance));
  if (distance_exceeds(expected, reported.point, kHitPointTolerance)) return kMiss;
  vec3 normal;
  if (!normalize(reported.normal, &normal)) return kMiss;
  if (dot_raw(normal, ray.direction) > 0) return kMiss;
  Hit h = reported;
  h.normal = normal;
  return h;
}

}  // namespace mfp::core

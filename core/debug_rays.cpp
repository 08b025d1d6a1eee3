#include "debug_rays.h"

namespace mfp::core {

DebugRay debug_ray(const Ray &ray, const Hit &hit) {
  static constexpr uint32_t kRgba[3] = {kDebugRgbaFoot, kDebugRgbaToe, kDebugRgbaSide};
  DebugRay d;
  d.from = ray.origin;
  d.to = add(ray.origin, scale(ray.direction, ray.max_distance));
  d.hit = hit.hit;
  d.hit_point = hit.hit ? hit.point : d.to;
  d.limb = ray.limb;
  d.kind = ray.kind;
  d.rgba = kRgba[ray.kind];
  return d;
}

}  // namespace mfp::core

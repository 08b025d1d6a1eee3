// docs/DESIGN.md, "Extra ray distance" and "Rays", and the hit check: the extra ray distance, a
// limb's three rays (spheres of foot_radius in 2.0), which reported hits count and where a
// sphere came to rest (core/foot_rays.cpp, core/hit_check.h).
#pragma once

#include "config.h"
#include "heading.h"

namespace oracle {

/// The fixed extra distance, or with auto_extra_ray_distance max when the
/// foot is within foot_ground_threshold of the root along U, else min.
template <class T>
T extra_ray_distance(const LimbConfig<T> &c, const Vec3<T> &foot, const Vec3<T> &root) {
  if (!c.auto_extra_ray_distance) return c.extra_ray_distance;
  const T height = std::abs(glm::dot(root - foot, c.up));
  return height < c.foot_ground_threshold ? c.extra_ray_distance_max : c.extra_ray_distance_min;
}

/// The foot, toe and side rays (in MFP_RAY_* order) along -U from above foot.
template <class T>
void foot_rays(const LimbConfig<T> &c, const HeadingFrame<T> &frame, const Vec3<T> &foot, T extra,
               uint32_t layer_mask, int32_t from_plant, Ray<T> out[kRaysPerLimb]) {
  const Vec3<T> down = -frame.up;
  const Vec3<T> origin = foot + frame.up * c.foot_offset_distance;
  const T base = c.foot_offset_distance + c.foot_height + extra;
  const Vec3<T> origins[kRaysPerLimb] = {origin, origin + frame.forward * c.foot_length,
                                         origin + frame.right * c.foot_half_width};
  const T lengths[kRaysPerLimb] = {base, base + c.foot_length * c.tan_rotation_limit,
                                   base + c.foot_half_width * c.tan_rotation_limit};
  for (int kind = 0; kind < kRaysPerLimb; ++kind)
    out[kind] = Ray<T>{origins[kind], down, lengths[kind], c.foot_radius, 0, c.limb, kind, from_plant, layer_mask};
}

/// The hit as the step uses it: a miss when the distance is outside
/// 0..max_distance, the point is farther than radius + 1/256 from the ray's
/// (the sphere's centre's) point at that distance, or the normal is zero or
/// faces away; else the hit with a unit normal.
template <class T>
Hit<T> checked_hit(const Ray<T> &ray, const Hit<T> &reported) {
  if (!reported.hit) return miss<T>();
  if (reported.distance < T(0) || reported.distance > ray.max_distance) return miss<T>();
  const Vec3<T> centre = ray.origin + ray.direction * reported.distance;
  if (glm::distance(centre, reported.point) > ray.radius + T(1) / T(256)) return miss<T>();
  Hit<T> h = reported;
  if (!normalize_to(reported.normal, &h.normal)) return miss<T>();
  if (glm::dot(h.normal, ray.direction) > T(0)) return miss<T>();
  return h;
}

/// Where the placement takes a checked hit to be: a ray's point as reported; for a sphere its
/// lowest point along the ray when it stopped, origin + direction (distance + radius).
template <class T>
Vec3<T> resting_point(const Ray<T> &ray, const Hit<T> &checked) {
  if (ray.radius == T(0) || !checked.hit) return checked.point;
  return ray.origin + ray.direction * (checked.distance + ray.radius);
}

}  // namespace oracle

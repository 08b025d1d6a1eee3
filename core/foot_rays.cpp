#include "foot_rays.h"

namespace mfp::core {

fx extra_ray_distance(const LimbConfig &config, vec3 foot, vec3 root) {
  const LimbSettings &s = config.settings;
  if (!s.auto_extra_ray_distance) return s.extra_ray_distance;
  fx height = abs(dot(sub(root, foot), config.up));
  return height < s.foot_ground_threshold ? s.extra_ray_distance_max : s.extra_ray_distance_min;
}

RayLengths ray_lengths(const LimbConfig &config, fx extra) {
  const LimbSettings &s = config.settings;
  const fx base = add_sat(add_sat(s.foot_offset_distance, s.foot_height), extra);
  // The toe and side rays reach further, so they still find ground that
  // slopes down at the rotation limit.
  return RayLengths{{base, add_sat(base, mul_sat(s.foot_length, config.tan_rotation_limit)),
                     add_sat(base, mul_sat(s.foot_half_width, config.tan_rotation_limit))}};
}

void foot_rays(const LimbConfig &config, const HeadingFrame &frame, vec3 foot, const RayLengths &lengths,
               uint32_t layer_mask, int32_t character, int32_t from_plant, Ray out[kRaysPerLimb]) {
  const LimbSettings &s = config.settings;
  const vec3 down = neg(frame.up);
  const vec3 origin = add(foot, scale(frame.up, s.foot_offset_distance));
  out[kRayFoot] = Ray{origin, down, lengths.length[kRayFoot], s.foot_radius, layer_mask, character, s.limb, kRayFoot, from_plant};
  out[kRayToe] = Ray{add(origin, scale(frame.forward, s.foot_length)), down, lengths.length[kRayToe], s.foot_radius,
                     layer_mask,
                     character, s.limb, kRayToe, from_plant};
  out[kRaySide] = Ray{add(origin, scale(frame.right, s.foot_half_width)), down, lengths.length[kRaySide],
                      s.foot_radius, layer_mask,
                      character, s.limb, kRaySide, from_plant};
}

}  // namespace mfp::core

#include "foot_rays.h"

namespace mfp::core {

fx extra_ray_distance(const LimbConfig &config, vec3 foot, vec3 root) {
  const LimbSettings &s = config.settings;
  if (!s.auto_extra_ray_distance) return s.extra_ray_distance;
  fx height = abs(dot(sub(root, foot), config.up));
  return height < s.foot_ground_threshold ? s.extra_ray_distance_max : s.extra_ray_distance_min;
}

void foot_rays(const LimbConfig &config, const HeadingFrame &frame, vec3 foot, fx extra, uint32_t layer_mask,
               int32_t character, Ray out[kRaysPerLimb]) {
  const LimbSettings &s = config.settings;
  const vec3 down = neg(frame.up);
  const vec3 origin = add(foot, scale(frame.up, s.foot_offset_distance));
  const fx base = add_sat(add_sat(s.foot_offset_distance, s.foot_height), extra);
  // The toe and side rays reach further, so they still find ground that
  // slopes down at the rotation limit.
  const vec3 origins[kRaysPerLimb] = {origin, add(origin, scale(frame.forward, s.foot_length)),
                                      add(origin, scale(frame.right, s.foot_half_width))};
  const fx lengths[kRaysPerLimb] = {base, add_sat(base, mul_sat(s.foot_length, config.tan_rotation_limit)),
                                    add_sat(base, mul_sat(s.foot_half_width, config.tan_rotation_limit))};
  for (int kind = 0; kind < kRaysPerLimb; ++kind) {
    out[kind] = Ray{origins[kind], down, lengths[kind], layer_mask, character, s.limb, kind, 0};
  }
}

}  // namespace mfp::core

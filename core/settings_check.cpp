#include "settings_check.h"

#include "input_limits.h"

namespace mfp::core {
namespace {

bool is_offset(vec3 v) {
  return in_range(v.x, -kMaxLength, kMaxLength) && in_range(v.y, -kMaxLength, kMaxLength) &&
         in_range(v.z, -kMaxLength, kMaxLength);
}

}  // namespace

SettingsCheck check_limb_settings(const LimbSettings &s) {
  if (s.forward == kZero3 || s.up == kZero3) return SettingsCheck::kInvalid;
  if (s.transition_curve != kCurveLinear && s.transition_curve != kCurveSmoothstep) return SettingsCheck::kInvalid;
  if (!is_length(s.disable_plant_distance) || !in_range(s.disable_plant_angle, 0, from_int(180)) ||
      !is_offset(s.ik_hint_offset) || !is_length(s.foot_offset_distance) || !in_range(s.foot_length, 1, kMaxLength) ||
      !in_range(s.foot_half_width, 1, kMaxLength) || !is_length(s.foot_height) ||
      !in_range(s.foot_rotation_limit, 0, from_int(89)) || !is_length(s.transition_time) ||
      !is_length(s.extra_ray_distance) || !is_length(s.foot_ground_threshold) ||
      !is_length(s.extra_ray_distance_min) || !is_length(s.extra_ray_distance_max) ||
      s.extra_ray_distance_min > s.extra_ray_distance_max || !in_range(s.leg_soften, 0, kOne) ||
      !in_range(s.foot_radius, 0, s.foot_height) || !is_length(s.height_smoothing_time) ||
      !is_length(s.rotation_smoothing_time) || !is_length(s.disable_plant_speed))
    return SettingsCheck::kOutOfRange;
  return SettingsCheck::kOk;
}

SettingsCheck check_pelvis_settings(const PelvisSettings &s) {
  if (!in_range(s.max_leg_length, 1, kMaxLength) || !in_range(s.min_leg_length, 0, s.max_leg_length) ||
      !is_length(s.adjust_speed) || !is_length(s.max_offset) || !is_length(s.damp_time) ||
      !in_range(s.align_speed, 0, kMaxAlignSpeed) || !in_range(s.align_limit, 0, kMaxAlignLimit))
    return SettingsCheck::kOutOfRange;
  return SettingsCheck::kOk;
}

}  // namespace mfp::core

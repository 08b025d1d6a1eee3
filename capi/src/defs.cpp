#include "defs.h"

#include <string.h>

#include "boundary.h"
#include "export.h"
#include "settings_check.h"
#include "struct_size.h"

namespace mfp::core {
namespace {

// round(x * 65536) of the defaults in docs/DESIGN.md, "Defaults".
constexpr fx kFixed0_05 = 3277;
constexpr fx kFixed0_1 = 6554;
constexpr fx kFixed0_2 = 13107;
constexpr fx kFixed0_22 = 14418;
constexpr fx kFixed0_3 = 19661;
constexpr fx kFixed0_5 = 32768;

}  // namespace

mfp_status to_status(SettingsCheck c) {
  return c == SettingsCheck::kOk ? MFP_OK : c == SettingsCheck::kInvalid ? MFP_ERR_INVALID_ARG : MFP_ERR_RANGE;
}

mfp_status check_limb_def(const mfp_limb_def *in, mfp_limb_def *full) {
  if (!in) return MFP_ERR_NULL;
  if (!is_struct_size<mfp_limb_def>(in->struct_size)) return MFP_ERR_STRUCT_SIZE;
  mfp_limb_def room;
  const mfp_limb_def *d = widened(in, &room, full_limb_defaults(in->limb));
  if (!is_limb_id(d->limb)) return MFP_ERR_INVALID_ARG;
  if (!is_flag(d->plant_foot) || !is_flag(d->auto_extra_ray_distance) || !is_flag(d->debug_rays) ||
      !is_flag(d->solve_leg) || !is_flag(d->sole_on_slope))
    return MFP_ERR_INVALID_ARG;
  const mfp_status s = to_status(check_limb_settings(to_core(*d)));
  if (s == MFP_OK) *full = *d;
  return s;
}

mfp_status check_pelvis_def(const mfp_pelvis_def *in, mfp_pelvis_def *full) {
  if (!in) return MFP_ERR_NULL;
  if (!is_struct_size<mfp_pelvis_def>(in->struct_size)) return MFP_ERR_STRUCT_SIZE;
  mfp_pelvis_def room;
  const mfp_pelvis_def *d = widened(in, &room, full_pelvis_defaults());
  if (!is_flag(d->adjust_vertically) || !is_flag(d->damp) || !is_flag(d->align_body)) return MFP_ERR_INVALID_ARG;
  const mfp_status s = to_status(check_pelvis_settings(to_core(*d)));
  if (s == MFP_OK) *full = *d;
  return s;
}

LimbSettings to_core(const mfp_limb_def &d) {
  return LimbSettings{d.limb,
                      d.plant_foot != 0,
                      d.disable_plant_distance,
                      d.disable_plant_angle,
                      to_core(d.forward),
                      to_core(d.up),
                      to_core(d.ik_hint_offset),
                      d.foot_offset_distance,
                      d.foot_length,
                      d.foot_half_width,
                      d.foot_height,
                      d.foot_rotation_limit,
                      d.transition_time,
                      d.extra_ray_distance,
                      d.auto_extra_ray_distance != 0,
                      d.foot_ground_threshold,
                      d.extra_ray_distance_min,
                      d.extra_ray_distance_max,
                      d.debug_rays != 0,
                      d.solve_leg != 0,
                      d.leg_soften,
                      d.foot_radius,
                      d.height_smoothing_time,
                      d.rotation_smoothing_time,
                      d.sole_on_slope != 0,
                      d.disable_plant_speed,
                      d.transition_curve};
}

mfp_limb_def to_c(const LimbSettings &s) {
  mfp_limb_def d;
  memset(&d, 0, sizeof d);
  d.struct_size = sizeof(mfp_limb_def);
  d.limb = s.limb;
  d.plant_foot = s.plant_foot;
  d.disable_plant_distance = s.disable_plant_distance;
  d.disable_plant_angle = s.disable_plant_angle;
  d.forward = to_c(s.forward);
  d.up = to_c(s.up);
  d.ik_hint_offset = to_c(s.ik_hint_offset);
  d.foot_offset_distance = s.foot_offset_distance;
  d.foot_length = s.foot_length;
  d.foot_half_width = s.foot_half_width;
  d.foot_height = s.foot_height;
  d.foot_rotation_limit = s.foot_rotation_limit;
  d.transition_time = s.transition_time;
  d.extra_ray_distance = s.extra_ray_distance;
  d.auto_extra_ray_distance = s.auto_extra_ray_distance;
  d.foot_ground_threshold = s.foot_ground_threshold;
  d.extra_ray_distance_min = s.extra_ray_distance_min;
  d.extra_ray_distance_max = s.extra_ray_distance_max;
  d.debug_rays = s.debug_rays;
  d.solve_leg = s.solve_leg;
  d.leg_soften = s.leg_soften;
  d.foot_radius = s.foot_radius;
  d.height_smoothing_time = s.height_smoothing_time;
  d.rotation_smoothing_time = s.rotation_smoothing_time;
  d.sole_on_slope = s.sole_on_slope;
  d.disable_plant_speed = s.disable_plant_speed;
  d.transition_curve = s.transition_curve;
  return d;
}

PelvisSettings to_core(const mfp_pelvis_def &d) {
  return PelvisSettings{d.adjust_vertically != 0, d.damp != 0, d.max_leg_length, d.min_leg_length,
                        d.adjust_speed,           d.max_offset, d.damp_time,      d.align_body != 0,
                        d.align_speed,            d.align_limit};
}

mfp_pelvis_def to_c(const PelvisSettings &s) {
  mfp_pelvis_def d;
  memset(&d, 0, sizeof d);
  d.struct_size = sizeof(mfp_pelvis_def);
  d.adjust_vertically = s.adjust_vertically;
  d.damp = s.damp;
  d.max_leg_length = s.max_leg_length;
  d.min_leg_length = s.min_leg_length;
  d.adjust_speed = s.adjust_speed;
  d.max_offset = s.max_offset;
  d.damp_time = s.damp_time;
  d.align_body = s.align_body;
  d.align_speed = s.align_speed;
  d.align_limit = s.align_limit;
  return d;
}

mfp_limb_def full_limb_defaults(int32_t limb) {
  mfp_limb_def d;
  memset(&d, 0, sizeof d);
  d.struct_size = sizeof d;
  d.limb = limb;
  d.plant_foot = 1;
  d.disable_plant_distance = kFixed0_3;
  d.disable_plant_angle = from_int(60);
  d.forward = {0, 0, kOne};
  d.up = {0, kOne, 0};
  d.foot_offset_distance = kFixed0_5;
  d.foot_length = kFixed0_22;
  d.foot_half_width = kFixed0_05;
  d.foot_height = kFixed0_1;
  d.foot_rotation_limit = from_int(45);
  d.transition_time = kFixed0_2;
  d.foot_ground_threshold = kFixed0_1;
  d.extra_ray_distance_max = from_int(2);
  return d;
}

mfp_pelvis_def full_pelvis_defaults() {
  mfp_pelvis_def d;
  memset(&d, 0, sizeof d);
  d.struct_size = sizeof d;
  d.max_leg_length = kOne;
  d.min_leg_length = kFixed0_2;
  d.adjust_speed = kOne;
  d.damp_time = kDefaultDampTime;
  d.align_speed = kDefaultAlignSpeed;
  d.align_limit = kDefaultAlignLimit;
  return d;
}

}  // namespace mfp::core

using namespace mfp::core;

MFP_EXPORT void mfp_limb_def_default(mfp_limb_def *def, int32_t limb) {
  if (def) write_defaults(full_limb_defaults(limb), def);
}

MFP_EXPORT void mfp_pelvis_def_default(mfp_pelvis_def *def) {
  if (def) write_defaults(full_pelvis_defaults(), def);
}

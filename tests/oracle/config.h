// A limb's and the pelvis's definitions as the oracle holds them: the C
// definition's values as T, plus what is derived once when a definition is
// set (unit vectors, tan and cos of the limits), as core/limb_config.h does.
#pragma once

#include <cmath>

#include "convert.h"
#include "math.h"

namespace oracle {

/// One limb's definition (mfp_limb_def), converted, with its derived values.
template <class T>
struct LimbConfig {
  int32_t limb;                ///< MFP_LIMB_*
  bool plant_foot;             ///< plant at touch-down
  T disable_plant_distance;    ///< release distance in the plane normal to up
  Vec3<T> forward;             ///< unit reference forward f
  Vec3<T> up;                  ///< unit up U
  Vec3<T> ik_hint_offset;      ///< root frame
  T foot_offset_distance;      ///< rays start this far above the FK foot
  T foot_length;               ///< ankle to toe ray
  T foot_half_width;           ///< ankle to side ray
  T foot_height;               ///< ankle above the contact
  T transition_time;           ///< IK <-> FK fade, s
  T extra_ray_distance;        ///< fixed extra ray length
  bool auto_extra_ray_distance;///< choose min/max by the foot's height
  T foot_ground_threshold;     ///< foot within this of the root along up -> max
  T extra_ray_distance_min;    ///< auto: foot away from the root
  T extra_ray_distance_max;    ///< auto: foot near the root
  bool solve_leg;              ///< solve the leg in the step
  T leg_soften;                ///< the solve's soften, 0..1
  T tan_rotation_limit;        ///< tan of foot_rotation_limit
  T cos_release_angle;         ///< cos of disable_plant_angle
  // 2.0 (docs/DESIGN.md: "Rays", "Soles on slopes", "Smoothing", "Planting", "IK/FK transitions").
  T foot_radius;               ///< 0: rays; > 0: spheres of this radius
  T height_smoothing_time;     ///< s, 0: off
  T rotation_smoothing_time;   ///< s, 0: off
  bool sole_on_slope;          ///< raise the ankle until the sole's lowest corner rests on the plane
  T disable_plant_speed;       ///< m/s, 0: off
  bool smoothstep_fades;       ///< transition_curve 1: the blends use 3w^2 - 2w^3
};

/// The LimbConfig of a validated C definition.
template <class T>
LimbConfig<T> make_limb_config(const mfp_limb_def &d) {
  LimbConfig<T> c;
  c.limb = d.limb;
  c.plant_foot = d.plant_foot != 0;
  c.disable_plant_distance = to_scalar<T>(d.disable_plant_distance);
  c.forward = Vec3<T>(0, 0, 1);
  c.up = Vec3<T>(0, 1, 0);
  normalize_to(to_vec<T>(d.forward), &c.forward);
  normalize_to(to_vec<T>(d.up), &c.up);
  c.ik_hint_offset = to_vec<T>(d.ik_hint_offset);
  c.foot_offset_distance = to_scalar<T>(d.foot_offset_distance);
  c.foot_length = to_scalar<T>(d.foot_length);
  c.foot_half_width = to_scalar<T>(d.foot_half_width);
  c.foot_height = to_scalar<T>(d.foot_height);
  c.transition_time = to_scalar<T>(d.transition_time);
  c.extra_ray_distance = to_scalar<T>(d.extra_ray_distance);
  c.auto_extra_ray_distance = d.auto_extra_ray_distance != 0;
  c.foot_ground_threshold = to_scalar<T>(d.foot_ground_threshold);
  c.extra_ray_distance_min = to_scalar<T>(d.extra_ray_distance_min);
  c.extra_ray_distance_max = to_scalar<T>(d.extra_ray_distance_max);
  c.solve_leg = d.solve_leg != 0;
  c.leg_soften = to_scalar<T>(d.leg_soften);
  c.tan_rotation_limit = std::tan(radians(to_scalar<T>(d.foot_rotation_limit)));
  c.cos_release_angle = std::cos(radians(to_scalar<T>(d.disable_plant_angle)));
  c.foot_radius = to_scalar<T>(d.foot_radius);
  c.height_smoothing_time = to_scalar<T>(d.height_smoothing_time);
  c.rotation_smoothing_time = to_scalar<T>(d.rotation_smoothing_time);
  c.sole_on_slope = d.sole_on_slope != 0;
  c.disable_plant_speed = to_scalar<T>(d.disable_plant_speed);
  c.smoothstep_fades = d.transition_curve == 1;
  return c;
}

/// The pelvis definition (mfp_pelvis_def), converted.
template <class T>
struct PelvisConfig {
  bool adjust_vertically;  ///< pelvis adjustment on
  bool damp;               ///< ease in near the target
  T max_leg_length;        ///< hip to ankle at full stretch
  T min_leg_length;        ///< shortest leg allowed
  T adjust_speed;          ///< m/s
  // 2.0 (mfp.h's mfp_pelvis_def, "Body alignment").
  T max_offset;            ///< m, the longest pelvis target and offset; 0: no cap
  T damp_time;             ///< s, damp's ease time; 0: no ease
  bool align_body;         ///< turn the body to the ground under the limbs
  T align_speed;           ///< degrees per second
  T align_limit;           ///< degrees from the identity
};

/// The PelvisConfig of a validated C definition (NULL: the defaults).
template <class T>
PelvisConfig<T> make_pelvis_config(const mfp_pelvis_def *def) {
  mfp_pelvis_def d;
  mfp_pelvis_def_default(&d);
  if (def) d = *def;
  return PelvisConfig<T>{d.adjust_vertically != 0,     d.damp != 0,
                         to_scalar<T>(d.max_leg_length), to_scalar<T>(d.min_leg_length),
                         to_scalar<T>(d.adjust_speed),   to_scalar<T>(d.max_offset),
                         to_scalar<T>(d.damp_time),      d.align_body != 0,
                         to_scalar<T>(d.align_speed),    to_scalar<T>(d.align_limit)};
}

}  // namespace oracle

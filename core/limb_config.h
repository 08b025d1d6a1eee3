// A limb's definition as the core holds it: the values the user gave (so
// they read back unchanged) plus what is derived from them once, when the
// definition is set, rather than per step.
#pragma once

#include "math/vec3.h"

namespace mfp::core {

constexpr int kLimbCount = 4;

struct LimbSettings {
  int32_t limb;
  bool plant_foot;
  fx disable_plant_distance;
  fx disable_plant_angle;  // degrees
  vec3 forward;            // as given, non-zero
  vec3 up;                 // as given, non-zero
  vec3 ik_hint_offset;     // root frame
  fx foot_offset_distance;
  fx foot_length;
  fx foot_half_width;
  fx foot_height;
  fx foot_rotation_limit;  // degrees, 0..89
  fx transition_time;
  fx extra_ray_distance;
  bool auto_extra_ray_distance;
  fx foot_ground_threshold;
  fx extra_ray_distance_min;
  fx extra_ray_distance_max;
  bool debug_rays;
  bool solve_leg;
  fx leg_soften;
  // 2.0: every one off (0) by default, which places the limb exactly as in 1.x.
  fx foot_radius;
  fx height_smoothing_time;
  fx rotation_smoothing_time;
  bool sole_on_slope;
  fx disable_plant_speed;  // m/s
  int32_t transition_curve;  // TransitionCurve
};

enum TransitionCurve : int32_t { kCurveLinear = 0, kCurveSmoothstep = 1 };

struct LimbConfig {
  LimbSettings settings;
  vec3 forward;            // unit
  vec3 up;                 // unit: U in docs/DESIGN.md, "Names"
  fx tan_rotation_limit;   // tan(theta)
  fx cos_release_angle;    // cos(disable_plant_angle)
};

// Settings must already be validated (non-zero vectors, limits in range).
LimbConfig make_limb_config(const LimbSettings &settings);

}  // namespace mfp::core

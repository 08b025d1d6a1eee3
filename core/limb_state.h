// What a limb carries from one step to the next.
#pragma once

#include "quat.h"

namespace mfp {

struct LimbState {
  bool active;
  fx ik_weight;           // 0 FK .. 1 placed
  // Plant blend weight and the ramp that enable/disable_plant started.
  fx plant_blend_weight;
  fx plant_blend_target;
  fx plant_blend_speed;   // per second; 0: no ramp
  // The last placement, held while the weight fades out.
  bool has_target;
  vec3 target_position;
  quat target_rotation;
  vec3 target_toe_point;
  vec3 contact_point;
  vec3 contact_normal;
};

// A new limb: active, in FK, plant blend weight 1 if it plants, else 0.
LimbState initial_limb_state(bool plant_foot);

}  // namespace mfp

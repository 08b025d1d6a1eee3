// What a limb carries from one step to the next.
#pragma once

#include "foot_target.h"

namespace mfp::core {

// docs/DESIGN.md, "Planting". A plant starts at touch-down and ends at release or lift-off;
// see plant.h for the exact rules.
struct PlantState {
  bool planted;
  bool awaiting_liftoff;  // released on the ground: no new plant until it lifts
  fx plantedness;         // 1 while planted; fades to 0 over transition_time after
  vec3 point;             // the placed ankle at touch-down; only its part normal to U is used
  vec3 forward;           // the heading at touch-down (unit, normal to U then)
  FootTarget held;        // the last planted target, blended out after release
  // What carry_plant's moves have rounded away so far, per axis in 2^-32 m (|each| <= 2^15), so
  // that a plant on moving ground follows the exact sum of velocity * dt, not one rounding per step.
  vec3 carry_remainder;
};

struct LimbState {
  bool active;
  fx ik_weight;  // 0 FK .. 1 placed
  // Plant blend weight and the ramp that enable/disable_plant started.
  fx plant_blend_weight;
  fx plant_blend_target;
  fx plant_blend_speed;  // per second; 0: no ramp
  // The last target (unplanted and planted blended), held while the IK
  // weight fades out.
  bool has_target;
  FootTarget target;
  vec3 contact_point;
  vec3 contact_normal;
  PlantState plant;
  // The FK ankle of the last step, for the plant's speed release (disable_plant_speed).
  bool has_last_fk_foot;
  vec3 last_fk_foot;
};

// A new limb: active, in FK, unplanted, plant blend weight 1 if it plants,
// else 0.
LimbState initial_limb_state(bool plant_foot);

}  // namespace mfp::core

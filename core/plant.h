// docs/DESIGN.md, "Planting": foot planting. A planted limb stays where it touched down,
// with the yaw it had, while the animation slides on; it still follows the
// ground height under the plant, because its rays are cast from there too.
//
// The rules, applied once per step after the rays come back:
// - Touch-down: the limb is active, plant_foot is on, its FK foot ray hits,
//   and it is neither planted nor waiting for lift-off. The plant records the
//   placed ankle (its part normal to U) and the heading.
// - Release, then wait for lift-off: the FK foot is farther than
//   disable_plant_distance from the plant in the plane normal to U, or its
//   heading is more than disable_plant_angle from the plant's, or the foot ray
//   cast from the plant misses, or plant_foot was turned off.
// - Lift-off: the FK foot ray misses, or the limb is inactive. It ends a plant
//   and the wait; the next hit is a touch-down.
// - plantedness is 1 while planted and fades to 0 over transition_time after a
//   plant ends; the output blends unplanted -> planted by
//   plant_blend_weight * plantedness.
#pragma once

#include "heading.h"
#include "limb_config.h"
#include "limb_state.h"

namespace mfp::core {

// The heading frame of the plant under the limb's current up vector (which
// may have changed since touch-down).
HeadingFrame plant_frame(const PlantState &plant, vec3 up);

// The plant moved along U to the FK foot's height: where its rays start
// from, like the FK foot's.
vec3 plant_ray_base(const PlantState &plant, vec3 up, vec3 fk_foot);

// The speed rule (disable_plant_speed): whether the FK ankle moved faster than it in the plane
// normal to U since the last step. False when it is off, and on a limb's first step (no last FK
// ankle: a new character, or a state saved before its first step).
bool too_fast_to_plant(const LimbConfig &config, const LimbState &state, vec3 fk_foot, fx dt);

// Release and lift-off, first thing once the hits are in. grounded: the FK foot ray hit;
// plant_foot_hit: the foot ray cast from the plant hit; planted: plant_frame(*plant, U);
// too_fast: too_fast_to_plant. A plant too fast ends too, without a release (no wait for
// lift-off): the foot plants again once it is slower, as it would at touch-down.
void end_plant_if_due(const LimbConfig &config, const HeadingFrame &fk_frame, const HeadingFrame &planted,
                      vec3 fk_foot, bool too_fast, bool grounded, bool plant_foot_hit, PlantState *plant);

// Touch-down, for a limb that is not planted (nor too fast): the plant is this step's unplanted
// placement.
void touch_down_if_due(const LimbConfig &config, bool active, bool grounded, const HeadingFrame &fk_frame,
                       bool too_fast, const FootTarget &placed, PlantState *plant);

// A plant on moving ground moves with it: by the surface velocity under it times dt. The
// products' sub-ulp parts are kept (carry_remainder), so over any number of steps the plant is
// within an ulp of the exact sum; it stays within the coordinate range.
void carry_plant(vec3 surface_velocity, fx dt, PlantState *plant);

// plantedness: 1 while planted, else toward 0 by step (the IK transition's step).
void fade_plantedness(fx step, PlantState *plant);

}  // namespace mfp::core

// DESIGN §3.8: foot planting. A planted limb stays where it touched down,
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

#include "foot_rays.h"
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

// Whether a plant ends this step by distance or angle (the first two release
// rules; the callers check the others). planted is plant_frame(plant, U).
bool plant_slipped(const LimbConfig &config, const PlantState &plant, const HeadingFrame &fk_frame,
                   const HeadingFrame &planted, vec3 fk_foot);

}  // namespace mfp::core

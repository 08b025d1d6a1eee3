// The leg solve inside a step (docs/DESIGN.md, "Leg solve"; limb setting solve_leg):
// the two-bone IK of the FK leg onto the step's final ankle.
#pragma once

#include "frame.h"
#include "limb_config.h"

namespace mfp::core {

// How the body carries a leg before it is bent: turned by body about pivot (the root), then
// moved by offset (the pelvis offset, for feet).
struct LegCarry {
  quat body;
  vec3 pivot;
  vec3 offset;
};

// Fills o's thigh_rotation, calf_rotation, knee_solved and kFlagReached from
// its final ik_position and hint_position. The FK leg (hip, knee, ankle) is
// first carried as carry says. The knee bends toward lerp(carried FK knee,
// hint_position, ik_weight), so in FK the leg keeps its own plane; the rotations
// are deltas from the FK bones (carry.body included). With the weight zero and
// no carry the solve is skipped and the output is exactly the FK leg (identity
// rotations, reached).
void solve_leg(const LimbConfig &config, const LimbPose &pose, const LegCarry &carry, LimbOutput *o);

}  // namespace mfp::core

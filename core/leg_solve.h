// The leg solve inside a step (docs/DESIGN.md, "Leg solve"; limb setting solve_leg):
// the two-bone IK of the FK leg onto the step's final ankle.
#pragma once

#include "frame.h"
#include "limb_config.h"

namespace mfp::core {

// Fills o's thigh_rotation, calf_rotation, knee_solved and kFlagReached from
// its final ik_position and hint_position. The FK leg (hip, knee, ankle) is
// first moved by hip_offset (the pelvis offset, for feet), as the pelvis
// carries it. The knee bends toward lerp(moved FK knee, hint_position,
// ik_weight), so in FK the leg keeps its own plane; with the weight and the
// offset both zero the solve is skipped and the output is exactly the FK leg
// (identity rotations, reached).
void solve_leg(const LimbConfig &config, const LimbPose &pose, vec3 hip_offset, LimbOutput *o);

}  // namespace mfp::core

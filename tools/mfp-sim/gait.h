// The procedural FK animation of each gait (walk, run, idle, turn in place,
// quadruped walk, climb), in integer arithmetic. The animation knows nothing
// of the terrain beyond the surface under the root along up (the ground
// under a walker, the wall under a climber), as a character controller would
// give it: followed at up to 0.6 m/s along up, so that a stair is climbed
// over a few frames, not in one, and a climber keeps to a wall that leans.
#pragma once

#include "mfp.h"
#include "scenario.h"

namespace sim {

// What a gait carries between frames.
struct GaitState {
  mfp_fixed root_offset = 0;  // m: the root along up from the gait's line (gait.cpp)
  bool started = false;
};

// The character's FK pose at frame (time frame * dt) into in (root and the
// limbs the character has). ground gives the surface under the root.
void pose(const CharacterSpec &c, mfp_ground *ground, int32_t frame, mfp_fixed dt, GaitState *state,
          mfp_frame_input *in);

}  // namespace sim

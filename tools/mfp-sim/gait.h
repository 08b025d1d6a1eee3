// A deterministic procedural biped walk, in integer arithmetic so the demo's
// output hash is the same on every machine. The animation knows nothing of
// the terrain: its feet move relative to a root that follows the ground
// under it, as a character controller would place it.
#pragma once

#include "mfp.h"

namespace sim {

struct GaitParams {
  mfp_fixed speed;       // m/s along +z
  mfp_fixed period;      // s per full cycle (two steps)
  mfp_fixed foot_height; // ankle above the sole
  mfp_fixed lift;        // swing apex above the stance height
  mfp_fixed hip_width;   // half the distance between the feet
};

GaitParams default_gait();

// The FK pose of both feet at time t (s) for a root at `root`.
void biped_pose(const GaitParams &g, mfp_fixed t, mfp_vec3 root, mfp_frame_input *in);

}  // namespace sim

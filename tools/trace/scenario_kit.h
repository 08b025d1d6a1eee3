// The parts the golden scenarios share (scenarios.cpp, scenarios_feet.cpp, scenarios_body.cpp):
// fixed-point literals, boxes and quadrilaterals, characters with the suite's limb settings, and a
// procedural walk. The recorder computes
// these in floating point; a trace stores what they produced, so it is the reference.
#pragma once

#include <functional>
#include <vector>

#include "mfp.h"
#include "scenarios.h"

namespace trace {

// Metres (or any fixed quantity) to Q16.16, and a vector of them.
mfp_fixed f(double v);
mfp_vec3 v3(double x, double y, double z);
// A rotation of degrees about the axis (ax, ay, az), unit length; by default about +y (a yaw).
mfp_quat yaw(double degrees, double ax = 0, double ay = 1, double az = 0);
const mfp_quat kIdentity = {0, 0, 0, MFP_FIXED_ONE};

// Adds the axis-aligned box x0..x1, y0..y1, z0..z1 to the ground, on layer.
void box(mfp_ground *g, double x0, double x1, double y0, double y1, double z0, double z1, int layer = 0);
// Adds the quadrilateral a, b, c, d (in order around it) as the triangles abc and acd, on layer 0;
// false when the ground refuses them.
bool quad(mfp_ground *g, mfp_vec3 a, mfp_vec3 b, mfp_vec3 c, mfp_vec3 d);

// The height of layer 0 at (x, z) straight down from y = 10, or fallback where there is none.
double ground_height(mfp_ground *g, double x, double z, double fallback);

// A limb's definition as the suite uses it: the defaults with the automatic extra ray distance.
mfp_limb_def limb_def(int limb);
// A character of limbs limbs (ids 0..limbs-1), each tuned by tune when given.
CharacterSetup character(int limbs, void (*tune)(mfp_limb_def *) = nullptr);
// A frame input with dt 1/60 s, the root at the origin unrotated and every pose zero.
mfp_frame_input empty_input();

// A procedural walk along +z (the animation knows nothing of the terrain
// beyond the root's height). slide: how much of a stride the stance foot
// skates forward; yaw_amp: heading wobble in degrees.
struct Gait {
  int limbs = 2;
  double speed = 0.8, period = 1.0, lift = 0.12, slide = 0, yaw_amp = 0, hip = 0.9, x = 0, z0 = -1, phase = 0;
};

// One frame of a gait at time t over a ground: the root follows the ground's height under it
// (root_y keeps the last one where there is none), and the limbs' poses follow the gait.
void walk(const Gait &g, mfp_ground *ground, double t, double *root_y, mfp_frame_input *in);

// Characters walking gaits over a ground, one gait each, as a scenario's inputs.
std::function<void(int, std::vector<mfp_frame_input> *)> walking(std::vector<Gait> gaits, mfp_ground *ground);

}  // namespace trace

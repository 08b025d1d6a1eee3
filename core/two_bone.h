// docs/DESIGN.md, "Leg solve": closed-form two-bone IK (hip -> knee -> ankle) by the
// law of cosines, with no trigonometry: a square root for the knee's offset
// from the hip-target line, and each bone's delta as one base rotation (the old
// thigh's frame onto the hip-target line's) followed by a half-angle turn about
// the new bend normal.
#pragma once

#include "math/quat.h"

namespace mfp::core {

struct TwoBoneInput {
  vec3 hip, knee, ankle;  // the chain as it is
  vec3 target;            // where the ankle should go
  vec3 hint;              // the knee bends toward it
  fx soften;              // 0 (off) .. 1
};

struct TwoBoneOutput {
  quat upper_rotation;  // world delta: new thigh world rotation = upper * old
  quat lower_rotation;  // world delta: new calf world rotation = lower * old
  vec3 knee, ankle;     // solved positions
  bool reached;         // the ankle is within kReachTolerance of the target
};

// How close the solved ankle must be to the target to count as reached.
constexpr fx kReachTolerance = kOne / 1024;  // about 1 mm

// The soft zone (soften = 1) is the last tenth of the leg's full reach.
constexpr fx kSoftZone = kOne / 10;

// False when a bone has zero length. Otherwise:
// - bone lengths are kept; the knee lies in the plane of hip, target and
//   hint, on the hint's side of the hip-target line (near that line, on the
//   current knee's side, blending continuously);
// - a target beyond reach gets the leg straight toward it; one closer than
//   |thigh - calf| the leg folded toward it;
// - with soften > 0 the reach used approaches full extension smoothly
//   (d' = L - s^2 / (s + d - (L - s)) past L - s, s = soften * L / 10), so the
//   knee never pops straight;
// - the rotations keep the knee's hinge: each maps its bone's old direction
//   and old bend normal onto the new ones.
bool solve_two_bone(const TwoBoneInput &in, TwoBoneOutput *out);

}  // namespace mfp::core

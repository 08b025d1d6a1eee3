// docs/DESIGN.md, "Pelvis": the pelvis offset that keeps the legs between their minimum
// and maximum lengths, and its approach over time.
#pragma once

#include "pelvis_config.h"
#include "math/vec3.h"

namespace mfp::core {

// One foot the pelvis considers: its hip, where its ankle goes, its up.
struct PelvisLeg {
  vec3 hip;     // H, FK
  vec3 target;  // the placed ankle
  vec3 up;      // the limb's own U
};

// The offset to add to the hips (along some leg's up):
// - lowering: the exact s with |H - s U - target| = max_leg_length for the
//   leg that needs it most, along that leg's U, when any leg is overstretched;
// - capped so that no other leg gets shorter than min_leg_length;
// - raising instead, by the exact amount, when any leg is already shorter
//   than min_leg_length (the shortest wins).
// Zero with no legs.
vec3 pelvis_target(const PelvisSettings &settings, const PelvisLeg *legs, int count);

// The applied offset moved toward target by at most adjust_speed * dt; with
// damp, by at most the remaining distance * dt / damp_time as well, so it
// eases in and never overshoots (damp_time 0: no ease).
vec3 pelvis_approach(const PelvisSettings &settings, vec3 current, vec3 target, fx dt);

// offset shortened to length max_offset when longer; max_offset 0: no cap.
vec3 cap_offset(vec3 offset, fx max_offset);

}  // namespace mfp::core

// docs/DESIGN.md, "IK/FK transitions": the IK weight moves linearly toward its target at
// 1 / transition_time per second; transition_curve 1 eases the weight the blend uses.
#pragma once

#include "limb_config.h"

namespace mfp::core {

// The weight change of one step of dt seconds; a transition time of 0 (or
// shorter than dt) is instant.
inline fx transition_step(fx dt, fx transition_time) {
  if (transition_time <= dt) return kOne;
  return fraction(dt, transition_time);
}

// The weight the blend uses for the linear weight w (0..1): w itself, or with the smoothstep
// curve 3w^2 - 2w^3, which starts and ends with zero slope (0 and 1 map to themselves exactly).
inline fx eased_weight(fx w, int32_t curve) {
  if (curve != kCurveSmoothstep) return w;
  return mul(mul(w, w), 3 * kOne - 2 * w);
}

}  // namespace mfp::core

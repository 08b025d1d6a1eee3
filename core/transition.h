// docs/DESIGN.md, "IK/FK transitions": the IK weight moves linearly toward its target at
// 1 / transition_time per second.
#pragma once

#include "math/fixed.h"

namespace mfp::core {

// The weight change of one step of dt seconds; a transition time of 0 (or
// shorter than dt) is instant.
inline fx transition_step(fx dt, fx transition_time) {
  if (transition_time <= dt) return kOne;
  return fraction(dt, transition_time);
}

}  // namespace mfp::core

// docs/DESIGN.md, "IK/FK transitions": the fraction of the way a fade or an ease covers in a
// step, and the weight the blends use (transition_curve) (core/transition.h).
#pragma once

#include "config.h"

namespace oracle {

/// The part of a fade over `time` seconds covered in dt: dt / time, 1 (instant) once time <= dt.
template <class T>
T step_fraction(T dt, T time) {
  return time <= dt ? T(1) : dt / time;
}

/// The weight the blends use for the linear weight w: w, or with transition_curve 1 the
/// smoothstep 3w^2 - 2w^3 (zero slope at 0 and 1, which it keeps exactly).
template <class T>
T eased_weight(const LimbConfig<T> &c, T w) {
  return c.smoothstep_fades ? w * w * (T(3) - T(2) * w) : w;
}

}  // namespace oracle

// docs/DESIGN.md, "Smoothing" (height_smoothing_time, rotation_smoothing_time): the target eased
// from the last one toward this step's placement (core/smoothing.cpp).
#pragma once

#include "foot_placement.h"
#include "transition.h"

namespace oracle {

/// This step's placement eased from the last target: the last one's offset along U from the
/// placement closes by min(1, dt / height_smoothing_time) (the toe point moves with the ankle;
/// across the ground the foot goes where it is placed), and the rotation is the nlerp from the
/// last by min(1, dt / rotation_smoothing_time). A time of 0 leaves that part as placed.
template <class T>
FootTarget<T> smoothed_target(const LimbConfig<T> &c, const FootTarget<T> &last, const FootTarget<T> &placed, T dt) {
  FootTarget<T> t = placed;
  if (c.height_smoothing_time > T(0)) {
    const T offset = glm::dot(last.position - placed.position, c.up);
    const Vec3<T> remaining = c.up * (offset * (T(1) - step_fraction(dt, c.height_smoothing_time)));
    t.position = placed.position + remaining;
    t.toe_point = placed.toe_point + remaining;
  }
  if (c.rotation_smoothing_time > T(0))
    t.rotation = nlerp(last.rotation, placed.rotation, step_fraction(dt, c.rotation_smoothing_time));
  return t;
}

/// Whether this step's target is eased: smoothing is on and the limb was placed the step before
/// (a target, and a linear IK weight above 0), so a foot landing from full FK starts where placed.
template <class T>
bool target_eases(const LimbConfig<T> &c, bool had_target, T last_ik_weight) {
  return had_target && last_ik_weight > T(0) &&
         (c.height_smoothing_time > T(0) || c.rotation_smoothing_time > T(0));
}

}  // namespace oracle

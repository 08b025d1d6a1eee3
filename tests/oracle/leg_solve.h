// The leg solve inside a step (core/leg_solve.cpp; mfp.h's "The leg solve in
// a step"): the two-bone IK of the FK leg, carried by the pelvis, onto the
// step's final ankle.
#pragma once

#include "two_bone.h"
#include "types.h"

namespace oracle {

/// Fills o's thigh_rotation, calf_rotation, knee_solved and kFlagReached.
/// With the weight and the offset both zero the leg is exactly the FK leg.
template <class T>
void solve_leg(T soften, const LimbPose<T> &pose, const Vec3<T> &hip_offset, LimbOutput<T> *o) {
  o->thigh_rotation = o->calf_rotation = Quat<T>(1, 0, 0, 0);
  o->knee_solved = pose.knee;
  if (o->ik_weight == T(0) && hip_offset == Vec3<T>(0)) {
    o->flags |= kFlagReached;
    return;
  }
  const Vec3<T> knee = pose.knee + hip_offset;
  const TwoBoneInput<T> in = {pose.hip + hip_offset, knee, pose.foot + hip_offset, o->ik_position,
                              lerp(knee, o->hint_position, o->ik_weight), soften * o->ik_weight};
  TwoBoneOutput<T> solved;
  if (!solve_two_bone(in, &solved)) return;  // a bone of zero length
  o->thigh_rotation = solved.upper_rotation;
  o->calf_rotation = solved.lower_rotation;
  o->knee_solved = solved.knee;
  if (solved.reached) o->flags |= kFlagReached;
}

}  // namespace oracle

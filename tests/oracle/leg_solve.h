// docs/DESIGN.md, "Leg solve": the leg solve inside a step (core/leg_solve.cpp;
// mfp.h's "The leg solve in a step"), the two-bone IK of the FK leg, carried by
// the body (turned by the body rotation about the root, then moved by the
// pelvis), onto the step's final ankle.
#pragma once

#include "body_alignment.h"
#include "two_bone.h"
#include "types.h"

namespace oracle {

/// How the body carries a leg: turned by rotation about pivot, then moved by offset.
template <class T>
struct LegCarry {
  Quat<T> rotation;  ///< the body rotation
  Vec3<T> pivot;     ///< the root position
  Vec3<T> offset;    ///< the pelvis offset (feet), zero for hands
  /// p as the body carries it.
  Vec3<T> operator()(const Vec3<T> &p) const { return turn_about(rotation, pivot, p) + offset; }
};

/// Fills o's thigh_rotation, calf_rotation, knee_solved and kFlagReached. With
/// the weight and the offset both zero and the body unturned the leg is
/// exactly the FK leg. The rotations are deltas from the FK bones: the solve's
/// (from the carried bones) times the body rotation.
template <class T>
void solve_leg(T soften, const LimbPose<T> &pose, const LegCarry<T> &carry, LimbOutput<T> *o) {
  o->thigh_rotation = o->calf_rotation = carry.rotation;
  o->knee_solved = turn_about(carry.rotation, carry.pivot, pose.knee);
  if (o->ik_weight == T(0) && carry.offset == Vec3<T>(0) && carry.rotation == identity_rotation<T>()) {
    o->flags |= kFlagReached;
    return;
  }
  const Vec3<T> knee = carry(pose.knee);
  const TwoBoneInput<T> in = {carry(pose.hip),    knee, carry(pose.foot), o->ik_position,
                              lerp(knee, o->hint_position, o->ik_weight), soften * o->ik_weight};
  TwoBoneOutput<T> solved;
  if (!solve_two_bone(in, &solved)) return;  // a bone of zero length
  o->thigh_rotation = mul(solved.upper_rotation, carry.rotation);
  o->calf_rotation = mul(solved.lower_rotation, carry.rotation);
  o->knee_solved = solved.knee;
  if (solved.reached) o->flags |= kFlagReached;
}

}  // namespace oracle

#include "leg_solve.h"

#include "two_bone.h"

namespace mfp::core {

void solve_leg(const LimbConfig &config, const LimbPose &pose, vec3 hip_offset, LimbOutput *o) {
  o->thigh_rotation = kIdentity;
  o->calf_rotation = kIdentity;
  o->knee_solved = pose.knee;
  if (o->ik_weight == 0 && hip_offset == kZero3) {
    o->flags |= kFlagReached;
    return;
  }
  // The pelvis carries the whole FK leg with it; only then is it bent. The soften fades with the
  // IK weight: a softened solve of a nearly straight FK leg is shorter than the FK leg, so at full
  // soften the leg would pop back to FK when the weight reaches 0 and the solve is skipped.
  const vec3 knee = add(pose.knee, hip_offset);
  const TwoBoneInput in = {add(pose.hip, hip_offset), knee, add(pose.foot, hip_offset), o->ik_position,
                           lerp(knee, o->hint_position, o->ik_weight), mul(config.settings.leg_soften, o->ik_weight)};
  TwoBoneOutput solved;
  if (!solve_two_bone(in, &solved)) return;  // a bone of zero length: nothing to bend
  o->thigh_rotation = solved.upper_rotation;
  o->calf_rotation = solved.lower_rotation;
  o->knee_solved = solved.knee;
  if (solved.reached) o->flags |= kFlagReached;
}

}  // namespace mfp::core

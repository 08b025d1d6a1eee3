#include "leg_solve.h"

#include "body_align.h"
#include "two_bone.h"

namespace mfp::core {

namespace {

vec3 carried(const LegCarry &carry, vec3 p) { return add(turn_about(carry.body, carry.pivot, p), carry.offset); }

// delta * body, exactly delta while the body is not turned.
quat with_body(quat delta, quat body) { return body == kIdentity ? delta : mul(delta, body); }

}  // namespace

void solve_leg(const LimbConfig &config, const LimbPose &pose, const LegCarry &carry, LimbOutput *o) {
  o->thigh_rotation = carry.body;
  o->calf_rotation = carry.body;
  o->knee_solved = pose.knee;
  if (o->ik_weight == 0 && carry.offset == kZero3 && carry.body == kIdentity) {
    o->flags |= kFlagReached;
    return;
  }
  // The body carries the whole FK leg with it; only then is it bent. The soften fades with the
  // IK weight: a softened solve of a nearly straight FK leg is shorter than the FK leg, so at full
  // soften the leg would pop back to FK when the weight reaches 0 and the solve is skipped.
  const vec3 knee = carried(carry, pose.knee);
  const TwoBoneInput in = {carried(carry, pose.hip), knee, carried(carry, pose.foot), o->ik_position,
                           lerp(knee, o->hint_position, o->ik_weight), mul(config.settings.leg_soften, o->ik_weight)};
  TwoBoneOutput solved;
  if (!solve_two_bone(in, &solved)) return;  // a bone of zero length: nothing to bend
  o->thigh_rotation = with_body(solved.upper_rotation, carry.body);
  o->calf_rotation = with_body(solved.lower_rotation, carry.body);
  o->knee_solved = solved.knee;
  if (solved.reached) o->flags |= kFlagReached;
}

}  // namespace mfp::core

#include "gait.h"

#include "angles.h"

namespace sim {
namespace {

const mfp_vec3 kUp = {0, MFP_FIXED_ONE, 0};
const mfp_fixed kRootClimbSpeed = 39322;  // 0.6 m/s: the root's speed along up at most

// The surface under `at` along -up (unit), as the offset along up from `at`
// of where a 0.1 m sphere swept down from 4 m above touches it (a
// controller's capsule, which does not fall through a grate), or fallback
// when nothing is within 12 m: the ground under a walker, the wall under a
// climber.
mfp_fixed surface_offset(mfp_ground *g, mfp_vec3 at, mfp_vec3 up, mfp_fixed fallback) {
  mfp_ray ray = {};
  ray.radius = 6554;  // 0.1 m
  ray.origin = add(at, scale(up, 4 << 16));
  ray.direction = scale(up, -MFP_FIXED_ONE);
  ray.max_distance = 12 << 16;
  ray.layer_mask = 0xFFFFFFFFu;
  mfp_hit hit = {};
  if (mfp_ground_raycast(&ray, &hit, 1, g) != 0 || !hit.hit) return fallback;
  return dot(sub(hit.point, at), up);
}

mfp_quat yaw_rotation(mfp_fixed degrees) {
  return {0, sin_deg(degrees / 2), 0, cos_deg(degrees / 2)};
}

// Phase in [0, 1) of t over period, shifted by offset.
mfp_fixed phase(int64_t t, mfp_fixed period, mfp_fixed offset) {
  int64_t p = ((t << 16) / period + offset) % MFP_FIXED_ONE;
  return (mfp_fixed)(p < 0 ? p + MFP_FIXED_ONE : p);
}

// frame steps of step, saturated to the fixed-point range (the library rejects what is out of its own).
mfp_fixed carried_by(mfp_fixed step, int32_t frame) {
  const int64_t v = (int64_t)step * frame;
  return (mfp_fixed)(v > INT32_MAX ? INT32_MAX : v < -INT32_MAX ? -INT32_MAX : v);
}

}  // namespace

void pose(const CharacterSpec &c, mfp_ground *ground, int32_t frame, mfp_fixed dt, GaitState *state,
          mfp_frame_input *in) {
  static const mfp_fixed kOffsets[4] = {0, MFP_FIXED_ONE / 2, MFP_FIXED_ONE / 4, 3 * MFP_FIXED_ONE / 4};
  const Gait &g = c.gait;
  const Rig &rig = c.rig;
  const int64_t t = (int64_t)frame * dt;  // Q16 seconds
  const bool climbing = g.kind == GaitKind::kClimb;
  const bool moving = g.kind == GaitKind::kWalk || g.kind == GaitKind::kRun || g.kind == GaitKind::kQuadrupedWalk ||
                      climbing;
  // The share of a cycle each foot is on the ground. Four limbs move one at
  // a time (0.75, phases a quarter apart), as a walking quadruped or a
  // climber does, so three are on the ground at every moment.
  const bool four_limbed = g.kind == GaitKind::kQuadrupedWalk || climbing;
  const mfp_fixed duty = g.kind == GaitKind::kRun ? 22938 /* 0.35 */ : four_limbed ? 3 * MFP_FIXED_ONE / 4 : MFP_FIXED_ONE / 2;

  // The frame the gait moves in: up, forward (the heading, or up the wall),
  // right.
  const mfp_vec3 up = climbing && !c.limbs.empty() ? c.limbs[0].up : kUp;
  mfp_fixed heading = g.heading;
  if (g.kind == GaitKind::kTurn) heading += (mfp_fixed)((t * g.turn_rate) >> 16);
  mfp_vec3 forward = {sin_deg(heading), 0, cos_deg(heading)};
  mfp_vec3 right = {cos_deg(heading), 0, -sin_deg(heading)};
  if (climbing) forward = {0, MFP_FIXED_ONE, 0}, right = {0, 0, MFP_FIXED_ONE};  // up the wall, along it

  const mfp_fixed travelled = moving ? (mfp_fixed)((t * g.speed) >> 16) : 0;
  // Carried as the run moves a platform: frame * (carry * dt), so a rider keeps its spot on one.
  const mfp_vec3 step = scale(g.carry, dt);
  const mfp_vec3 carried = {carried_by(step.x, frame), carried_by(step.y, frame), carried_by(step.z, frame)};
  // The gait's line: where the root would be on a flat surface through the start.
  const mfp_vec3 line = add(add(g.start, scale(forward, travelled)), carried);
  // The root keeps to the surface under it (the ground for a walker, the
  // wall for a climber) as a character controller would: its offset along
  // up from the line follows that surface at up to kRootClimbSpeed (at once
  // on the first frame), so that the animation itself does not jump up a
  // stair. Over a gap it keeps its offset.
  const mfp_vec3 at = add(line, scale(up, state->root_offset));
  const mfp_fixed target = state->root_offset + surface_offset(ground, at, up, 0);
  const mfp_fixed most = state->started ? fmul(kRootClimbSpeed, dt) : INT32_MAX;
  const int64_t change = (int64_t)target - state->root_offset;
  state->root_offset += (mfp_fixed)(change > most ? most : change < -most ? -most : change);
  const mfp_vec3 root = add(line, scale(up, state->root_offset));
  state->started = true;
  in->root_position = root;
  in->root_rotation = climbing ? mfp_quat{0, 0, 0, MFP_FIXED_ONE} : yaw_rotation(heading);

  const mfp_fixed stride = moving ? fmul(fmul(g.speed, g.period), duty) : 0;
  // Idle: the hips bob 5 cm once a period.
  const mfp_fixed bob =
      g.kind == GaitKind::kIdle ? fmul(3277, sin_deg((mfp_fixed)(((t * 360) << 16) / g.period))) : 0;
  for (const mfp_limb_def &d : c.limbs) {
    const int l = d.limb;
    const mfp_fixed p = phase(t, g.period, kOffsets[l]);
    mfp_fixed local, lift = 0;
    const mfp_fixed stance_end = stride / 2 - fmul(stride, MFP_FIXED_ONE - g.slide);
    if (p < duty) {
      local = stride / 2 - fmul(fmul(stride, MFP_FIXED_ONE - g.slide), fdiv(p, duty));
    } else {
      const mfp_fixed s = fdiv(p - duty, MFP_FIXED_ONE - duty);
      local = stance_end + fmul(stride / 2 - stance_end, s);
      if (g.kind != GaitKind::kIdle) lift = fmul(fmul(4 * g.lift, s), MFP_FIXED_ONE - s);
    }
    const mfp_fixed side = (l % 2 ? rig.hip_width : -rig.hip_width);
    const mfp_fixed ahead = l >= 2 ? rig.body_length : 0;
    const mfp_vec3 base = add(add(root, scale(right, side)), scale(forward, ahead));
    mfp_limb_pose &pose = in->limbs[l];
    pose.foot_position = add(add(base, scale(forward, local)), scale(up, d.foot_height - rig.ankle_drop + lift));
    pose.foot_rotation = in->root_rotation;
    pose.knee_position = add(add(pose.foot_position, scale(up, rig.knee_height)), scale(forward, 3277));
    pose.hip_position = add(base, scale(up, rig.hip_height + bob));
  }
}

}  // namespace sim

#include "character_step.h"

#include "body_align.h"
#include "leg_solve.h"
#include "limb_step.h"
#include "pelvis.h"

namespace mfp::core {
namespace {

quat next_body_rotation(const Character &ch, const FrameOutput &out, fx dt) {
  BodyLimb limbs[kLimbCount] = {};
  for (int id = 0; id < kLimbCount; ++id) {
    if (!ch.present(id)) continue;
    const LimbOutput &o = out.limbs[id];
    limbs[id] = BodyLimb{(o.flags & kFlagGrounded) != 0, o.contact_point, ch.config(id).up};
  }
  const quat target = limit_body_rotation(ch.align, body_target(limbs));
  return limit_body_rotation(ch.align, turn_body(ch.align, ch.body_rotation, target, dt));
}

}  // namespace

void begin_step(const Character &ch, const FrameInput &in, int32_t character_index, StepScratch *s, Ray *rays) {
  s->ray_count = 0;
  for (int id = 0; id < kLimbCount; ++id)
    if (ch.present(id)) begin_limb(ch, id, in, character_index, s, rays);  // sets first_ray[id] and the rest
}

int32_t step_ray_count(const Character &ch) {
  int32_t count = 0;
  for (int32_t k = 0; k < ch.limb_count; ++k) {
    const LimbState &st = ch.limbs[k].state;
    if (st.active) count += st.plant.planted ? kMaxRaysPerLimb : kRaysPerLimb;  // as begin_limb casts
  }
  return count;
}

void finish_step(Character *ch, const FrameInput &in, const StepScratch &s, const Hit *hits, FrameOutput *out) {
  ch->debug_ray_count = 0;
  for (int id = 0; id < kLimbCount; ++id) {
    if (ch->present(id))
      finish_limb(ch, id, in, s, hits, &out->limbs[id]);
    else
      out->limbs[id] = LimbOutput{};  // absent limbs are zeroed
  }

  // The body turns to the ground under the grounded limbs, before the pelvis, whose hips it
  // carries.
  ch->body_rotation = ch->pelvis.align_body ? next_body_rotation(*ch, *out, in.dt) : kIdentity;
  out->body_rotation = ch->body_rotation;

  // The pelvis considers the feet that are placed at all, where they go.
  PelvisLeg legs[2];
  int count = 0;
  for (int id = 0; id < 2; ++id) {
    if (!ch->present(id) || out->limbs[id].ik_weight == 0) continue;
    const vec3 hip = turn_about(ch->body_rotation, in.root, in.limbs[id].hip);
    legs[count++] = PelvisLeg{hip, out->limbs[id].ik_position, ch->config(id).up};
  }
  const fx cap = ch->pelvis.max_offset;
  const vec3 target = ch->pelvis.adjust_vertically ? cap_offset(pelvis_target(ch->pelvis, legs, count), cap) : kZero3;
  ch->pelvis_offset = cap_offset(pelvis_approach(ch->pelvis, ch->pelvis_offset, target, in.dt), cap);
  out->pelvis_offset = ch->pelvis_offset;

  // Legs last: the body turns them about the root, and the pelvis moves the feet's hips with
  // it (hands' shoulders do not move with the pelvis).
  for (int id = 0; id < kLimbCount; ++id) {
    if (!ch->present(id) || !ch->config(id).settings.solve_leg) continue;
    const LegCarry carry = {ch->body_rotation, in.root, id < 2 ? ch->pelvis_offset : kZero3};
    solve_leg(ch->config(id), in.limbs[id], carry, &out->limbs[id]);
  }
}

}  // namespace mfp::core

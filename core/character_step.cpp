#include "character_step.h"

#include "foot_placement.h"
#include "foot_rays.h"
#include "hit_check.h"
#include "knee_hint.h"
#include "transition.h"

namespace mfp {
namespace {

struct LimbHits {
  Hit foot, toe, side;
};

LimbHits checked_hits(const StepScratch &s, int32_t first, Character *ch, bool keep_debug) {
  LimbHits h = {kMiss, kMiss, kMiss};
  if (first < 0) return h;
  Hit *slots[kRaysPerLimb] = {&h.foot, &h.toe, &h.side};
  for (int k = 0; k < kRaysPerLimb; ++k) {
    const Ray &ray = s.rays[first + k];
    *slots[ray.kind] = checked_hit(ray, s.hits[first + k]);
    if (keep_debug) ch->debug_rays[ch->debug_ray_count++] = debug_ray(ray, *slots[ray.kind]);
  }
  return h;
}

// Records a new placement as the limb's (held) target.
void hold_target(LimbState *st, const Placement &p) {
  st->has_target = true;
  st->target_position = p.position;
  st->target_rotation = p.rotation;
  st->target_toe_point = p.toe_point;
  st->contact_point = p.contact;
  st->contact_normal = p.normal;
}

LimbOutput blended_output(const LimbConfig &c, const LimbState &st, const HeadingFrame &frame,
                          const LimbPose &pose, quat fk_rotation, const FrameInput &in) {
  const LimbSettings &s = c.settings;
  // The FK hint is the placed formula with the contact foot-height below the
  // FK ankle and a level toe, so the hint moves continuously with the weight.
  vec3 fk_toe = add(sub(pose.foot, scale(frame.up, s.foot_height)), scale(frame.forward, s.foot_length));
  vec3 fk_hint = knee_hint(fk_toe, pose.knee, pose.foot, in.root_rotation, s.ik_hint_offset);
  vec3 placed_hint =
      st.has_target ? knee_hint(st.target_toe_point, pose.knee, pose.foot, in.root_rotation, s.ik_hint_offset)
                    : fk_hint;

  LimbOutput o = {};
  const fx w = st.ik_weight;
  if (w == 0 || !st.has_target) {
    // Exactly the FK pose, rotation bits included.
    o.ik_position = pose.foot;
    o.ik_rotation = pose.foot_rotation;
    o.hint_position = fk_hint;
  } else if (w == kOne) {
    o.ik_position = st.target_position;
    o.ik_rotation = st.target_rotation;
    o.hint_position = placed_hint;
  } else {
    o.ik_position = lerp(pose.foot, st.target_position, w);
    o.ik_rotation = nlerp(fk_rotation, st.target_rotation, w);
    o.hint_position = lerp(fk_hint, placed_hint, w);
  }
  o.ik_weight = w;
  o.contact_point = st.contact_point;
  o.contact_normal = st.contact_normal;
  o.thigh_rotation = kIdentity;
  o.calf_rotation = kIdentity;
  o.knee_solved = pose.knee;
  return o;
}

}  // namespace

void begin_step(const Character &ch, const FrameInput &in, int32_t character_index, StepScratch *s) {
  s->ray_count = 0;
  for (int id = 0; id < kLimbCount; ++id) {
    s->first_ray[id] = -1;
    if (!ch.present[id]) continue;
    const LimbConfig &c = ch.config[id];
    const LimbPose &pose = in.limbs[id];
    s->fk_rotation[id] = kIdentity;
    normalize(pose.foot_rotation, &s->fk_rotation[id]);
    s->frames[id] = heading_frame(c.up, c.forward, s->fk_rotation[id], in.root_rotation);
    if (!ch.state[id].active) continue;  // inactive limbs cast nothing
    fx extra = extra_ray_distance(c, pose.foot, in.root);
    s->first_ray[id] = s->ray_count;
    foot_rays(c, s->frames[id], pose.foot, extra, ch.layer_mask, character_index, &s->rays[s->ray_count]);
    s->ray_count += kRaysPerLimb;
  }
}

void finish_step(Character *ch, const FrameInput &in, const StepScratch &s, FrameOutput *out) {
  *out = {};
  ch->debug_ray_count = 0;
  for (int id = 0; id < kLimbCount; ++id) {
    if (!ch->present[id]) continue;
    const LimbConfig &c = ch->config[id];
    LimbState &st = ch->state[id];
    const LimbPose &pose = in.limbs[id];

    LimbHits h = checked_hits(s, s.first_ray[id], ch, c.settings.debug_rays);
    int32_t flags = st.active ? kFlagActive : 0;
    if (h.foot.hit) {
      hold_target(&st, place_foot(c, s.frames[id], s.fk_rotation[id], h.foot, h.toe, h.side));
      flags |= kFlagGrounded | (h.toe.hit ? kFlagToeHit : 0) | (h.side.hit ? kFlagSideHit : 0);
    }
    st.ik_weight = advance_weight(st.ik_weight, h.foot.hit != 0, in.dt, c.settings.transition_time);
    st.plant_blend_weight =
        move_toward(st.plant_blend_weight, st.plant_blend_target, mul_sat(st.plant_blend_speed, in.dt));

    LimbOutput &o = out->limbs[id];
    o = blended_output(c, st, s.frames[id], pose, s.fk_rotation[id], in);
    o.flags = flags;
  }
}

}  // namespace mfp

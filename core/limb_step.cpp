#include "limb_step.h"

#include "foot_placement.h"
#include "foot_rays.h"
#include "hit_check.h"
#include "knee_hint.h"
#include "plant.h"
#include "smoothing.h"
#include "transition.h"

namespace mfp::core {
namespace {

// The limb's three checked hits, each the reported hit at rest (rest_hit) or kMiss, and the
// foot ray's contact on the surface as reported.
struct LimbHits {
  Hit foot, toe, side;
  vec3 foot_contact;
};

// Appends the limb's three rays from base under frame to rays and their geometry to s.cast.
void cast_rays(const Character &ch, int id, const HeadingFrame &frame, vec3 base, const RayLengths &lengths,
               int32_t from_plant, int32_t character_index, StepScratch *s, Ray *rays) {
  Ray *out = &rays[s->ray_count];
  foot_rays(ch.config(id), frame, base, lengths, ch.layer_mask, character_index, from_plant, out);
  MFP_UNROLL(4) for (int k = 0; k < kRaysPerLimb; ++k)
    s->cast[s->ray_count + k] = CastRay{out[k].origin, out[k].max_distance};
  s->ray_count += kRaysPerLimb;
}

// The three checked hits of the limb's rays from first (all misses for -1). Each is written once,
// where the caller's LimbHits is (copied through a local array, they cost more than the checks).
LimbHits checked_hits(const StepScratch &s, const Hit *hits, int32_t first, int32_t from_plant, Character *ch,
                      int id) {
  LimbHits out;
  Hit *const slots[kRaysPerLimb] = {&out.foot, &out.toe, &out.side};
  if (first < 0) {
    out.foot = out.toe = out.side = kMiss;
    out.foot_contact = kZero3;
    return out;
  }
  const LimbConfig &c = ch->config(id);
  const fx radius = c.settings.foot_radius;
  const vec3 down = neg(c.up);  // as foot_rays casts them
  MFP_UNROLL(4) for (int kind = 0; kind < kRaysPerLimb; ++kind) {
    const CastRay &cast = s.cast[first + kind];
    const Hit &reported = hits[first + kind];
    const Hit &valid = hit_is_valid(cast, down, radius, reported) ? reported : kMiss;
    *slots[kind] = valid;
    rest_hit(cast, down, radius, slots[kind]);
    if (kind == kRayFoot) out.foot_contact = valid.point;
    // A limb that draws them gave the character room for every limb's (place_character).
    if (c.settings.debug_rays && ch->debug_ray_count < ch->debug_ray_capacity) {
      const Ray ray = {cast.origin, down, cast.max_distance, radius, ch->layer_mask, 0, id, kind, from_plant};
      ch->debug_rays[ch->debug_ray_count++] = debug_ray(ray, valid);
    }
  }
  return out;
}

// Every field of *o but plant_weight and flags.
void blended_output(const LimbConfig &c, const LimbState &st, const HeadingFrame &frame, const LimbPose &pose,
                    quat fk_rotation, const FrameInput &in, LimbOutput *o) {
  const LimbSettings &s = c.settings;
  // The FK hint is the placed formula with the contact foot-height below the
  // FK ankle and a level toe, so the hint moves continuously with the weight.
  vec3 fk_toe = add(sub(pose.foot, scale(frame.up, s.foot_height)), scale(frame.forward, s.foot_length));
  // No offset (the default) rotates to none, exactly.
  const vec3 offset = s.ik_hint_offset == kZero3 ? kZero3 : rotate(in.root_rotation, s.ik_hint_offset);
  const vec3 fk_hint = knee_hint(fk_toe, pose.knee, pose.foot, offset);
  const vec3 placed_hint = st.has_target ? knee_hint(st.target.toe_point, pose.knee, pose.foot, offset) : fk_hint;

  const fx w = eased_weight(st.ik_weight, s.transition_curve);
  if (w == 0 || !st.has_target) {
    // Exactly the FK pose, rotation bits included.
    o->ik_position = pose.foot;
    o->ik_rotation = pose.foot_rotation;
    o->hint_position = fk_hint;
  } else {
    FootTarget fk = {pose.foot, fk_rotation, fk_toe};
    FootTarget t = blend(fk, st.target, w);
    o->ik_position = t.position;
    o->ik_rotation = t.rotation;
    o->hint_position = w == kOne ? placed_hint : lerp(fk_hint, placed_hint, w);
  }
  o->ik_weight = w;
  o->contact_point = st.contact_point;
  o->contact_normal = st.contact_normal;
  o->thigh_rotation = kIdentity;
  o->calf_rotation = kIdentity;
  o->knee_solved = pose.knee;
}

}  // namespace

void begin_limb(const Character &ch, int id, const FrameInput &in, int32_t character_index, StepScratch *s,
                Ray *rays) {
  s->first_ray[id] = -1;
  s->first_plant_ray[id] = -1;
  const LimbConfig &c = ch.config(id);
  const LimbState &st = ch.state(id);
  const LimbPose &pose = in.limbs[id];
  s->fk_rotation[id] = kIdentity;
  normalize(pose.foot_rotation, &s->fk_rotation[id]);
  s->frames[id] = heading_frame(c.up, c.forward, s->fk_rotation[id], in.root_rotation);
  if (!st.active) return;  // inactive limbs cast nothing

  const RayLengths lengths = ray_lengths(c, extra_ray_distance(c, pose.foot, in.root));
  s->first_ray[id] = s->ray_count;
  cast_rays(ch, id, s->frames[id], pose.foot, lengths, 0, character_index, s, rays);
  if (!st.plant.planted) return;

  // The same rays from the plant, so a planted foot follows the ground there.
  s->plant_frames[id] = plant_frame(st.plant, c.up);
  s->first_plant_ray[id] = s->ray_count;
  cast_rays(ch, id, s->plant_frames[id], plant_ray_base(st.plant, c.up, pose.foot), lengths, 1, character_index, s,
            rays);
}

void finish_limb(Character *ch, int id, const FrameInput &in, const StepScratch &s, const Hit *hits,
                 LimbOutput *o) {
  const LimbConfig &c = ch->config(id);
  LimbState &st = ch->state(id);
  PlantState &plant = st.plant;
  const LimbPose &pose = in.limbs[id];
  const HeadingFrame &frame = s.frames[id];
  const quat fk_rotation = s.fk_rotation[id];

  const LimbHits fk = checked_hits(s, hits, s.first_ray[id], 0, ch, id);
  const LimbHits planted = checked_hits(s, hits, s.first_plant_ray[id], 1, ch, id);
  const bool grounded = fk.foot.hit != 0;
  const bool too_fast = too_fast_to_plant(c, st, pose.foot, in.dt);

  // Plant: end it if due, start one at touch-down, place it while it lasts.
  end_plant_if_due(c, frame, s.plant_frames[id], pose.foot, too_fast, grounded, planted.foot.hit != 0, &plant);
  st.plant_blend_weight =
      move_toward(st.plant_blend_weight, st.plant_blend_target, mul_sat(st.plant_blend_speed, in.dt));
  // A plant that goes on at full blend weight replaces the unplanted target outright (blend at
  // weight 1 is exact): of that placement only the contact and its normal, the foot hit's, are used.
  const bool unplanted_target_used = !(plant.planted && st.plant_blend_weight == kOne);
  Placement unplanted = {};
  if (grounded && unplanted_target_used) {
    unplanted = place_foot(c, frame, frame, fk_rotation, fk.foot, fk.toe, fk.side);
  } else if (grounded) {
    unplanted.normal = fk.foot.normal;
  }
  if (plant.planted) {
    // The FK rotation turned by the plant's yaw (about U, from the animated heading onto the
    // plant's) and tilted onto the ground under the plant: in one, the tilt from the FK frame.
    plant.held = place_foot(c, s.plant_frames[id], frame, fk_rotation, planted.foot, planted.toe, planted.side).target;
    carry_plant(planted.foot.surface_velocity, in.dt, &plant);  // for the next step's rays
  } else {
    touch_down_if_due(c, st.active, grounded, frame, too_fast, unplanted.target, &plant);
    if (plant.planted) carry_plant(fk.foot.surface_velocity, in.dt, &plant);
  }
  // The weights' step is a division: worked out only when one of them moves.
  const fx ik_target = grounded ? kOne : 0;
  const bool weights_move = (!plant.planted && plant.plantedness != 0) || st.ik_weight != ik_target;
  const fx step = weights_move ? transition_step(in.dt, c.settings.transition_time) : 0;
  fade_plantedness(step, &plant);
  const fx plant_weight = mul(st.plant_blend_weight, plant.plantedness);

  // The target: unplanted and planted blended, eased from the last while the limb was placed,
  // held while the weight fades.
  if (grounded) {
    const FootTarget target = blend(unplanted.target, plant.held, plant_weight);
    const bool was_placed = st.has_target && st.ik_weight > 0;
    st.target = was_placed ? smoothed_target(c, st.target, target, in.dt) : target;
    st.has_target = true;
    st.contact_point = fk.foot_contact;
    normalize(unplanted.normal, &st.contact_normal);  // non-zero: hit_is_valid
  }
  st.ik_weight = move_toward(st.ik_weight, ik_target, step);
  st.has_last_fk_foot = true;
  st.last_fk_foot = pose.foot;

  blended_output(c, st, frame, pose, fk_rotation, in, o);
  o->plant_weight = plant_weight;
  o->flags = (st.active ? kFlagActive : 0) | (plant.planted ? kFlagPlanted : 0);
  if (grounded) o->flags |= kFlagGrounded | (fk.toe.hit ? kFlagToeHit : 0) | (fk.side.hit ? kFlagSideHit : 0);
}

}  // namespace mfp::core

// One limb's part of a step (core/limb_step.cpp): its rays, then the plant
// rules, the placement, the IK/FK transition and the blended output.
#pragma once

#include "foot_placement.h"
#include "plant.h"

namespace oracle {

/// What a limb carries from one step to the next (core/limb_state.h).
template <class T>
struct LimbState {
  bool active = true;        ///< casts rays, fades in on ground
  T ik_weight = 0;           ///< 0 FK .. 1 placed
  T plant_blend_weight = 0;  ///< set or ramped by the run-time calls
  T plant_blend_target = 0;  ///< where the ramp goes
  T plant_blend_speed = 0;   ///< per second; 0: no ramp
  bool has_target = false;   ///< a target has been placed
  FootTarget<T> target = {Vec3<T>(0), Quat<T>(1, 0, 0, 0), Vec3<T>(0)};  ///< held while the weight fades out
  Vec3<T> contact_point = Vec3<T>(0);   ///< last foot contact
  Vec3<T> contact_normal = Vec3<T>(0);  ///< its normal
  PlantState<T> plant = {false, false, T(0), Vec3<T>(0), Vec3<T>(0)};  ///< the plant
  FootTarget<T> plant_held = {Vec3<T>(0), Quat<T>(1, 0, 0, 0), Vec3<T>(0)};  ///< last planted target
};

/// A new limb: active, in FK, unplanted, plant blend weight 1 if it plants.
template <class T>
LimbState<T> initial_limb_state(bool plant_foot) {
  LimbState<T> s;
  s.plant_blend_weight = s.plant_blend_target = plant_foot ? T(1) : T(0);
  return s;
}

/// What begin_limb leaves for finish_limb.
template <class T>
struct LimbScratch {
  HeadingFrame<T> frame;        ///< the animated heading frame
  HeadingFrame<T> plant_frame;  ///< the plant's (planted limbs only)
  Quat<T> fk_rotation;          ///< the FK foot rotation, normalised
  int first_ray;                ///< -1: cast nothing
  int first_plant_ray;          ///< -1: not planted
};

/// The three checked hits of a limb's rays.
template <class T>
struct LimbHits {
  Hit<T> foot, toe, side;  ///< by kind
};

/// The checked hits of the rays starting at first (all misses for -1).
template <class T>
LimbHits<T> checked_hits(const Ray<T> *rays, const Hit<T> *hits, int first) {
  const Hit<T> miss = {false, T(0), Vec3<T>(0), Vec3<T>(0)};
  LimbHits<T> h = {miss, miss, miss};
  if (first < 0) return h;
  Hit<T> *slots[kRaysPerLimb] = {&h.foot, &h.toe, &h.side};
  for (int k = 0; k < kRaysPerLimb; ++k) *slots[rays[first + k].kind] = checked_hit(rays[first + k], hits[first + k]);
  return h;
}

/// Appends the limb's rays (three from the FK foot, three from the plant while planted) at rays[*count].
template <class T>
void begin_limb(const LimbConfig<T> &c, const LimbState<T> &st, const LimbPose<T> &pose, const Input<T> &in,
                const Quat<T> &root_rotation, uint32_t layer_mask, LimbScratch<T> *s, Ray<T> *rays, int *count) {
  s->first_ray = s->first_plant_ray = -1;
  s->fk_rotation = glm::normalize(pose.foot_rotation);
  s->frame = heading_frame(c.up, c.forward, s->fk_rotation, root_rotation);
  if (!st.active) return;
  const T extra = extra_ray_distance(c, pose.foot, in.root_position);
  s->first_ray = *count;
  foot_rays(c, s->frame, pose.foot, extra, layer_mask, 0, &rays[*count]);
  *count += kRaysPerLimb;
  if (!st.plant.planted) return;
  s->plant_frame = plant_frame(st.plant, c.up);
  s->first_plant_ray = *count;
  foot_rays(c, s->plant_frame, plant_ray_base(st.plant, c.up, pose.foot), extra, layer_mask, 1, &rays[*count]);
  *count += kRaysPerLimb;
}

/// The knee hint: toe point + calf vector (K - F) + Q * hint_offset.
template <class T>
Vec3<T> knee_hint(const Vec3<T> &toe_point, const LimbPose<T> &pose, const Quat<T> &root_rotation,
                  const Vec3<T> &hint_offset) {
  return toe_point + (pose.knee - pose.foot) + root_rotation * hint_offset;
}

/// The output blended FK <-> the held target by the IK weight (exactly FK at weight 0).
template <class T>
LimbOutput<T> blended_output(const LimbConfig<T> &c, const LimbState<T> &st, const LimbScratch<T> &s,
                             const LimbPose<T> &pose, const Quat<T> &root_rotation) {
  // The FK hint is the placed formula with the contact a foot-height below
  // the FK ankle and a level toe, so the hint moves continuously with the weight.
  const Vec3<T> fk_toe = pose.foot - s.frame.up * c.foot_height + s.frame.forward * c.foot_length;
  const Vec3<T> fk_hint = knee_hint(fk_toe, pose, root_rotation, c.ik_hint_offset);
  const Vec3<T> placed_hint =
      st.has_target ? knee_hint(st.target.toe_point, pose, root_rotation, c.ik_hint_offset) : fk_hint;
  LimbOutput<T> o = {};
  const T w = st.ik_weight;
  if (w == T(0) || !st.has_target) {
    o.ik_position = pose.foot;
    o.ik_rotation = pose.foot_rotation;
    o.hint_position = fk_hint;
  } else {
    const FootTarget<T> t = blend(FootTarget<T>{pose.foot, s.fk_rotation, fk_toe}, st.target, w);
    o.ik_position = t.position;
    o.ik_rotation = t.rotation;
    o.hint_position = w == T(1) ? placed_hint : lerp(fk_hint, placed_hint, w);
  }
  o.ik_weight = w;
  o.contact_point = st.contact_point;
  o.contact_normal = st.contact_normal;
  o.thigh_rotation = o.calf_rotation = Quat<T>(1, 0, 0, 0);
  o.knee_solved = pose.knee;
  return o;
}

/// Steps the limb's state with its hits and returns its output.
template <class T>
LimbOutput<T> finish_limb(const LimbConfig<T> &c, LimbState<T> *st, const LimbScratch<T> &s, const LimbPose<T> &pose,
                          const Quat<T> &root_rotation, T dt, const Ray<T> *rays, const Hit<T> *hits) {
  PlantState<T> &plant = st->plant;
  const T step = c.transition_time <= dt ? T(1) : dt / c.transition_time;
  const LimbHits<T> fk = checked_hits(rays, hits, s.first_ray);
  const LimbHits<T> planted = checked_hits(rays, hits, s.first_plant_ray);
  const bool grounded = fk.foot.hit;

  // Lift-off ends a plant and the wait; a release on the ground starts the wait.
  if (!grounded) {
    plant.planted = plant.awaiting_liftoff = false;
  } else if (plant.planted &&
             (!c.plant_foot || !planted.foot.hit ||
              plant_slipped(c.disable_plant_distance, c.cos_release_angle, plant, s.frame, s.plant_frame, pose.foot))) {
    plant.planted = false;
    plant.awaiting_liftoff = true;
  }
  st->plant_blend_weight = move_toward(st->plant_blend_weight, st->plant_blend_target, st->plant_blend_speed * dt);
  // Planted at full blend weight, the unplanted target is replaced outright: of that placement
  // only the contact and its normal (the foot hit's) are used, as in the library.
  const bool unplanted_target_used = !(plant.planted && st->plant_blend_weight == T(1));
  Placement<T> unplanted = {};
  if (grounded && unplanted_target_used) {
    unplanted = place_foot(c, s.frame, s.frame, s.fk_rotation, fk.foot, fk.toe, fk.side);
  } else if (grounded) {
    unplanted.contact = fk.foot.point;
    unplanted.normal = fk.foot.normal;
  }
  if (plant.planted) {
    // The plant's yaw (plant heading times the FK one's inverse) and then the tilt from the plant
    // frame onto the ground under it: together the tilt from the FK frame, as the library does.
    st->plant_held =
        place_foot(c, s.plant_frame, s.frame, s.fk_rotation, planted.foot, planted.toe, planted.side).target;
  } else if (grounded && st->active && c.plant_foot && !plant.awaiting_liftoff) {
    plant.planted = true;  // touch-down: the plant is this very placement
    plant.point = unplanted.target.position;
    plant.forward = s.frame.forward;
    st->plant_held = unplanted.target;
  }
  plant.plantedness = plant.planted ? T(1) : move_toward(plant.plantedness, T(0), step);
  const T plant_weight = st->plant_blend_weight * plant.plantedness;

  if (grounded) {
    st->has_target = true;
    st->target = blend(unplanted.target, st->plant_held, plant_weight);
    st->contact_point = unplanted.contact;
    st->contact_normal = unplanted.normal;
  }
  st->ik_weight = move_toward(st->ik_weight, grounded ? T(1) : T(0), step);

  LimbOutput<T> o = blended_output(c, *st, s, pose, root_rotation);
  o.plant_weight = plant_weight;
  o.flags = (st->active ? kFlagActive : 0) | (plant.planted ? kFlagPlanted : 0);
  if (grounded) o.flags |= kFlagGrounded | (fk.toe.hit ? kFlagToeHit : 0) | (fk.side.hit ? kFlagSideHit : 0);
  return o;
}

}  // namespace oracle

// One limb's part of a step (core/limb_step.cpp): its rays, then the plant
// rules, the placement, the smoothing, the IK/FK transition and the blended output.
#pragma once

#include "limb_state.h"
#include "smoothing.h"

namespace oracle {

/// The three checked hits of a limb's rays, each point where its ray came to rest.
template <class T>
struct LimbHits {
  Hit<T> foot, toe, side;  ///< by kind
  Vec3<T> foot_contact;    ///< the foot hit's point as reported (on the surface)
};

/// The checked hits of the rays starting at first (all misses for -1).
template <class T>
LimbHits<T> checked_hits(const Ray<T> *rays, const Hit<T> *hits, int first) {
  LimbHits<T> h = {miss<T>(), miss<T>(), miss<T>(), Vec3<T>(0)};
  if (first < 0) return h;
  Hit<T> *slots[kRaysPerLimb] = {&h.foot, &h.toe, &h.side};
  for (int k = 0; k < kRaysPerLimb; ++k) {
    const Ray<T> &ray = rays[first + k];
    Hit<T> checked = checked_hit(ray, hits[first + k]);
    if (ray.kind == MFP_RAY_FOOT) h.foot_contact = checked.point;
    checked.point = resting_point(ray, checked);
    *slots[ray.kind] = checked;
  }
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
  const T w = eased_weight(c, st.ik_weight);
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
  const T step = step_fraction(dt, c.transition_time);
  const LimbHits<T> fk = checked_hits(rays, hits, s.first_ray);
  const LimbHits<T> planted = checked_hits(rays, hits, s.first_plant_ray);
  const bool grounded = fk.foot.hit;
  const bool outrun = plant_outrun(c, st->has_last_fk_foot, st->last_fk_foot, pose.foot, dt);

  // Lift-off ends a plant and the wait; a release on the ground starts the wait.
  if (!grounded) {
    plant.planted = plant.awaiting_liftoff = false;
  } else if (plant.planted &&
             (!c.plant_foot || !planted.foot.hit ||
              plant_slipped(c.disable_plant_distance, c.cos_release_angle, plant, s.frame, s.plant_frame, pose.foot))) {
    plant.planted = false;
    plant.awaiting_liftoff = true;
  } else if (plant.planted && outrun) {
    plant.planted = false;  // the speed release: no wait, it plants again once slower
  }
  st->plant_blend_weight = move_toward(st->plant_blend_weight, st->plant_blend_target, st->plant_blend_speed * dt);
  // Planted at full blend weight, the unplanted target is replaced outright: of that placement
  // only the contact and its normal (the foot hit's) are used, as in the library.
  const bool unplanted_target_used = !(plant.planted && st->plant_blend_weight == T(1));
  Placement<T> unplanted = {};
  if (grounded && unplanted_target_used) {
    unplanted = place_foot(c, s.frame, s.frame, s.fk_rotation, fk.foot, fk.toe, fk.side);
  } else if (grounded) {
    unplanted.normal = fk.foot.normal;
  }
  if (plant.planted) {
    // The plant's yaw (plant heading times the FK one's inverse) and then the tilt from the plant
    // frame onto the ground under it: together the tilt from the FK frame, as the library does.
    st->plant_held =
        place_foot(c, s.plant_frame, s.frame, s.fk_rotation, planted.foot, planted.toe, planted.side).target;
    carry_plant(planted.foot.surface_velocity, dt, &plant);  // for the next step's rays
  } else if (grounded && st->active && c.plant_foot && !plant.awaiting_liftoff && !outrun) {
    plant.planted = true;  // touch-down: the plant is this very placement
    plant.point = unplanted.target.position;
    plant.forward = s.frame.forward;
    st->plant_held = unplanted.target;
    carry_plant(fk.foot.surface_velocity, dt, &plant);
  }
  plant.plantedness = plant.planted ? T(1) : move_toward(plant.plantedness, T(0), step);
  const T plant_weight = st->plant_blend_weight * plant.plantedness;

  if (grounded) {
    const FootTarget<T> target = blend(unplanted.target, st->plant_held, plant_weight);
    const bool eases = target_eases(c, st->has_target, st->ik_weight);
    st->target = eases ? smoothed_target(c, st->target, target, dt) : target;
    st->has_target = true;
    st->contact_point = fk.foot_contact;
    st->contact_normal = unplanted.normal;
  }
  st->ik_weight = move_toward(st->ik_weight, grounded ? T(1) : T(0), step);
  st->has_last_fk_foot = true;
  st->last_fk_foot = pose.foot;

  LimbOutput<T> o = blended_output(c, *st, s, pose, root_rotation);
  o.plant_weight = plant_weight;
  o.flags = (st->active ? kFlagActive : 0) | (plant.planted ? kFlagPlanted : 0);
  if (grounded) o.flags |= kFlagGrounded | (fk.toe.hit ? kFlagToeHit : 0) | (fk.side.hit ? kFlagSideHit : 0);
  return o;
}

}  // namespace oracle

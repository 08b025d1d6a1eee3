// What a limb carries from one step to the next (core/limb_state.h), and what the first half
// of its step leaves for the second.
#pragma once

#include "foot_placement.h"
#include "plant.h"

namespace oracle {

/// A limb's run-time state.
template <class T>
struct LimbState {
  bool active = true;        ///< casts rays, fades in on ground
  T ik_weight = 0;           ///< 0 FK .. 1 placed, linear (the blends ease it: eased_weight)
  T plant_blend_weight = 0;  ///< set or ramped by the run-time calls
  T plant_blend_target = 0;  ///< where the ramp goes
  T plant_blend_speed = 0;   ///< per second; 0: no ramp
  bool has_target = false;   ///< a target has been placed
  FootTarget<T> target = {Vec3<T>(0), Quat<T>(1, 0, 0, 0), Vec3<T>(0)};  ///< held while the weight fades out
  Vec3<T> contact_point = Vec3<T>(0);   ///< last foot contact
  Vec3<T> contact_normal = Vec3<T>(0);  ///< its normal
  PlantState<T> plant = {false, false, T(0), Vec3<T>(0), Vec3<T>(0)};  ///< the plant
  FootTarget<T> plant_held = {Vec3<T>(0), Quat<T>(1, 0, 0, 0), Vec3<T>(0)};  ///< last planted target
  bool has_last_fk_foot = false;        ///< a step has been taken (the speed release needs one)
  Vec3<T> last_fk_foot = Vec3<T>(0);    ///< that step's FK ankle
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

}  // namespace oracle

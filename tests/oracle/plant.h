// docs/DESIGN.md, "Planting" and "Moving ground": the geometry of a plant, its release tests and
// its carry by moving ground (core/plant.cpp). The rules of when a plant starts and ends are in
// limb_step.h, with the rest of the limb's step.
#pragma once

#include "config.h"
#include "heading.h"

namespace oracle {

/// What a limb's plant holds.
template <class T>
struct PlantState {
  bool planted;           ///< planted now
  bool awaiting_liftoff;  ///< released on the ground: no new plant until lift-off
  T plantedness;          ///< 1 while planted, fading to 0 after
  Vec3<T> point;          ///< the placed ankle at touch-down (its part normal to U is used)
  Vec3<T> forward;        ///< the heading at touch-down
};

/// The plant's heading frame under the limb's current up, re-orthogonalised.
template <class T>
HeadingFrame<T> plant_frame(const PlantState<T> &plant, const Vec3<T> &up) {
  HeadingFrame<T> f;
  f.up = up;
  f.forward = plant.forward;
  normalize_to(reject(plant.forward, up), &f.forward);
  f.right = f.forward;
  normalize_to(glm::cross(up, f.forward), &f.right);
  return f;
}

/// The plant moved along U to the FK foot's height: where its rays start.
template <class T>
Vec3<T> plant_ray_base(const PlantState<T> &plant, const Vec3<T> &up, const Vec3<T> &fk_foot) {
  return plant.point + up * glm::dot(fk_foot - plant.point, up);
}

/// Release by distance (in the plane normal to U) or by heading angle.
template <class T>
bool plant_slipped(T release_distance, T cos_release_angle, const PlantState<T> &plant,
                   const HeadingFrame<T> &fk_frame, const HeadingFrame<T> &planted, const Vec3<T> &fk_foot) {
  if (glm::length(reject(fk_foot - plant.point, fk_frame.up)) > release_distance) return true;
  return glm::dot(fk_frame.forward, planted.forward) < cos_release_angle;
}

/// The speed release (disable_plant_speed on): the FK ankle moved farther than
/// disable_plant_speed * dt in the plane normal to U since the last step. Never on a step that
/// knows no last FK ankle.
template <class T>
bool plant_outrun(const LimbConfig<T> &c, bool last_known, const Vec3<T> &last_fk_foot, const Vec3<T> &fk_foot,
                  T dt) {
  if (c.disable_plant_speed == T(0) || !last_known) return false;
  return glm::length(reject(fk_foot - last_fk_foot, c.up)) > c.disable_plant_speed * dt;
}

/// A plant on moving ground moves with it: by the surface velocity under it times dt. (The
/// library carries its roundings to keep the exact sum; here the sum is the plain one.)
template <class T>
void carry_plant(const Vec3<T> &surface_velocity, T dt, PlantState<T> *plant) {
  plant->point += surface_velocity * dt;
}

}  // namespace oracle

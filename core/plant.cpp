#include "plant.h"

namespace mfp::core {
namespace {

// The first two release rules: the FK foot drifted too far from the plant in the plane normal
// to U, or turned too far from its heading.
bool plant_slipped(const LimbConfig &config, const PlantState &plant, const HeadingFrame &fk_frame,
                   const HeadingFrame &planted, vec3 fk_foot) {
  const vec3 drift = reject(sub(fk_foot, plant.point), fk_frame.up);
  if (length_exceeds(drift, config.settings.disable_plant_distance)) return true;
  // Both headings are unit and normal to U: their dot is the cosine of the
  // yaw between them.
  return dot(fk_frame.forward, planted.forward) < config.cos_release_angle;
}

}  // namespace

HeadingFrame plant_frame(const PlantState &plant, vec3 up) {
  HeadingFrame f;
  f.up = up;
  f.forward = plant.forward;
  // Re-orthogonalised: a re-tuned up vector must not skew the frame.
  normalize(reject(plant.forward, up), &f.forward);
  f.right = cross(up, f.forward);  // unit: see heading_frame
  return f;
}

vec3 plant_ray_base(const PlantState &plant, vec3 up, vec3 fk_foot) {
  return add(plant.point, scale(up, dot(sub(fk_foot, plant.point), up)));
}

void end_plant_if_due(const LimbConfig &config, const HeadingFrame &fk_frame, const HeadingFrame &planted,
                      vec3 fk_foot, bool grounded, bool plant_foot_hit, PlantState *plant) {
  if (!grounded) {  // lift-off (inactive limbs cast nothing, so they lift too)
    plant->planted = false;
    plant->awaiting_liftoff = false;
  } else if (plant->planted && (!config.settings.plant_foot || !plant_foot_hit ||
                                plant_slipped(config, *plant, fk_frame, planted, fk_foot))) {
    plant->planted = false;  // released on the ground: no new plant until lift-off
    plant->awaiting_liftoff = true;
  }
}

void touch_down_if_due(const LimbConfig &config, bool active, bool grounded, const HeadingFrame &fk_frame,
                       const FootTarget &placed, PlantState *plant) {
  if (plant->planted || !grounded || !active || !config.settings.plant_foot || plant->awaiting_liftoff) return;
  plant->planted = true;
  plant->point = placed.position;
  plant->forward = fk_frame.forward;
  plant->held = placed;
}

void fade_plantedness(fx step, PlantState *plant) {
  plant->plantedness = plant->planted ? kOne : move_toward(plant->plantedness, 0, step);
}

}  // namespace mfp::core

#include "plant.h"

namespace mfp::core {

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

bool plant_slipped(const LimbConfig &config, const PlantState &plant, const HeadingFrame &fk_frame,
                   const HeadingFrame &planted, vec3 fk_foot) {
  const vec3 drift = reject(sub(fk_foot, plant.point), fk_frame.up);
  if (length_exceeds(drift, config.settings.disable_plant_distance)) return true;
  // Both headings are unit and normal to U: their dot is the cosine of the
  // yaw between them.
  return dot(fk_frame.forward, planted.forward) < config.cos_release_angle;
}

}  // namespace mfp::core

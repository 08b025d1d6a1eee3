#include "plant.h"

#include "input_limits.h"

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

bool too_fast_to_plant(const LimbConfig &config, const LimbState &state, vec3 fk_foot, fx dt) {
  const fx speed = config.settings.disable_plant_speed;
  if (speed == 0 || !state.has_last_fk_foot) return false;
  return length_exceeds(reject(sub(fk_foot, state.last_fk_foot), config.up), mul_sat(speed, dt));
}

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
                      vec3 fk_foot, bool too_fast, bool grounded, bool plant_foot_hit, PlantState *plant) {
  if (!grounded) {  // lift-off (inactive limbs cast nothing, so they lift too)
    plant->planted = false;
    plant->awaiting_liftoff = false;
  } else if (plant->planted && (!config.settings.plant_foot || !plant_foot_hit ||
                                plant_slipped(config, *plant, fk_frame, planted, fk_foot))) {
    plant->planted = false;  // released on the ground: no new plant until lift-off
    plant->awaiting_liftoff = true;
  } else if (plant->planted && too_fast) {
    plant->planted = false;  // the foot is moving: it may plant again once it slows down
  }
}

void touch_down_if_due(const LimbConfig &config, bool active, bool grounded, const HeadingFrame &fk_frame,
                       bool too_fast, const FootTarget &placed, PlantState *plant) {
  if (plant->planted || !grounded || !active || !config.settings.plant_foot || plant->awaiting_liftoff || too_fast)
    return;
  plant->planted = true;
  plant->point = placed.position;
  plant->carry_remainder = kZero3;
  plant->forward = fk_frame.forward;
  plant->held = placed;
}

namespace {

// One axis of carry_plant: the exact product plus what earlier steps rounded away, in Q32.32,
// moved by its nearest whole ulp; the rest is kept for the next step.
fx carried(fx position, fx velocity, fx dt, fx *remainder) {
  const int64_t exact = (int64_t)velocity * dt + *remainder;
  const int64_t move = (exact + 32768) >> 16;  // round half up: the rest stays in -2^15..2^15
  *remainder = (fx)(exact - move * 65536);
  const int64_t moved = (int64_t)position + move;
  return moved > kMaxCoordinate ? kMaxCoordinate : moved < -kMaxCoordinate ? -kMaxCoordinate : (fx)moved;
}

}  // namespace

void carry_plant(vec3 surface_velocity, fx dt, PlantState *plant) {
  if (surface_velocity == kZero3) return;
  vec3 &p = plant->point, &r = plant->carry_remainder;
  p = {carried(p.x, surface_velocity.x, dt, &r.x), carried(p.y, surface_velocity.y, dt, &r.y),
       carried(p.z, surface_velocity.z, dt, &r.z)};
}

void fade_plantedness(fx step, PlantState *plant) {
  plant->plantedness = plant->planted ? kOne : move_toward(plant->plantedness, 0, step);
}

}  // namespace mfp::core

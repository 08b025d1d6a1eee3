// The golden scenario "feet": one biped with every 2.0 limb setting on, over what they are for: a
// 20 degree ramp (soles on slopes), stairs (smoothing), a grate of 3 cm slots (sphere casts) and a
// platform moving at 1 m/s (moving ground, speed release).
#include <math.h>

#include <memory>

#include "scenario_kit.h"
#include "scenarios.h"

namespace trace {
namespace {

constexpr double kPlatformSpeed = 1.0;  // m/s, along +x, across the walk
constexpr double kDt = 1092 / 65536.0;  // the inputs' dt (empty_input): 1/60 s in Q16.16

void tune_feet(mfp_limb_def *d) {
  d->foot_radius = f(0.03);
  d->height_smoothing_time = f(0.1);
  d->rotation_smoothing_time = f(0.1);
  d->sole_on_slope = 1;
  d->disable_plant_speed = f(1.5);
  d->transition_curve = 1;
}

// Along +z from z = -3: flat; a 20 degree ramp (triangles) over z 1..4; flat; four 15 cm stairs;
// flat; a grate over z 7..8.5 (2 cm bars, 3 cm slots, a floor 0.5 m below); flat; the moving
// platform over z 9.5..11.5; flat. The platform is added first, so it is shape 0. False when a
// ground call fails.
bool feet_course(mfp_ground *g) {
  const double top = 3 * tan(20 * M_PI / 180), high = top + 0.6;
  // 40 m wide, so it stays under the walk for the whole run at 1 m/s.
  box(g, -30, 10, high - 0.3, high, 9.5, 11.5);
  bool ok = mfp_ground_set_velocity(g, 0, v3(kPlatformSpeed, 0, 0)) == MFP_OK;
  box(g, -2, 2, -1, 0, -3, 1);
  ok = ok && quad(g, v3(-2, 0, 1), v3(2, 0, 1), v3(2, top, 4), v3(-2, top, 4));
  box(g, -2, 2, top - 1, top, 4, 5);
  for (int s = 0; s < 4; ++s) box(g, -2, 2, top - 1, top + 0.15 * (s + 1), 5 + 0.3 * s, 5 + 0.3 * (s + 1));
  box(g, -2, 2, high - 1, high, 6.2, 7);
  for (int b = 0; b < 30; ++b) box(g, -2, 2, high - 0.05, high, 7 + 0.05 * b, 7 + 0.05 * b + 0.02);
  box(g, -2, 2, high - 1.5, high - 0.5, 7, 8.5);  // under the grate
  box(g, -2, 2, high - 1, high, 8.5, 9.5);
  box(g, -2, 2, high - 1, high, 11.5, 16);
  return ok;
}

Scenario feet() {
  Scenario s;
  s.name = "feet";
  s.frames = 1050;  // z -1 to 13 at 0.8 m/s
  mfp_ground_create(nullptr, &s.ground);
  if (!feet_course(s.ground)) *s.failure = "building the course failed (mfp_ground_set_velocity?)";
  s.characters.push_back(character(2, tune_feet));
  auto walk_inputs = walking({Gait{}}, s.ground);
  mfp_ground *ground = s.ground;
  std::shared_ptr<const char *> failure = s.failure;
  // The engine's side of a moving platform: before each frame after the first it moves the
  // shape by v * dt, as the velocity it reports says.
  s.inputs = [walk_inputs, ground, failure](int frame, std::vector<mfp_frame_input> *inputs) {
    if (frame > 0 && mfp_ground_move_shape(ground, 0, v3(kPlatformSpeed * kDt, 0, 0)) != MFP_OK)
      *failure = "mfp_ground_move_shape failed";
    walk_inputs(frame, inputs);
  };
  return s;
}

}  // namespace

GoldenScenario feet_scenario() { return {"feet", feet}; }

}  // namespace trace

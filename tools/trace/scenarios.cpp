#include "scenarios.h"

#include <math.h>

#include "scenario_kit.h"
#include "trace_io.h"

namespace trace {
namespace {

// Flat, a 15 degree ramp, stairs, a gap, a bumpy heightfield, flat again.
mfp_ground *terrain_course() {
  mfp_ground *g = nullptr;
  mfp_ground_create(nullptr, &g);
  box(g, -2, 2, -1, 0, -3, 4);
  const double top = 3 * tan(15 * M_PI / 180);  // the ramp rises over z 4..7
  quad(g, v3(-2, 0, 4), v3(2, 0, 4), v3(2, top, 7), v3(-2, top, 7));
  box(g, -2, 2, top - 1, top, 7, 8);
  for (int s = 0; s < 4; ++s) box(g, -2, 2, top - 1, top + 0.15 * (s + 1), 8 + 0.3 * s, 8 + 0.3 * (s + 1));
  const double high = top + 0.6;
  box(g, -2, 2, high - 1, high, 9.2, 12);  // then a gap to 12.6
  enum { kCols = 17, kRows = 23 };
  static mfp_fixed heights[kCols * kRows];
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) heights[r * kCols + c] = f(0.05 * sin(c * 1.3) * cos(r * 0.9));
  mfp_ground_add_heightfield(g, v3(-2, high, 12.6), f(0.25), kCols, kRows, heights, 0);
  box(g, -2, 2, high - 1, high, 18.1, 30);
  return g;
}

void tune_solve(mfp_limb_def *d) {
  d->solve_leg = 1;
  d->leg_soften = f(0.5);
}

Scenario terrain() {
  Scenario s;
  s.name = "terrain";
  s.frames = 1800;
  s.ground = terrain_course();
  s.characters.push_back(character(2));
  s.inputs = walking({Gait{}}, s.ground);
  return s;
}

Scenario planting() {
  Scenario s;
  s.name = "planting";
  s.frames = 1200;
  s.ground = terrain_course();
  s.characters.push_back(character(2));
  Gait g;
  g.speed = 1.4, g.slide = 0.5, g.yaw_amp = 35;
  s.inputs = walking({g}, s.ground);
  return s;
}

Scenario pelvis() {
  Scenario s;
  s.name = "pelvis";
  s.frames = 1200;
  mfp_ground_create(nullptr, &s.ground);
  box(s.ground, -2, 0.05, -1, 0, -3, 3);
  box(s.ground, 0.4, 2, -1, 0, -3, 3);
  box(s.ground, 0.05, 0.4, -1, -0.25, -3, 3);      // a dip under the right foot
  box(s.ground, -0.4, -0.05, 0, 0.12, -0.5, 0.5);  // a block under the left foot
  CharacterSetup c = character(2);
  c.pelvis.adjust_vertically = 1;
  c.limbs[0].extra_ray_distance = c.limbs[1].extra_ray_distance = f(0.4);
  c.limbs[0].auto_extra_ray_distance = c.limbs[1].auto_extra_ray_distance = 0;
  s.characters.push_back(c);
  s.inputs = [](int frame, std::vector<mfp_frame_input> *inputs) {
    const double t = frame / 60.0;
    mfp_frame_input in = empty_input();
    for (int l = 0; l < 2; ++l) {
      const double x = l ? 0.2 : -0.2, z = 0.2 * sin(2 * M_PI * t / 8 + l);
      in.limbs[l].foot_position = v3(x, 0.08, z);
      in.limbs[l].foot_rotation = yaw(10 * sin(t));
      in.limbs[l].knee_position = v3(x, 0.5, z + 0.05);
      in.limbs[l].hip_position = v3(x * 0.6, 0.9 + 0.08 * sin(2 * M_PI * t / 3), 0);
    }
    (*inputs)[0] = in;
  };
  s.calls = [](int frame, std::vector<Call> *calls) {
    mfp_pelvis_def p;
    mfp_pelvis_def_default(&p);
    if (frame == 300) p.adjust_vertically = 0;
    else if (frame == 600) p.adjust_vertically = 1, p.damp = 1;
    else if (frame == 900) p.adjust_vertically = 1, p.max_leg_length = f(0.8), p.min_leg_length = f(0.5);
    else return;
    Call c{TRACE_OP_SET_PELVIS_DEF, 0};
    c.pelvis_def = p;
    calls->push_back(c);
  };
  return s;
}

Scenario quadruped() {
  Scenario s;
  s.name = "quadruped";
  s.frames = 1200;
  s.ground = terrain_course();
  s.characters.push_back(character(4));
  Gait g;
  g.limbs = 4, g.speed = 0.7;
  s.inputs = walking({g}, s.ground);
  return s;
}

void tune_climb(mfp_limb_def *d) {
  d->up = v3(-1, 0, 0);
  d->forward = v3(0, 1, 0);
  d->auto_extra_ray_distance = 0;
  d->extra_ray_distance = f(0.05);
}

Scenario wall_climb() {
  Scenario s;
  s.name = "wall_climb";
  s.frames = 1000;
  mfp_ground_create(nullptr, &s.ground);
  box(s.ground, 1, 2, -1, 30, -3, 3);
  s.characters.push_back(character(4, tune_climb));
  s.inputs = [](int frame, std::vector<mfp_frame_input> *inputs) {
    static const double kOffsets[4] = {0, 0.5, 0.25, 0.75};
    const double t = frame / 60.0, speed = 0.3, period = 1.6, stride = speed * period / 2;
    const double y = 1 + speed * t;
    mfp_frame_input in = empty_input();
    in.root_position = v3(0.6, y, 0);
    for (int l = 0; l < 4; ++l) {
      double p = fmod(t / period + kOffsets[l], 1.0), local, off = 0;
      if (p < 0.5) {
        local = stride / 2 - stride * 2 * p;
      } else {
        double q = 2 * p - 1;
        local = -stride / 2 + stride * q;
        off = 0.3 * q * (1 - q);  // away from the wall while it reaches
      }
      const double z = l % 2 ? 0.15 : -0.15, reach = l < 2 ? -0.4 : 0.4;
      mfp_limb_pose &pose = in.limbs[l];
      pose.foot_position = v3(0.92 - off, y + reach + local, z);
      pose.foot_rotation = kIdentity;
      pose.knee_position = v3(0.75 - off, y + reach / 2 + local, z);
      pose.hip_position = v3(0.6, y + reach / 4, z);
    }
    (*inputs)[0] = in;
  };
  s.calls = [](int frame, std::vector<Call> *calls) {
    if (frame != 500) return;
    for (int l = 0; l < 4; ++l) {  // the wall's normal as the climber sees it tilts mid-climb
      Call c{TRACE_OP_SET_LIMB_DEF, 0};
      c.limb_def = limb_def(l);
      tune_climb(&c.limb_def);
      c.limb_def.up = v3(-1, 0.1, 0.05);
      calls->push_back(c);
    }
  };
  return s;
}

Scenario leg_solve() {
  Scenario s;
  s.name = "leg_solve";
  s.frames = 1200;
  s.ground = terrain_course();
  CharacterSetup c = character(2, tune_solve);
  c.pelvis.adjust_vertically = 1;
  c.pelvis.damp = 1;
  c.pelvis.max_leg_length = f(0.85);
  s.characters.push_back(c);
  s.inputs = walking({Gait{}}, s.ground);
  return s;
}

Scenario retune() {
  Scenario s;
  s.name = "retune";
  s.frames = 1200;
  s.ground = terrain_course();
  box(s.ground, -2, 2, 0, 0.1, 1, 2.5, 3);  // a mat on layer 3
  s.characters.push_back(character(2));
  s.inputs = walking({Gait{}}, s.ground);
  s.calls = [](int frame, std::vector<Call> *calls) {
    Call c{0, 0};
    switch (frame) {
      case 60: c.op = TRACE_OP_SET_LAYER_MASK, c.value = (int32_t) ~(1u << 3); break;
      case 200: c.op = TRACE_OP_SET_LIMB_ACTIVE, c.limb = 1, c.value = 0; break;
      case 260: c.op = TRACE_OP_SET_LIMB_ACTIVE, c.limb = 1, c.value = 1; break;
      case 300: c.op = TRACE_OP_SET_LAYER_MASK, c.value = -1; break;
      case 350: c.op = TRACE_OP_SAVE_STATE; break;
      case 362: c.op = TRACE_OP_LOAD_STATE; break;  // a rollback of 12 frames
      case 400: c.op = TRACE_OP_DISABLE_PLANT, c.limb = 0, c.value = f(2); break;
      case 500: c.op = TRACE_OP_ENABLE_PLANT, c.limb = 0, c.value = f(1); break;
      case 550: c.op = TRACE_OP_SET_PLANT_BLEND, c.limb = 1, c.value = f(0.5); break;
      case 600:
      case 700:
        c.op = TRACE_OP_SET_LIMB_DEF;
        c.limb_def = limb_def(0);
        c.limb_def.foot_height = f(0.08);
        c.limb_def.auto_extra_ray_distance = frame == 700;
        c.limb_def.extra_ray_distance = f(0.2);
        c.limb_def.foot_rotation_limit = f(30);
        break;
      case 800:
        c.op = TRACE_OP_SET_PELVIS_DEF;
        mfp_pelvis_def_default(&c.pelvis_def);
        c.pelvis_def.adjust_vertically = 1;
        break;
      case 900: c.op = TRACE_OP_SAVE_STATE; break;
      case 950: c.op = TRACE_OP_LOAD_STATE; break;
      default: return;
    }
    calls->push_back(c);
  };
  return s;
}

Scenario crowd() {
  Scenario s;
  s.name = "crowd";
  s.frames = 600;
  s.ground = terrain_course();
  std::vector<Gait> gaits;
  for (int i = 0; i < 6; ++i) {
    CharacterSetup c = character(i < 4 ? 2 : 4, i % 2 ? tune_solve : nullptr);
    c.pelvis.adjust_vertically = i % 3 == 0;
    s.characters.push_back(c);
    Gait g;
    g.limbs = i < 4 ? 2 : 4;
    g.x = -1.5 + 0.6 * i, g.speed = 0.6 + 0.1 * i, g.phase = 0.17 * i, g.slide = 0.1 * (i % 3);
    gaits.push_back(g);
  }
  s.inputs = walking(gaits, s.ground);
  s.step_many = [](int frame) { return frame % 50 != 49; };
  return s;
}

Scenario hostile() {
  Scenario s;
  s.name = "hostile";
  s.frames = 800;
  s.hostile = true;
  s.ground = terrain_course();
  s.characters.push_back(character(2));
  s.inputs = walking({Gait{}}, s.ground);
  return s;
}

}  // namespace

std::vector<GoldenScenario> golden_scenarios() {
  return {{"terrain", terrain},     {"planting", planting},   {"pelvis", pelvis},
          {"quadruped", quadruped}, {"wall_climb", wall_climb}, {"leg_solve", leg_solve},
          {"retune", retune},       {"crowd", crowd},         {"hostile", hostile},
          feet_scenario(),          body_scenario()};
}

}  // namespace trace

// Small builders the simulator's tests share.
#pragma once

#include "../tools/mfp-sim/scenario.h"
#include "mfp.h"

inline mfp_fixed fx(double v) { return mfp_fixed_from_double(v); }
inline mfp_vec3 v3(double x, double y, double z) { return {fx(x), fx(y), fx(z)}; }

// A character with limbs 0 .. limbs - 1 (feet, then hands), every one and
// the pelvis at its defaults.
inline sim::CharacterSpec character(const char *name, sim::GaitKind gait, int limbs) {
  sim::CharacterSpec c;
  c.name = name;
  c.gait.kind = gait;
  mfp_pelvis_def_default(&c.pelvis);
  for (int l = 0; l < limbs; ++l) {
    mfp_limb_def def;
    mfp_limb_def_default(&def, l);
    c.limbs.push_back(def);
  }
  return c;
}

// A biped with every limb at its defaults.
inline sim::CharacterSpec biped(const char *name, sim::GaitKind gait) { return character(name, gait, 2); }

// A scenario of `frames` frames whose ground is one plane through the origin, normal to `normal`.
inline sim::Scenario one_plane(const char *name, int32_t frames, mfp_vec3 normal) {
  sim::Scenario s;
  s.name = name;
  s.frames = frames;
  sim::Shape plane;
  plane.kind = sim::ShapeKind::kPlane;
  plane.vector = normal;
  s.ground.push_back(plane);
  return s;
}

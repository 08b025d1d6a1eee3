// Small builders the simulator's tests share.
#pragma once

#include "../tools/mfp-sim/scenario.h"
#include "mfp.h"

inline mfp_fixed fx(double v) { return mfp_fixed_from_double(v); }
inline mfp_vec3 v3(double x, double y, double z) { return {fx(x), fx(y), fx(z)}; }

// A biped with every limb at its defaults.
inline sim::CharacterSpec biped(const char *name, sim::GaitKind gait) {
  sim::CharacterSpec c;
  c.name = name;
  c.gait.kind = gait;
  mfp_pelvis_def_default(&c.pelvis);
  for (int l = 0; l < 2; ++l) {
    mfp_limb_def def;
    mfp_limb_def_default(&def, l);
    c.limbs.push_back(def);
  }
  return c;
}

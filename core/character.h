// A character: its limbs' definitions and run-time state, and the debug rays
// of its last step. Plain data; it owns no memory.
#pragma once

#include "debug_rays.h"
#include "limb_config.h"
#include "limb_state.h"
#include "pelvis_config.h"

namespace mfp::core {

// Three rays per limb, three more from the plant while planted (DESIGN §3.3).
constexpr int kMaxRaysPerLimb = 6;
constexpr int kMaxRaysPerCharacter = kLimbCount * kMaxRaysPerLimb;

struct Character {
  uint32_t layer_mask;
  PelvisSettings pelvis;
  vec3 pelvis_offset;           // applied, along the deciding leg's up
  bool present[kLimbCount];     // indexed by limb id
  LimbConfig config[kLimbCount];
  LimbState state[kLimbCount];
  int32_t debug_ray_count;
  DebugRay debug_rays[kMaxRaysPerCharacter];
};

// limb_count validated definitions with unique ids.
Character make_character(uint32_t layer_mask, const PelvisSettings &pelvis, const LimbSettings *limbs,
                         int limb_count);

}  // namespace mfp::core

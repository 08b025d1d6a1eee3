#include "character.h"

namespace mfp::core {

Character make_character(uint32_t layer_mask, const PelvisSettings &pelvis, const LimbSettings *limbs,
                         int limb_count) {
  Character ch = {};
  ch.layer_mask = layer_mask;
  ch.pelvis = pelvis;
  for (int i = 0; i < limb_count; ++i) {
    int id = limbs[i].limb;
    ch.present[id] = true;
    ch.config[id] = make_limb_config(limbs[i]);
    ch.state[id] = initial_limb_state(limbs[i].plant_foot);
  }
  return ch;
}

}  // namespace mfp::core

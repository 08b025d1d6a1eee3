#include "limb_state.h"

namespace mfp::core {

LimbState initial_limb_state(bool plant_foot) {
  LimbState s = {};
  s.active = true;
  s.plant_blend_weight = plant_foot ? kOne : 0;
  s.plant_blend_target = s.plant_blend_weight;
  s.target.rotation = kIdentity;
  s.plant.held.rotation = kIdentity;
  return s;
}

}  // namespace mfp::core

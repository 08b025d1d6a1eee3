#include "limb_config.h"

#include "math/trig.h"

namespace mfp::core {

LimbConfig make_limb_config(const LimbSettings &settings) {
  LimbConfig c;
  c.settings = settings;
  c.forward = {0, 0, kOne};
  c.up = {0, kOne, 0};
  normalize(settings.forward, &c.forward);
  normalize(settings.up, &c.up);
  c.tan_rotation_limit = tan_deg(settings.foot_rotation_limit);
  c.cos_release_angle = cos_deg(settings.disable_plant_angle);
  return c;
}

}  // namespace mfp::core

#include "smoothing.h"

#include "transition.h"

namespace mfp::core {

FootTarget smoothed_target(const LimbConfig &config, const FootTarget &last, const FootTarget &placed, fx dt) {
  const LimbSettings &s = config.settings;
  FootTarget t = placed;
  if (s.height_smoothing_time > 0) {
    const vec3 up = config.up;
    const fx offset = dot(sub(last.position, placed.position), up);
    const fx closed = mul_sat(offset, transition_step(dt, s.height_smoothing_time));
    const vec3 remaining = scale(up, sub_sat(offset, closed));
    t.position = add(placed.position, remaining);
    t.toe_point = add(placed.toe_point, remaining);  // the knee hint moves with the ankle
  }
  if (s.rotation_smoothing_time > 0)
    t.rotation = nlerp(last.rotation, placed.rotation, transition_step(dt, s.rotation_smoothing_time));
  return t;
}

}  // namespace mfp::core

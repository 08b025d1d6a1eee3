// Where a foot goes and how it is turned: the unplanted placement, the
// planted one, and their blend all take this form.
#pragma once

#include "math/quat.h"

namespace mfp::core {

struct FootTarget {
  vec3 position;   // the ankle
  quat rotation;   // the foot, world space
  vec3 toe_point;  // where the knee hint starts (docs/DESIGN.md, "Knee hint")
};

// a at t = 0, b at t = 1 (both exactly).
inline FootTarget blend(const FootTarget &a, const FootTarget &b, fx t) {
  if (t <= 0) return a;
  if (t >= kOne) return b;
  return FootTarget{lerp(a.position, b.position, t), nlerp(a.rotation, b.rotation, t),
                    lerp(a.toe_point, b.toe_point, t)};
}

}  // namespace mfp::core

// docs/DESIGN.md, "Knee hint": the knee (or elbow) hint, in front of the knee in the
// leg's plane: toe contact + calf vector (K - F) + Q * hint_offset.
#pragma once

#include "math/quat.h"

namespace mfp::core {

// offset is Q * hint_offset, the same for a limb's FK and placed hints, so it is rotated once.
inline vec3 knee_hint(vec3 toe_point, vec3 fk_knee, vec3 fk_foot, vec3 offset) {
  return add(add(toe_point, sub(fk_knee, fk_foot)), offset);
}

}  // namespace mfp::core

// The pelvis adjustment's definition (DESIGN §3.9). Stored and read back
// now; the adjustment itself arrives with planting.
#pragma once

#include "math/fixed.h"

namespace mfp::core {

struct PelvisSettings {
  bool adjust_vertically;
  bool damp;
  fx max_leg_length;
  fx min_leg_length;
  fx adjust_speed;  // m/s
};

}  // namespace mfp::core

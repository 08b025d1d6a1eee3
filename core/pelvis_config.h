// The pelvis adjustment's settings, as mfp_pelvis_def gives them (docs/DESIGN.md, "Pelvis"):
// what pelvis.cpp's target and approach read, and what the state saves.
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

// The pelvis adjustment's and body alignment's settings, as mfp_pelvis_def gives them
// (docs/DESIGN.md, "Pelvis"): what pelvis.cpp and body_align.cpp read, and what the state saves.
#pragma once

#include "math/fixed.h"

namespace mfp::core {

struct PelvisSettings {
  bool adjust_vertically;
  bool damp;
  fx max_leg_length;
  fx min_leg_length;
  fx adjust_speed;  // m/s
  // 2.0: the defaults (0, 0.15 s, off, 90 deg/s, 30 deg) reproduce 1.x.
  fx max_offset;    // m, 0: no cap
  fx damp_time;     // s, 0: no ease
  bool align_body;
  fx align_speed;   // deg/s, 0..3600
  fx align_limit;   // deg, 0..90
};

// The defaults of the 2.0 fields.
constexpr fx kDefaultDampTime = 9830;  // 0.15 s: 1.x's fixed ease time
constexpr fx kDefaultAlignSpeed = 90 * 65536;
constexpr fx kDefaultAlignLimit = 30 * 65536;
constexpr fx kMaxAlignSpeed = 3600 * 65536;
constexpr fx kMaxAlignLimit = 90 * 65536;

}  // namespace mfp::core

// Whether limb and pelvis settings are within their documented ranges: used
// when the C layer takes a definition and when a saved state is loaded.
#pragma once

#include "limb_config.h"
#include "pelvis_config.h"

namespace mfp::core {

enum class SettingsCheck {
  kOk,
  kInvalid,     // not a valid value of its kind (a zero direction)
  kOutOfRange,  // a number outside its range
};

SettingsCheck check_limb_settings(const LimbSettings &s);
SettingsCheck check_pelvis_settings(const PelvisSettings &s);

}  // namespace mfp::core

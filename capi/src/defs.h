// Limb and pelvis definitions: defaults, validation and conversion between
// the C structs and the core's settings.
#pragma once

#include "mfp.h"

#include "limb_config.h"
#include "pelvis_config.h"
#include "settings_check.h"

namespace mfp::core {

// MFP_OK when def is complete and in range (struct_size, ids, flags, ranges); then *full is
// def as this library's struct (the fields past its struct_size at their defaults).
mfp_status to_status(SettingsCheck c);
mfp_status check_limb_def(const mfp_limb_def *def, mfp_limb_def *full);
mfp_status check_pelvis_def(const mfp_pelvis_def *def, mfp_pelvis_def *full);

// The library's own structs with every default (this library's sizeof; the exported
// *_default functions write their 2.0 part).
mfp_limb_def full_limb_defaults(int32_t limb);
mfp_pelvis_def full_pelvis_defaults();

// def must have passed its check.
LimbSettings to_core(const mfp_limb_def &def);
PelvisSettings to_core(const mfp_pelvis_def &def);
mfp_limb_def to_c(const LimbSettings &s);
mfp_pelvis_def to_c(const PelvisSettings &s);

inline bool is_limb_id(int32_t limb) { return limb >= 0 && limb < MFP_LIMB_COUNT; }

}  // namespace mfp::core

// A per-frame trace of a run (mfp-sim --csv FILE).
//
// A header row, then one row per frame, per character, per present limb
// (the limbs in the character's definition, by limb id), frame-major:
//
//   frame,time,character,limb,fk_x,fk_y,fk_z,ik_x,ik_y,ik_z,
//   contact_x,contact_y,contact_z,ik_weight,plant_weight,grounded,planted,
//   pelvis_offset_y,sole_sink,sole_gap,pop,stretched,skate,flags
//
// - frame: 0-based step; time: frame * dt in seconds (the gait's time);
// - character: index in the scenario; limb: left_foot, right_foot,
//   left_hand or right_hand;
// - positions in metres, weights 0..1, with six decimals: enough for every
//   Q16.16 value to read back exactly (mfp_fixed_from_double);
// - grounded, planted: 0/1 (MFP_FLAG_GROUNDED, MFP_FLAG_PLANTED); flags: all
//   of the limb's MFP_FLAG_* bits;
// - sole_sink, sole_gap (m, empty when not measured), pop (m/s), stretched
//   (0/1), skate (m): the limb-frame's measures (measures.h).
#pragma once

#include <string>

#include "run.h"
#include "scenario.h"

namespace sim {

// False with a message in *error (if not NULL) when the record does not
// match the scenario or the file cannot be written.
bool write_csv(const Scenario &s, const RunRecord &r, const char *path, std::string *error);

}  // namespace sim

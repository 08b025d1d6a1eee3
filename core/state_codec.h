// A character's state as bytes (docs/DESIGN.md, "Saved state": rollback netcode): everything
// that affects future steps, i.e. the definitions, the switches and every
// limb's and the pelvis's run-time values, but not the last step's debug
// rays. The format is described in capi/STATE_FORMAT.md: versioned,
// little-endian, field by field, with an XXH64 checksum.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "character.h"

namespace mfp::core {

constexpr uint32_t kStateMagic = 0x5350464Du;  // "MFPS" in file order
constexpr uint16_t kStateVersion = 2;  // 2.0: the 2.0 limb and pelvis settings, the last FK ankle, the body rotation
constexpr size_t kStateHeaderSize = 12;        // magic, version, reserved, payload size
constexpr size_t kStateChecksumSize = 8;
// A four-limb character: 12 + 64 + 4 * 290 + 8 (tests check it).
constexpr size_t kMaxStateSize = 1244;

// A function of the character's limb count alone.
size_t state_size(const Character &ch);

// Writes exactly state_size(ch) bytes; returns their checksum, the last 8 of them.
uint64_t write_state(const Character &ch, uint8_t *out);

// A state as read against the character it is for (current): the character's values and each
// present limb's settings and run-time values. What is derived from the settings (limb_config.h,
// body_align.h) is not made here: where a definition is current's, byte for byte, current may
// keep what it derived from it (character_restore.h).
struct LoadedCharacter {
  uint32_t layer_mask;                 // the layers its rays see
  PelvisSettings pelvis;               // as saved, even when kept
  vec3 pelvis_offset;                  // applied
  quat body_rotation;                  // applied
  bool present[kLimbCount];            // indexed by limb id
  LimbSettings settings[kLimbCount];   // indexed by limb id; meaningful when present and not kept
  LimbState state[kLimbCount];         // indexed by limb id; meaningful when present
  bool pelvis_kept;                    // pelvis is current's
  bool settings_kept[kLimbCount];      // limb id's settings are current's (settings[id] is not written)
};

// False for anything malformed: bad magic, version or reserved field, a size
// that disagrees with the payload (truncated or extra bytes), a bad
// checksum, a flag byte other than 0/1, settings out of range, run-time
// values out of range. *out is the state on success, and anything on failure.
// (A definition that is current's is in range: it was checked when set.)
bool read_state(const uint8_t *data, size_t size, const Character &current, LoadedCharacter *out);

// The checksum of the state's bytes: equal on every platform for equal
// states, for desync detection.
uint64_t state_hash(const Character &ch);

}  // namespace mfp::core

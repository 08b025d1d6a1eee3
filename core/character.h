// A character: its limbs' definitions and run-time state, and the debug rays
// of its last step.
//
// Two forms. CharacterImage is the whole character by value, with room for all
// four limbs: what a definition or a loaded state produces. Character is what
// steps: the same values with the limbs (only those present) and the debug
// rays (only when a limb draws them) in storage its owner provides, so a biped
// pays for two limbs. Copying a Character copies the view, not the limbs. It
// owns no memory: the C layer allocates the storage (storage_bytes) and hands
// it to place_character.
#pragma once

#include <stddef.h>

#include "body_align.h"
#include "debug_rays.h"
#include "limb_config.h"
#include "limb_state.h"
#include "pelvis_config.h"
#include "ray.h"

namespace mfp::core {

// Every ray a character's step can cast (kMaxRaysPerLimb: ray.h).
constexpr int kMaxRaysPerCharacter = kLimbCount * kMaxRaysPerLimb;

struct Limb {
  LimbConfig config;
  LimbState state;
};

struct CharacterImage {
  uint32_t layer_mask;
  PelvisSettings pelvis;
  vec3 pelvis_offset;        // applied, along the deciding leg's up
  quat body_rotation;        // applied (body_align.h); the identity unless align_body
  bool present[kLimbCount];  // indexed by limb id
  Limb limbs[kLimbCount];    // indexed by limb id; only present ones are meaningful
};

struct Character {
  uint32_t layer_mask;
  PelvisSettings pelvis;
  BodyAlignLimits align;       // derived from pelvis (set_pelvis keeps them together)
  vec3 pelvis_offset;          // applied, along the deciding leg's up
  quat body_rotation;          // applied (body_align.h); the identity unless align_body
  int8_t slot[kLimbCount];     // limb id -> index in limbs; -1: absent
  int32_t limb_count;
  Limb *limbs;                 // limb_count of them, in id order
  int32_t debug_ray_capacity;  // kMaxRaysPerLimb * limb_count when a limb draws them, else 0
  int32_t debug_ray_count;     // of the last step
  DebugRay *debug_rays;

  bool present(int id) const { return slot[id] >= 0; }
  LimbConfig &config(int id) { return limbs[slot[id]].config; }
  const LimbConfig &config(int id) const { return limbs[slot[id]].config; }
  LimbState &state(int id) { return limbs[slot[id]].state; }
  const LimbState &state(int id) const { return limbs[slot[id]].state; }
};

// limb_count validated definitions with unique ids.
CharacterImage make_character(uint32_t layer_mask, const PelvisSettings &pelvis, const LimbSettings *limbs,
                              int limb_count);

// The bytes of storage place_character needs for image (aligned for Limb).
size_t storage_bytes(const CharacterImage &image);
constexpr size_t kStorageAlign = alignof(Limb);

// Makes *out the character of image over storage (storage_bytes(image) of them, or more),
// with no debug rays yet.
void place_character(const CharacterImage &image, void *storage, Character *out);

// New pelvis settings (validated), with what is derived from them.
void set_pelvis(Character *ch, const PelvisSettings &pelvis);

// The character by value again.
CharacterImage image_of(const Character &ch);

}  // namespace mfp::core

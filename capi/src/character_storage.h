// A character's storage (its limbs and debug rays, sized to what it has) and the step scratch
// its context keeps for it, allocated, re-allocated and freed with the context's allocator.
#pragma once

#include "handles.h"
#include "state_codec.h"

namespace mfp::core {

// A new character of ctx with image's limbs, its storage in the handle's own allocation: one
// allocation. Null when the allocator fails. Not yet linked into ctx.
mfp_character *new_character(mfp_context *ctx, const CharacterImage &image);

// Makes ch's core the character of image, in new storage when the old is too small. False, and
// nothing changed, when the allocator fails. ch's debug rays are cleared.
bool replace_character(mfp_character *ch, const CharacterImage &image);

// Makes ch's core the character of a loaded state: in its own storage, keeping the derived
// values of unchanged definitions, when the limb set and the room for debug rays stay
// (character_restore.h), else as replace_character does. False, and nothing changed, when the
// allocator fails.
bool load_character(mfp_character *ch, const LoadedCharacter &loaded);

// Frees ch's storage and then ch.
void free_character(mfp_character *ch);

// Room in ctx's batch scratch for a step after its ray demand changes by ray_change (a
// character's limbs added or replaced): grown geometrically, never shrunk. False when the
// allocator fails; the old scratch is then kept.
bool reserve_for_rays(mfp_context *ctx, int32_t ray_change);

}  // namespace mfp::core

// A loaded state made a character's again (state_codec.h reads it against that character). A
// rollback loads every time it re-simulates, nearly always the limbs and definitions the
// character already holds: those keep their derived values (limb_config.h, body_align.h), a
// pure function of the settings, rather than rebuilding them with trigonometry.
#pragma once

#include "state_codec.h"

namespace mfp::core {

// Limb id's settings in loaded (a present limb): those of current, the character loaded was read
// against, where they are kept.
inline const LimbSettings &settings_of(const LoadedCharacter &loaded, const Character &current, int id) {
  return loaded.settings_kept[id] ? current.config(id).settings : loaded.settings[id];
}

// What a load takes as it is: the values besides the definitions and the limbs.
template <class CharacterOrImage>
void copy_values(const LoadedCharacter &loaded, CharacterOrImage *to) {
  to->layer_mask = loaded.layer_mask;
  to->pelvis_offset = loaded.pelvis_offset;
  to->body_rotation = loaded.body_rotation;
}

// Makes *ch, the character loaded was read against, the character of loaded when loaded fits
// ch's storage as it is laid out (the same limbs, and room for debug rays exactly when ch has
// it): what place_character would make of it there, keeping what is derived from each kept
// definition. False, and nothing changed, when it does not fit.
inline bool restore_in_place(const LoadedCharacter &loaded, Character *ch) {
  bool draws_debug_rays = false;
  for (int id = 0; id < kLimbCount; ++id) {
    if (loaded.present[id] != ch->present(id)) return false;
    if (loaded.present[id]) draws_debug_rays |= settings_of(loaded, *ch, id).debug_rays;
  }
  if (draws_debug_rays != (ch->debug_ray_capacity != 0)) return false;
  copy_values(loaded, ch);
  if (!loaded.pelvis_kept) set_pelvis(ch, loaded.pelvis);
  for (int id = 0; id < kLimbCount; ++id) {
    if (!loaded.present[id]) continue;
    Limb &limb = ch->limbs[ch->slot[id]];
    if (!loaded.settings_kept[id]) limb.config = make_limb_config(loaded.settings[id]);
    limb.state = loaded.state[id];
  }
  ch->debug_ray_count = 0;
  return true;
}

// The character of loaded by value, for a load that changes the limb set or the room for debug
// rays (it needs new storage anyway): each kept limb's config taken from current, the
// character loaded was read against, the others' made anew.
inline CharacterImage image_of(const LoadedCharacter &loaded, const Character &current) {
  CharacterImage image = {};
  copy_values(loaded, &image);
  image.pelvis = loaded.pelvis;
  for (int id = 0; id < kLimbCount; ++id) {
    if (!(image.present[id] = loaded.present[id])) continue;
    image.limbs[id].config =
        loaded.settings_kept[id] ? current.config(id) : make_limb_config(loaded.settings[id]);
    image.limbs[id].state = loaded.state[id];
  }
  return image;
}

}  // namespace mfp::core

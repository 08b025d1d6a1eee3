#include "character.h"

namespace mfp::core {
namespace {

int limb_count(const CharacterImage &image) {
  int count = 0;
  for (bool p : image.present) count += p ? 1 : 0;
  return count;
}

bool draws_debug_rays(const CharacterImage &image) {
  for (int id = 0; id < kLimbCount; ++id)
    if (image.present[id] && image.limbs[id].config.settings.debug_rays) return true;
  return false;
}

int debug_ray_capacity(const CharacterImage &image) {
  return draws_debug_rays(image) ? kMaxRaysPerLimb * limb_count(image) : 0;
}

// The debug rays follow the limbs; both are 4-byte aligned.
static_assert(sizeof(Limb) % alignof(DebugRay) == 0, "debug rays must stay aligned after the limbs");

}  // namespace

CharacterImage make_character(uint32_t layer_mask, const PelvisSettings &pelvis, const LimbSettings *limbs,
                              int limb_count) {
  CharacterImage image = {};
  image.layer_mask = layer_mask;
  image.pelvis = pelvis;
  image.body_rotation = kIdentity;
  for (int i = 0; i < limb_count; ++i) {
    const int id = limbs[i].limb;
    image.present[id] = true;
    image.limbs[id] = Limb{make_limb_config(limbs[i]), initial_limb_state(limbs[i].plant_foot)};
  }
  return image;
}

size_t storage_bytes(const CharacterImage &image) {
  return (size_t)limb_count(image) * sizeof(Limb) + (size_t)debug_ray_capacity(image) * sizeof(DebugRay);
}

void place_character(const CharacterImage &image, void *storage, Character *out) {
  Character ch = {};
  ch.layer_mask = image.layer_mask;
  set_pelvis(&ch, image.pelvis);
  ch.pelvis_offset = image.pelvis_offset;
  ch.body_rotation = image.body_rotation;
  ch.limbs = static_cast<Limb *>(storage);
  for (int id = 0; id < kLimbCount; ++id) {
    ch.slot[id] = -1;
    if (!image.present[id]) continue;
    ch.slot[id] = (int8_t)ch.limb_count;
    ch.limbs[ch.limb_count++] = image.limbs[id];
  }
  ch.debug_ray_capacity = debug_ray_capacity(image);
  ch.debug_rays = ch.debug_ray_capacity ? reinterpret_cast<DebugRay *>(ch.limbs + ch.limb_count) : nullptr;
  *out = ch;
}

void set_pelvis(Character *ch, const PelvisSettings &pelvis) {
  ch->pelvis = pelvis;
  ch->align = make_body_align_limits(pelvis);
}

CharacterImage image_of(const Character &ch) {
  CharacterImage image = {};
  image.layer_mask = ch.layer_mask;
  image.pelvis = ch.pelvis;
  image.pelvis_offset = ch.pelvis_offset;
  image.body_rotation = ch.body_rotation;
  for (int id = 0; id < kLimbCount; ++id) {
    if (!ch.present(id)) continue;
    image.present[id] = true;
    image.limbs[id] = ch.limbs[ch.slot[id]];
  }
  return image;
}

}  // namespace mfp::core

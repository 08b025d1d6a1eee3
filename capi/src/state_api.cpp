// Saving, loading and hashing a character's state (rollback netcode).
#include "character_storage.h"
#include "export.h"
#include "handles.h"
#include "state_codec.h"

using namespace mfp::core;

static_assert(kMaxStateSize == MFP_STATE_MAX_SIZE, "mfp.h and core/state_codec.h disagree");

MFP_EXPORT mfp_status mfp_save_state(const mfp_character *ch, void *buffer, size_t capacity, size_t *written) {
  if (!ch || !written) return MFP_ERR_NULL;
  if (in_open_step(ch)) return MFP_ERR_IN_STEP;
  const size_t size = state_size(ch->core);
  *written = size;
  if (!buffer) return MFP_OK;
  if (capacity < size) return MFP_ERR_BUFFER_TOO_SMALL;
  write_state(ch->core, (uint8_t *)buffer);
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_load_state(mfp_character *ch, const void *buffer, size_t size) {
  if (!ch || !buffer) return MFP_ERR_NULL;
  if (in_open_step(ch)) return MFP_ERR_IN_STEP;
  LoadedCharacter loaded;
  if (!read_state((const uint8_t *)buffer, size, ch->core, &loaded)) return MFP_ERR_BAD_STATE;
  // A state may bring more limbs (or debug rays) than the character had room for.
  int32_t limbs = 0;
  for (bool present : loaded.present) limbs += present ? 1 : 0;
  const int32_t ray_change = kMaxRaysPerLimb * (limbs - ch->core.limb_count);
  if (!reserve_for_rays(ch->context, ray_change) || !load_character(ch, loaded)) return MFP_ERR_NO_MEMORY;
  ch->context->ray_demand += ray_change;
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_state_hash(const mfp_character *ch, uint64_t *out) {
  if (!ch || !out) return MFP_ERR_NULL;
  *out = state_hash(ch->core);
  return MFP_OK;
}

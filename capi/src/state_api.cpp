// Saving, loading and hashing a character's state (rollback netcode).
#include "export.h"
#include "handles.h"
#include "state_codec.h"

using namespace mfp::core;

static_assert(kMaxStateSize == MFP_STATE_MAX_SIZE, "mfp.h and core/state_codec.h disagree");

MFP_EXPORT mfp_status mfp_save_state(const mfp_character *ch, void *buffer, size_t capacity, size_t *written) {
  if (!ch || !written) return MFP_ERR_NULL;
  const size_t size = state_size(ch->core);
  *written = size;
  if (!buffer) return MFP_OK;
  if (capacity < size) return MFP_ERR_BUFFER_TOO_SMALL;
  write_state(ch->core, (uint8_t *)buffer);
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_load_state(mfp_character *ch, const void *buffer, size_t size) {
  if (!ch || !buffer) return MFP_ERR_NULL;
  Character loaded;
  if (!read_state((const uint8_t *)buffer, size, &loaded)) return MFP_ERR_BAD_STATE;
  ch->core = loaded;
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_state_hash(const mfp_character *ch, uint64_t *out) {
  if (!ch || !out) return MFP_ERR_NULL;
  *out = state_hash(ch->core);
  return MFP_OK;
}

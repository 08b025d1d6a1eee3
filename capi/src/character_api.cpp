// Creating and destroying characters.
#include <new>
#include <string.h>

#include "batch.h"
#include "boundary.h"
#include "character_storage.h"
#include "defs.h"
#include "export.h"
#include "handles.h"
#include "struct_size.h"

using namespace mfp::core;

namespace {

mfp_character_def full_character_defaults() {
  mfp_character_def d;
  memset(&d, 0, sizeof d);
  d.struct_size = sizeof d;
  d.layer_mask = 0xFFFFFFFFu;
  return d;
}

}  // namespace

MFP_EXPORT void mfp_character_def_default(mfp_character_def *def) {
  if (def) write_defaults(full_character_defaults(), def);
}

namespace {

// A character definition, checked, as this library's structs (the caller's may be shorter).
struct FullCharacterDef {
  mfp_character_def def;
  mfp_pelvis_def pelvis;
  mfp_limb_def limbs[MFP_LIMB_COUNT];
};

mfp_status check_character_def(const mfp_character_def *in, FullCharacterDef *full) {
  if (!is_struct_size<mfp_character_def>(in->struct_size)) return MFP_ERR_STRUCT_SIZE;
  mfp_character_def room;
  const mfp_character_def *def = widened(in, &room, full_character_defaults());
  if (def->limb_count < 1 || def->limb_count > MFP_LIMB_COUNT) return MFP_ERR_RANGE;
  if (!def->limbs) return MFP_ERR_NULL;
  full->pelvis = full_pelvis_defaults();
  if (def->pelvis) {
    mfp_status s = check_pelvis_def(def->pelvis, &full->pelvis);
    if (s != MFP_OK) return s;
  }
  mfp_status s = check_struct_sizes(def->limbs, def->limb_count);
  if (s != MFP_OK) return s;
  bool seen[MFP_LIMB_COUNT] = {};
  for (int32_t i = 0; i < def->limb_count; ++i) {
    s = check_limb_def(element(def->limbs, i), &full->limbs[i]);
    if (s != MFP_OK) return s;
    if (seen[full->limbs[i].limb]) return MFP_ERR_INVALID_ARG;  // duplicate id
    seen[full->limbs[i].limb] = true;
  }
  full->def = *def;
  return MFP_OK;
}

}  // namespace

MFP_EXPORT mfp_status mfp_character_create(mfp_context *ctx, const mfp_character_def *def, mfp_character **out) {
  if (!ctx || !def || !out) return MFP_ERR_NULL;
  if (step_is_open(ctx)) return MFP_ERR_IN_STEP;
  FullCharacterDef full;
  mfp_status s = check_character_def(def, &full);
  if (s != MFP_OK) return s;
  const int32_t limb_count = full.def.limb_count;
  LimbSettings limbs[MFP_LIMB_COUNT];
  for (int32_t i = 0; i < limb_count; ++i) limbs[i] = to_core(full.limbs[i]);

  // Room to step every character of the context at once, so that stepping
  // never allocates; grown geometrically.
  if (ctx->character_count + 1 > ctx->batch_capacity) {
    const int32_t grown = ctx->batch_capacity * 2 > ctx->character_count + 1 ? ctx->batch_capacity * 2
                                                                               : ctx->character_count + 1;
    if (!reserve_batch(ctx, grown, ctx->ray_capacity)) return MFP_ERR_NO_MEMORY;
  }
  const int32_t rays = kMaxRaysPerLimb * limb_count;
  if (!reserve_for_rays(ctx, rays)) return MFP_ERR_NO_MEMORY;
  mfp_character *ch = new_character(ctx, make_character(full.def.layer_mask, to_core(full.pelvis), limbs, limb_count));
  if (!ch) return MFP_ERR_NO_MEMORY;
  ch->next = ctx->characters;
  ctx->character_count++;
  ctx->ray_demand += rays;
  if (ctx->characters) ctx->characters->prev = ch;
  ctx->characters = ch;
  *out = ch;
  return MFP_OK;
}

MFP_EXPORT void mfp_character_destroy(mfp_character *ch) {
  if (!ch || in_open_step(ch)) return;  // an open step holds it: it stays valid
  mfp_context *ctx = ch->context;
  if (ch->prev) ch->prev->next = ch->next;
  else ctx->characters = ch->next;
  if (ch->next) ch->next->prev = ch->prev;
  ctx->character_count--;
  ctx->ray_demand -= kMaxRaysPerLimb * ch->core.limb_count;
  free_character(ch);
}

// Contexts: the raycast callback, the allocator, and the characters they own.
#include <new>
#include <string.h>

#include "batch.h"
#include "boundary.h"
#include "character_storage.h"
#include "export.h"
#include "handles.h"
#include "struct_size.h"

using namespace mfp::core;

namespace {

mfp_context_def full_context_defaults() {
  mfp_context_def d;
  memset(&d, 0, sizeof d);
  d.struct_size = sizeof d;
  return d;
}

}  // namespace

MFP_EXPORT void mfp_context_def_default(mfp_context_def *def) {
  if (def) write_defaults(full_context_defaults(), def);
}

MFP_EXPORT mfp_status mfp_context_create(const mfp_context_def *in, mfp_context **out) {
  if (!in || !out) return MFP_ERR_NULL;
  if (!is_struct_size<mfp_context_def>(in->struct_size)) return MFP_ERR_STRUCT_SIZE;
  mfp_context_def room;
  const mfp_context_def *def = widened(in, &room, full_context_defaults());
  Allocator allocator;
  if (!to_core(def->allocator, &allocator)) return MFP_ERR_NULL;
  void *memory = allocator.alloc(sizeof(mfp_context), alignof(mfp_context), allocator.user);
  if (!memory) return MFP_ERR_NO_MEMORY;
  *out = new (memory) mfp_context{allocator, def->raycast, def->raycast_user, nullptr, 0, 0, 0, 0, nullptr, nullptr, nullptr, nullptr, 0, 0, 0, 0};
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_context_reserve(mfp_context *ctx, int32_t characters) {
  if (!ctx) return MFP_ERR_NULL;
  if (step_is_open(ctx)) return MFP_ERR_IN_STEP;
  if (characters < 0) return MFP_ERR_RANGE;
  // Characters of any size: four limbs each.
  const int64_t rays = (int64_t)characters * kMaxRaysPerCharacter;
  if (rays > INT32_MAX) return MFP_ERR_NO_MEMORY;
  return reserve_batch(ctx, characters, (int32_t)rays) ? MFP_OK : MFP_ERR_NO_MEMORY;
}

MFP_EXPORT void mfp_context_destroy(mfp_context *ctx) {
  if (!ctx || step_is_open(ctx)) return;  // an open step holds it: it stays valid
  Allocator allocator = ctx->allocator;
  for (mfp_character *ch = ctx->characters; ch;) {
    mfp_character *next = ch->next;
    free_character(ch);
    ch = next;
  }
  release_batch(ctx);
  allocator.free(ctx, sizeof(mfp_context), allocator.user);
}

#include "character_storage.h"

#include <new>

#include "batch.h"
#include "character_restore.h"

namespace mfp::core {
namespace {

// Where the storage starts in a handle's own allocation.
constexpr size_t kInlineOffset = (sizeof(mfp_character) + kStorageAlign - 1) / kStorageAlign * kStorageAlign;
static_assert(alignof(mfp_character) >= kStorageAlign, "the handle's alignment must serve its storage");

void *inline_storage(mfp_character *ch) { return reinterpret_cast<char *>(ch) + kInlineOffset; }

}  // namespace

mfp_character *new_character(mfp_context *ctx, const CharacterImage &image) {
  const Allocator &a = ctx->allocator;
  const size_t bytes = storage_bytes(image), block = kInlineOffset + bytes;
  void *memory = a.alloc(block, alignof(mfp_character), a.user);
  if (!memory) return nullptr;
  mfp_character *ch = new (memory) mfp_character{ctx, nullptr, nullptr, 0, 0, {}, block, nullptr, bytes};
  ch->storage = inline_storage(ch);
  place_character(image, ch->storage, &ch->core);
  return ch;
}

bool replace_character(mfp_character *ch, const CharacterImage &image) {
  const Allocator &a = ch->context->allocator;
  const size_t bytes = storage_bytes(image);
  if (bytes > ch->storage_size) {
    void *storage = a.alloc(bytes, kStorageAlign, a.user);
    if (!storage) return false;
    if (ch->storage != inline_storage(ch)) a.free(ch->storage, ch->storage_size, a.user);
    ch->storage = storage;
    ch->storage_size = bytes;
  }
  place_character(image, ch->storage, &ch->core);
  return true;
}

bool load_character(mfp_character *ch, const LoadedCharacter &loaded) {
  return restore_in_place(loaded, &ch->core) || replace_character(ch, image_of(loaded, ch->core));
}

void free_character(mfp_character *ch) {
  const Allocator &a = ch->context->allocator;
  if (ch->storage != inline_storage(ch)) a.free(ch->storage, ch->storage_size, a.user);
  a.free(ch, ch->block_size, a.user);
}

bool reserve_for_rays(mfp_context *ctx, int32_t ray_change) {
  const int32_t needed = ctx->ray_demand + ray_change;
  if (needed <= ctx->ray_capacity) return true;
  const int32_t grown = ctx->ray_capacity * 2 > needed ? ctx->ray_capacity * 2 : needed;
  return reserve_batch(ctx, ctx->batch_capacity, grown);
}

}  // namespace mfp::core

#include "batch.h"

#include <string.h>

#include <new>

#include "frame_convert.h"
#include "struct_size.h"

namespace mfp::core {
namespace {

// Where the slots' allocation puts each array for `capacity` characters: the slots first (at
// ctx->slots), then BatchExtras' arrays, each starting a page's size after the array before it
// (or, for a small batch, the size of an extra array). A parallel step's threads write the
// arrays' items in ranges, the last range of one array lying just before the first range of the
// next; a core's prefetcher runs ahead of what it reads, but not across a page, so the gap keeps
// one thread's prefetches from taking the next array's first cache lines from another thread.
struct SlotBlock {
  size_t first_ray, verdicts, marks, bytes;
};

constexpr size_t kPage = 4096;

size_t aligned(size_t at, size_t align) { return (at + align - 1) / align * align; }

SlotBlock slot_block(int32_t capacity) {
  const size_t n = (size_t)capacity;
  const size_t extra_bytes = sizeof(int32_t) * n, gap = extra_bytes < kPage ? extra_bytes : kPage;
  const auto apart = [gap](size_t end) { return aligned(end + gap, alignof(std::atomic<int32_t>)); };
  SlotBlock b;
  b.first_ray = apart(sizeof(mfp_batch_slot) * n);
  b.verdicts = apart(b.first_ray + extra_bytes);
  b.marks = apart(b.verdicts + extra_bytes);
  b.bytes = b.marks + sizeof(std::atomic<int32_t>) * n;
  return b;
}

static_assert(alignof(mfp_batch_slot) >= alignof(std::atomic<int32_t>), "the block is aligned for its slots");
static_assert(sizeof(std::atomic<int32_t>) == sizeof(int32_t) && alignof(std::atomic<int32_t>) >= alignof(int32_t),
              "the extra arrays share one size and alignment");

mfp_batch_slot *allocate_slots(const Allocator &a, int32_t capacity) {
  const SlotBlock b = slot_block(capacity);
  auto *block = static_cast<unsigned char *>(a.alloc(b.bytes, alignof(mfp_batch_slot), a.user));
  if (!block) return nullptr;
  auto *marks = reinterpret_cast<std::atomic<int32_t> *>(block + b.marks);
  for (int32_t i = 0; i < capacity; ++i) new (&marks[i]) std::atomic<int32_t>(0);
  return reinterpret_cast<mfp_batch_slot *>(block);
}

void free_slots(const Allocator &a, mfp_batch_slot *slots, int32_t capacity) {
  if (slots) a.free(slots, slot_block(capacity).bytes, a.user);
}

// The per-ray scratch: what the engine is asked and answers, and the geometry the hit checks
// keep. Allocated and freed together.
struct RayBuffers {
  mfp_ray *rays;
  mfp_hit *hits;
  CastRay *cast;
};

void free_ray_buffers(const Allocator &a, const RayBuffers &b, size_t count) {
  a.free_array(b.rays, count);
  a.free_array(b.hits, count);
  a.free_array(b.cast, count);
}

bool allocate_ray_buffers(const Allocator &a, size_t count, RayBuffers *out) {
  const RayBuffers b = {a.allocate_array<mfp_ray>(count), a.allocate_array<mfp_hit>(count),
                        a.allocate_array<CastRay>(count)};
  if (!b.rays || !b.hits || !b.cast) {
    free_ray_buffers(a, b, count);
    return false;
  }
  for (size_t r = 0; r < count; ++r) b.hits[r] = mfp_hit{};  // misses between steps (clear_hits)
  *out = b;
  return true;
}

}  // namespace

BatchExtras batch_extras(const mfp_context *ctx) {
  auto *block = reinterpret_cast<unsigned char *>(ctx->slots);
  const SlotBlock b = slot_block(ctx->batch_capacity);
  return BatchExtras{reinterpret_cast<int32_t *>(block + b.first_ray), reinterpret_cast<int32_t *>(block + b.verdicts),
                     reinterpret_cast<std::atomic<int32_t> *>(block + b.marks)};
}

// Scratch holds nothing between steps, so growing it need not copy, except the rays' geometry
// of an open two-phase step (a character outside it may load a state with more limbs, which
// grows the rays). The slots never grow while a step is open: only mfp_character_create and
// mfp_context_reserve grow them, and an open step refuses both.
bool reserve_batch(mfp_context *ctx, int32_t characters, int32_t rays) {
  const Allocator &a = ctx->allocator;
  if (characters > ctx->batch_capacity) {
    mfp_batch_slot *slots = allocate_slots(a, characters);
    if (!slots) return false;
    free_slots(a, ctx->slots, ctx->batch_capacity);
    ctx->slots = slots;
    ctx->batch_capacity = characters;
  }
  if (rays > ctx->ray_capacity) {
    RayBuffers grown;
    if (!allocate_ray_buffers(a, (size_t)rays, &grown)) return false;
    if (step_is_open(ctx)) memcpy(grown.cast, ctx->cast, sizeof *grown.cast * (size_t)ctx->open_ray_count);
    free_ray_buffers(a, RayBuffers{ctx->rays, ctx->hits, ctx->cast}, (size_t)ctx->ray_capacity);
    ctx->rays = grown.rays;
    ctx->hits = grown.hits;
    ctx->cast = grown.cast;
    ctx->ray_capacity = rays;
  }
  return true;
}

void release_batch(mfp_context *ctx) {
  const Allocator &a = ctx->allocator;
  free_slots(a, ctx->slots, ctx->batch_capacity);
  free_ray_buffers(a, RayBuffers{ctx->rays, ctx->hits, ctx->cast}, (size_t)ctx->ray_capacity);
  ctx->slots = nullptr;
  ctx->rays = nullptr;
  ctx->hits = nullptr;
  ctx->cast = nullptr;
  ctx->batch_capacity = 0;
  ctx->ray_capacity = 0;
}

int32_t begin_character(mfp_context *ctx, int32_t i, mfp_character *ch, const mfp_frame_input *input, int32_t first,
                        mfp_ray *rays) {
  mfp_batch_slot &slot = ctx->slots[i];
  slot.character = ch;
  to_core(ch->core, *input, &slot.input);
  Ray built[kMaxRaysPerCharacter];
  slot.scratch.cast = ctx->cast + first;  // within ray_capacity: the batch's characters are distinct
  begin_step(ch->core, slot.input, i, &slot.scratch, built);
  to_c(built, slot.scratch.ray_count, rays + first);
  return slot.scratch.ray_count;
}

void finish_character(mfp_context *ctx, int32_t i, int32_t first, const mfp_hit *hits, mfp_frame_output *output) {
  mfp_batch_slot &slot = ctx->slots[i];
  // Pointed again: the scratch may have moved since phase one (reserve_batch).
  slot.scratch.cast = ctx->cast + first;
  Hit checked[kMaxRaysPerCharacter];
  to_core(hits + first, slot.scratch.ray_count, checked);
  if (hits == ctx->hits) clear_hits(ctx, first, slot.scratch.ray_count);
  FrameOutput out;
  finish_step(&slot.character->core, slot.input, slot.scratch, checked, &out);
  to_c(out, output);
}

void clear_hits(mfp_context *ctx, int32_t first, int32_t count) {
  for (int32_t r = first; r < first + count; ++r) ctx->hits[r] = mfp_hit{};
}

int32_t begin_batch(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs, int32_t count) {
  // Every character's rays, in one array for one call.
  const BatchExtras extras = batch_extras(ctx);
  int32_t total = 0;
  for (int32_t i = 0; i < count; ++i) {
    extras.first_ray[i] = total;
    total += begin_character(ctx, i, chars[i], element(inputs, i), total, ctx->rays);
  }
  return total;
}

void finish_batch(mfp_context *ctx, const mfp_hit *hits, mfp_frame_output *outputs, int32_t count) {
  const int32_t *first_ray = batch_extras(ctx).first_ray;
  for (int32_t i = 0; i < count; ++i) finish_character(ctx, i, first_ray[i], hits, element(outputs, i));
}

}  // namespace mfp::core

#include "batch.h"

#include <string.h>

#include "frame_convert.h"
#include "struct_size.h"

namespace mfp::core {
namespace {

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
  *out = b;
  return true;
}

}  // namespace

// Scratch holds nothing between steps, so growing it need not copy, except the rays' geometry
// of an open two-phase step (a character outside it may load a state with more limbs, which
// grows the rays). The slots never grow while a step is open: only mfp_character_create and
// mfp_context_reserve grow them, and an open step refuses both.
bool reserve_batch(mfp_context *ctx, int32_t characters, int32_t rays) {
  const Allocator &a = ctx->allocator;
  if (characters > ctx->batch_capacity) {
    mfp_batch_slot *slots = a.allocate_array<mfp_batch_slot>((size_t)characters);
    if (!slots) return false;
    a.free_array(ctx->slots, (size_t)ctx->batch_capacity);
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
  a.free_array(ctx->slots, (size_t)ctx->batch_capacity);
  free_ray_buffers(a, RayBuffers{ctx->rays, ctx->hits, ctx->cast}, (size_t)ctx->ray_capacity);
  ctx->slots = nullptr;
  ctx->rays = nullptr;
  ctx->hits = nullptr;
  ctx->cast = nullptr;
  ctx->batch_capacity = 0;
  ctx->ray_capacity = 0;
}

int32_t begin_batch(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs, int32_t count) {
  // Every character's rays, in one array for one call.
  int32_t total = 0;
  for (int32_t i = 0; i < count; ++i) {
    mfp_batch_slot &slot = ctx->slots[i];
    slot.character = chars[i];
    to_core(chars[i]->core, *element(inputs, i), &slot.input);
    Ray rays[kMaxRaysPerCharacter];
    slot.scratch.cast = ctx->cast + total;  // within ray_capacity: the batch's characters are distinct
    begin_step(chars[i]->core, slot.input, i, &slot.scratch, rays);
    to_c(rays, slot.scratch.ray_count, ctx->rays + total);
    total += slot.scratch.ray_count;
  }
  return total;
}

void finish_batch(mfp_context *ctx, const mfp_hit *hits, mfp_frame_output *outputs, int32_t count) {
  int32_t first = 0;
  for (int32_t i = 0; i < count; ++i) {
    mfp_batch_slot &slot = ctx->slots[i];
    // Pointed again: the scratch may have moved since phase one (reserve_batch).
    slot.scratch.cast = ctx->cast + first;
    Hit checked[kMaxRaysPerCharacter];
    to_core(hits + first, slot.scratch.ray_count, checked);
    first += slot.scratch.ray_count;
    FrameOutput output;
    finish_step(&slot.character->core, slot.input, slot.scratch, checked, &output);
    to_c(output, element(outputs, i));
  }
}

}  // namespace mfp::core

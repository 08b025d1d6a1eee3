#include "batch.h"

#include "frame_convert.h"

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

// Scratch holds nothing between steps, so growing it need not copy.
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

mfp_status step_batch(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                      mfp_frame_output *outputs, int32_t count) {
  // Every character's rays, in one array for one call.
  int32_t total = 0;
  for (int32_t i = 0; i < count; ++i) {
    mfp_batch_slot &slot = ctx->slots[i];
    to_core(chars[i]->core, inputs[i], &slot.input);
    Ray rays[kMaxRaysPerCharacter];
    slot.scratch.cast = ctx->cast + total;  // within ray_capacity: the batch's characters are distinct
    begin_step(chars[i]->core, slot.input, i, &slot.scratch, rays);
    to_c(rays, slot.scratch.ray_count, ctx->rays + total);
    total += slot.scratch.ray_count;
  }
  if (total > 0) {
    // Misses by default, so a callback that leaves a hit unwritten cannot
    // feed garbage in.
    for (int32_t r = 0; r < total; ++r) ctx->hits[r] = mfp_hit{};
    if (ctx->raycast(ctx->rays, ctx->hits, total, ctx->raycast_user) != 0) return MFP_ERR_CALLBACK;
  }

  // Nothing has changed so far; from here the step cannot fail.
  int32_t first = 0;
  for (int32_t i = 0; i < count; ++i) {
    mfp_batch_slot &slot = ctx->slots[i];
    Hit hits[kMaxRaysPerCharacter];
    to_core(ctx->hits + first, slot.scratch.ray_count, hits);
    first += slot.scratch.ray_count;
    FrameOutput output;
    finish_step(&chars[i]->core, slot.input, slot.scratch, hits, &output);
    to_c(output, &outputs[i]);
  }
  return MFP_OK;
}

}  // namespace mfp::core

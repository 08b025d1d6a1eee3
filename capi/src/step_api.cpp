// Stepping: mfp_step and mfp_step_many (the callback casts), mfp_step_begin / mfp_step_end /
// mfp_step_cancel (the caller casts), all through batch.h's two phases, and their parallel forms
// (parallel_batch.h); and the debug rays of the last step.
#include "batch.h"
#include "batch_checks.h"
#include "boundary.h"
#include "export.h"
#include "frame_convert.h"
#include "parallel_batch.h"
#include "struct_size.h"

using namespace mfp::core;

namespace {

// Both phases with the context's callback between them. Nothing changes when it fails.
mfp_status step_with_callback(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                              mfp_frame_output *outputs, int32_t count) {
  const int32_t total = begin_batch(ctx, chars, inputs, count);
  // The hits are misses already (clear_hits), so a callback that leaves one unwritten cannot
  // feed garbage in.
  if (total > 0 && ctx->raycast(ctx->rays, ctx->hits, total, ctx->raycast_user) != 0) {
    clear_hits(ctx, 0, total);
    return MFP_ERR_CALLBACK;
  }
  finish_batch(ctx, ctx->hits, outputs, count);
  return MFP_OK;
}

// mfp_step_many's checks, in order (mfp_step_many_parallel makes the same, item by item).
mfp_status check_step_many(const mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                           const mfp_frame_output *outputs, int32_t count) {
  mfp_status s = check_batch(ctx, chars, inputs, count);
  if (s == MFP_OK) s = check_outputs(outputs, count);
  if (s == MFP_OK && count > 0 && !ctx->raycast) s = MFP_ERR_NULL;
  return s;
}

// mfp_step_begin's checks of the caller's ray buffer, after the batch's.
mfp_status check_ray_buffer(const mfp_ray *rays, int32_t capacity) {
  if (capacity < 0) return MFP_ERR_RANGE;
  return !rays && capacity > 0 ? MFP_ERR_NULL : MFP_OK;
}

// mfp_step_begin's checks, in order, up to phase one.
mfp_status check_step_begin(const mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                            int32_t count, const mfp_ray *rays, int32_t capacity, const int32_t *ray_count) {
  if (!ray_count) return MFP_ERR_NULL;
  const mfp_status s = check_batch(ctx, chars, inputs, count);
  return s != MFP_OK ? s : check_ray_buffer(rays, capacity);
}

// mfp_step_end's checks, in order, but the outputs' struct_sizes; the step stays open when they
// fail.
mfp_status check_step_end_head(const mfp_context *ctx, const mfp_hit *hits, int32_t hit_count,
                               const mfp_frame_output *outputs) {
  if (!ctx) return MFP_ERR_NULL;
  if (!step_is_open(ctx)) return MFP_ERR_INVALID_ARG;
  if (hit_count != ctx->open_ray_count) return MFP_ERR_INVALID_ARG;
  if (hit_count > 0 && !hits) return MFP_ERR_NULL;
  return ctx->open_character_count > 0 && !outputs ? MFP_ERR_NULL : MFP_OK;
}

// All of mfp_step_end's checks: the head's, then the outputs' struct_sizes (the head has tested
// them for NULL).
mfp_status check_step_end(const mfp_context *ctx, const mfp_hit *hits, int32_t hit_count,
                          const mfp_frame_output *outputs) {
  const mfp_status s = check_step_end_head(ctx, hits, hit_count, outputs);
  return s != MFP_OK ? s : check_struct_sizes(outputs, ctx->open_character_count);
}

// The open step's context side; its characters are marked apart (by the serial begin after
// this, by phase one's pass in the parallel one).
void open_step(mfp_context *ctx, int32_t count, int32_t rays) {
  ctx->step_open = 1;
  ctx->open_character_count = count;
  ctx->open_ray_count = rays;
}

// The context side of closing the step, once its characters have left it.
void close_open_step(mfp_context *ctx) {
  ctx->step_open = 0;
  ctx->open_character_count = 0;
  ctx->open_ray_count = 0;
}

void close_step(mfp_context *ctx) {
  for (int32_t i = 0; i < ctx->open_character_count; ++i) ctx->slots[i].character->in_open_step = 0;
  close_open_step(ctx);
}

}  // namespace

MFP_EXPORT mfp_status mfp_step(mfp_character *ch, const mfp_frame_input *in, mfp_frame_output *out) {
  if (!ch || !in || !out) return MFP_ERR_NULL;
  mfp_status s = check_inputs(ch->context, &ch, in, 1);
  if (s == MFP_OK) s = check_outputs(out, 1);
  if (s == MFP_OK && !ch->context->raycast) s = MFP_ERR_NULL;  // a two-phase-only context
  if (s != MFP_OK) return s;
  return step_with_callback(ch->context, &ch, in, out, 1);
}

MFP_EXPORT mfp_status mfp_step_many(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                                    mfp_frame_output *outputs, int32_t count) {
  const mfp_status s = check_step_many(ctx, chars, inputs, outputs, count);
  if (s != MFP_OK || count == 0) return s;
  return step_with_callback(ctx, chars, inputs, outputs, count);
}

MFP_EXPORT mfp_status mfp_step_begin(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                                     int32_t count, mfp_ray *rays, int32_t capacity, int32_t *ray_count) {
  const mfp_status s = check_step_begin(ctx, chars, inputs, count, rays, capacity, ray_count);
  if (s != MFP_OK) return s;
  // Phase one changes no character, so a buffer found too small leaves nothing to undo.
  const int32_t total = begin_batch(ctx, chars, inputs, count);
  *ray_count = total;
  if (capacity < total) return MFP_ERR_BUFFER_TOO_SMALL;
  if (total > 0) memcpy(rays, ctx->rays, sizeof *rays * (size_t)total);
  open_step(ctx, count, total);
  for (int32_t i = 0; i < count; ++i) chars[i]->in_open_step = 1;
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_step_end(mfp_context *ctx, const mfp_hit *hits, int32_t hit_count,
                                   mfp_frame_output *outputs) {
  const mfp_status s = check_step_end(ctx, hits, hit_count, outputs);
  if (s != MFP_OK) return s;  // the step stays open
  finish_batch(ctx, hits, outputs, ctx->open_character_count);
  close_step(ctx);
  return MFP_OK;
}

// The parallel forms: check 1 (batch_checks.h) and what needs no item here, checks 2-4 in
// the first pass, on the threads that go on to step the characters (so that the calling thread
// does not pull every character, input and output into its cache each step), then batch.h's
// phases as parallel_batch.h's passes. An empty batch has nothing to split, so it takes the
// serial form, as NULL parallel_for does; so does a call whose check 1 fails, and one of more
// characters than the context has room for in a step, which cannot all be distinct characters
// of it (its passes' arrays have room for batch_capacity items).

MFP_EXPORT mfp_status mfp_step_many_parallel(mfp_context *ctx, mfp_character *const *chars,
                                             const mfp_frame_input *inputs, mfp_frame_output *outputs, int32_t count,
                                             mfp_parallel_for_fn parallel_for, void *parallel_user) {
  if (!parallel_for || count == 0 || check_batch_head(ctx, chars, inputs, count) != MFP_OK ||
      count > ctx->batch_capacity)
    return mfp_step_many(ctx, chars, inputs, outputs, count);
  const ParallelFor pf = {parallel_for, parallel_user};
  int32_t total = 0;
  mfp_status s = check_and_count_parallel(ctx, chars, inputs, outputs, true, count, pf, &total);
  if (s != MFP_OK) return s;
  if (!ctx->raycast) {  // the last of mfp_step_many's checks
    release_members(chars, count);
    return MFP_ERR_NULL;
  }
  build_rays_parallel(ctx, chars, inputs, count, total, ctx->rays, RayTarget::kCallback, pf);
  // Phase one changed no character: a failing callback leaves nothing to undo.
  if (total > 0 && ctx->raycast(ctx->rays, ctx->hits, total, ctx->raycast_user) != 0) {
    clear_hits(ctx, 0, total);
    return MFP_ERR_CALLBACK;
  }
  finish_batch_parallel(ctx, ctx->hits, total, outputs, count, false, pf);
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_step_begin_parallel(mfp_context *ctx, mfp_character *const *chars,
                                              const mfp_frame_input *inputs, int32_t count, mfp_ray *rays,
                                              int32_t capacity, int32_t *ray_count, mfp_parallel_for_fn parallel_for,
                                              void *parallel_user) {
  if (!parallel_for || count == 0 || !ray_count || check_batch_head(ctx, chars, inputs, count) != MFP_OK ||
      count > ctx->batch_capacity)
    return mfp_step_begin(ctx, chars, inputs, count, rays, capacity, ray_count);
  const ParallelFor pf = {parallel_for, parallel_user};
  // The count alone tells a buffer too small, before any ray is built.
  int32_t total = 0;
  mfp_status s = check_and_count_parallel(ctx, chars, inputs, nullptr, false, count, pf, &total);
  if (s != MFP_OK) return s;
  // The rest of mfp_step_begin's checks, in order.
  s = check_ray_buffer(rays, capacity);
  if (s == MFP_OK) {
    *ray_count = total;
    if (capacity < total) s = MFP_ERR_BUFFER_TOO_SMALL;
  }
  if (s != MFP_OK) {
    release_members(chars, count);
    return s;
  }
  // Straight into the caller's buffer; the pass marks the characters in the step.
  build_rays_parallel(ctx, chars, inputs, count, total, rays, RayTarget::kOpenStep, pf);
  open_step(ctx, count, total);
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_step_end_parallel(mfp_context *ctx, const mfp_hit *hits, int32_t hit_count,
                                            mfp_frame_output *outputs, mfp_parallel_for_fn parallel_for,
                                            void *parallel_user) {
  if (!parallel_for || check_step_end_head(ctx, hits, hit_count, outputs) != MFP_OK ||
      ctx->open_character_count == 0)
    return mfp_step_end(ctx, hits, hit_count, outputs);
  // The outputs' struct_sizes in a pass of their own, on the threads that go on to write them;
  // then the pass that takes each character out of the step.
  const ParallelFor pf = {parallel_for, parallel_user};
  const mfp_status s = check_outputs_parallel(ctx, outputs, ctx->open_character_count, pf);
  if (s != MFP_OK) return s;  // the step stays open
  finish_batch_parallel(ctx, hits, hit_count, outputs, ctx->open_character_count, true, pf);
  close_open_step(ctx);
  return MFP_OK;
}

MFP_EXPORT void mfp_step_cancel(mfp_context *ctx) {
  if (ctx && step_is_open(ctx)) close_step(ctx);
}

MFP_EXPORT mfp_status mfp_get_debug_rays(const mfp_character *ch, mfp_debug_ray *out, int32_t capacity,
                                         int32_t *count) {
  if (!ch || !count) return MFP_ERR_NULL;
  if (capacity < 0) return MFP_ERR_RANGE;
  const int32_t available = ch->core.debug_ray_count;
  if (!out && capacity > 0) return MFP_ERR_NULL;
  *count = available;
  if (capacity < available) return out ? MFP_ERR_BUFFER_TOO_SMALL : MFP_OK;
  for (int32_t i = 0; i < available; ++i) {
    const DebugRay &d = ch->core.debug_rays[i];
    out[i] = mfp_debug_ray{to_c(d.from), to_c(d.to), to_c(d.hit_point), d.hit, d.limb, d.kind, d.rgba};
  }
  return MFP_OK;
}

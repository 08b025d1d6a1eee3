// Stepping a batch of characters around one raycast call: mfp_step is a
// batch of one, so the two are bit-identical by construction. The scratch
// lives in the context and grows only in mfp_context_reserve,
// mfp_character_create and mfp_load_state (a state with more limbs).
#pragma once

#include <atomic>

#include "mfp.h"

#include "character_step.h"
#include "frame.h"
#include "handles.h"

struct mfp_batch_slot {
  mfp_character *character;
  mfp::core::FrameInput input;
  mfp::core::StepScratch scratch;
};

namespace mfp::core {

// Per character of a step, beside its slot: where its rays start in the batch (every step) and
// the parallel step's mark (parallel_batch.h). They sit in the slots' allocation, after the
// slots, so they grow with them (the context has no field for them): two compact arrays, so that
// the parallel step's serial parts read one cache line per sixteen characters.
struct BatchExtras {
  int32_t *first_ray;           // the index in the batch's rays of character i's first
  int32_t *verdicts;            // what a parallel pass's checks found of item i (batch_checks.h: pack_verdict)
  std::atomic<int32_t> *marks;  // the last parallel pass to run item i (its pass_mark), or 0
};
BatchExtras batch_extras(const mfp_context *ctx);

// Makes room for a step of up to `characters` characters casting up to `rays` rays in all
// (never shrinks). False when the allocator fails; what could not grow is kept.
bool reserve_batch(mfp_context *ctx, int32_t characters, int32_t rays);
void release_batch(mfp_context *ctx);

// Every step goes through these two, around the engine's ray casts: mfp_step and
// mfp_step_many with the callback in between, mfp_step_begin and mfp_step_end with the caller's.
// The parallel forms (parallel_batch.h) run the same per-character halves below.

// Phase one. chars[0..count) are distinct characters of ctx (so count is within its capacity
// and their rays within its ray capacity) and inputs are checked. Fills the slots, the first rays
// and ctx->rays with the step's rays and returns how many; changes no character.
int32_t begin_batch(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs, int32_t count);

// Phase two: hits[r] answers ctx->rays[r] of the batch begin_batch filled (hits that contradict
// their ray count as misses); outputs[i] are checked. Steps every character; cannot fail.
void finish_batch(mfp_context *ctx, const mfp_hit *hits, mfp_frame_output *outputs, int32_t count);

// The context's hits (those its callback fills) hold misses between steps, as mfp.h promises
// the callback, so that no step need clear them on the calling thread before it: each character
// puts its own back after reading them (finish_character given ctx->hits), a failed callback's
// are put back here, and new ones start as misses.
void clear_hits(mfp_context *ctx, int32_t first, int32_t count);

// Phase one of character i alone: fills slot i for ch and input, writes its rays to rays[first..]
// and their geometry to ctx->cast[first..], and returns how many (step_ray_count's). The caller
// records first in batch_extras(ctx).first_ray[i].
int32_t begin_character(mfp_context *ctx, int32_t i, mfp_character *ch, const mfp_frame_input *input, int32_t first,
                        mfp_ray *rays);
// Phase two of character i alone, its hits from hits[first..] (first its first ray, as phase
// one recorded it), into *output; ctx->hits' are cleared after (clear_hits).
void finish_character(mfp_context *ctx, int32_t i, int32_t first, const mfp_hit *hits, mfp_frame_output *output);

}  // namespace mfp::core

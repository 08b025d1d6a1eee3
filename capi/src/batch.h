// Stepping a batch of characters around one raycast call: mfp_step is a
// batch of one, so the two are bit-identical by construction. The scratch
// lives in the context and grows only in mfp_context_reserve,
// mfp_character_create and mfp_load_state (a state with more limbs).
#pragma once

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

// Makes room for a step of up to `characters` characters casting up to `rays` rays in all
// (never shrinks). False when the allocator fails; what could not grow is kept.
bool reserve_batch(mfp_context *ctx, int32_t characters, int32_t rays);
void release_batch(mfp_context *ctx);

// Every step goes through these two, around the engine's ray casts: mfp_step and
// mfp_step_many with the callback in between, mfp_step_begin and mfp_step_end with the caller's.

// Phase one. chars[0..count) are distinct characters of ctx (so count is within its capacity
// and their rays within its ray capacity) and inputs are checked. Fills the slots and ctx->rays
// with the step's rays and returns how many; changes no character.
int32_t begin_batch(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs, int32_t count);

// Phase two: hits[r] answers ctx->rays[r] of the batch begin_batch filled (hits that contradict
// their ray count as misses); outputs[i] are checked. Steps every character; cannot fail.
void finish_batch(mfp_context *ctx, const mfp_hit *hits, mfp_frame_output *outputs, int32_t count);

}  // namespace mfp::core

// Stepping a batch of characters around one raycast call: mfp_step is a
// batch of one, so the two are bit-identical by construction. The scratch
// lives in the context and grows only in mfp_context_reserve and
// mfp_character_create.
#pragma once

#include "mfp.h"

#include "character_step.h"
#include "frame.h"
#include "handles.h"

struct mfp_batch_slot {
  mfp::core::FrameInput input;
  mfp::core::StepScratch scratch;
};

namespace mfp::core {

// Makes room for capacity characters (never shrinks). False when the
// allocator fails; the old scratch is then kept.
bool reserve_batch(mfp_context *ctx, int32_t capacity);
void release_batch(mfp_context *ctx);

// chars[0..count) are distinct characters of ctx, count <= its capacity, and
// inputs and outputs are checked. On a callback error nothing changes.
mfp_status step_batch(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                      mfp_frame_output *outputs, int32_t count);

}  // namespace mfp::core

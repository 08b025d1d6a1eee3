// The checks of a step's batch, in the one order every stepping function makes them, so that
// the serial and the parallel forms return the same status for the same bad call:
//   1. the context, the count, the arrays, no open step (check_batch_head);
//   2. each input in turn: its character, its struct_size, its values (check_input_item);
//   3. the characters are distinct characters of the context (claim_member);
//   4. the outputs: not NULL, their struct_sizes (check_output_item).
// The serial forms run them one after the other. The parallel forms run 2-4 item by item in
// their first pass, on the thread that goes on to step the item's character, and reduce the
// items' verdicts to the status the serial order gives (reduce_verdicts).
#pragma once

#include "mfp.h"

#include "handles.h"

namespace mfp::core {

// Check 1. Anything past it may read chars[0..count) and inputs[0..count).
mfp_status check_batch_head(const mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                            int32_t count);

// Check 2 for item i alone. It reads element i of inputs only once inputs[0]'s struct_size is
// valid, so an item may run before item 0's check has.
mfp_status check_input_item(mfp_character *const *chars, const mfp_frame_input *inputs, int32_t i);

// Check 3 for one character: true when ch is ctx's and no other item holds it, and then this
// one does (its in_batch mark) until release_member. Safe on several threads at once.
bool claim_member(const mfp_context *ctx, mfp_character *ch);
inline void release_member(mfp_character *ch) { ch->in_batch.store(0, std::memory_order_relaxed); }
// Releases chars[0..count), every one held.
void release_members(mfp_character *const *chars, int32_t count);

// Check 4 for item i alone (outputs not NULL), reading element i once outputs[0]'s struct_size
// is valid.
mfp_status check_output_item(const mfp_frame_output *outputs, int32_t i);

// Checks 1-3 over the whole batch (mfp_step_many, mfp_step_begin); mfp_step's one character
// skips 3, which it passes by construction. No character is held when they return.
mfp_status check_inputs(const mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                        int32_t count);
mfp_status check_batch(const mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                       int32_t count);
// Check 4 over the whole batch.
mfp_status check_outputs(const mfp_frame_output *outputs, int32_t count);

// An item's verdict in the parallel first pass: the first of checks 2-4 it failed, and how.
// Packed in an int32_t, as the batch's compact arrays keep it (BatchExtras).
enum class FailedCheck : int32_t { kNone = 0, kInput = 1, kMembership = 2, kOutput = 3 };
inline int32_t pack_verdict(FailedCheck check, mfp_status s) { return int32_t(check) << 8 | (-s & 0xff); }
inline FailedCheck failed_check(int32_t verdict) { return FailedCheck(verdict >> 8); }
inline mfp_status verdict_status(int32_t verdict) { return -(verdict & 0xff); }
// Items that passed check 3 hold their character (claim_member).
inline bool holds_member(int32_t verdict) {
  return failed_check(verdict) == FailedCheck::kNone || failed_check(verdict) == FailedCheck::kOutput;
}

// Checks 2-4 of item i (check 4 when check_outputs; outputs NULL then leaves it to
// reduce_verdicts), packed.
int32_t check_item(const mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                   const mfp_frame_output *outputs, bool check_outputs, int32_t i);

// What checks 2-4 return in the serial order, given every item's verdict: the first item's
// input failure, else MFP_ERR_INVALID_ARG for any membership failure, else MFP_ERR_NULL when
// check_outputs and outputs is NULL, else any output failure. When it is not MFP_OK, the
// characters the items held are released.
mfp_status reduce_verdicts(mfp_character *const *chars, const int32_t *verdicts, int32_t count,
                           const mfp_frame_output *outputs, bool check_outputs);

}  // namespace mfp::core

#include "batch_checks.h"

#include "frame_convert.h"
#include "struct_size.h"

namespace mfp::core {

mfp_status check_batch_head(const mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                            int32_t count) {
  if (!ctx) return MFP_ERR_NULL;
  if (count < 0) return MFP_ERR_RANGE;
  if (count > 0 && (!chars || !inputs)) return MFP_ERR_NULL;
  if (step_is_open(ctx)) return MFP_ERR_IN_STEP;
  return MFP_OK;
}

mfp_status check_input_item(mfp_character *const *chars, const mfp_frame_input *inputs, int32_t i) {
  if (!chars[i]) return MFP_ERR_NULL;
  // Strided by the first input's struct_size, which every input repeats; until that is known
  // valid, element i may lie anywhere.
  if (i > 0) {
    if (!is_struct_size<mfp_frame_input>(inputs->struct_size)) return MFP_ERR_STRUCT_SIZE;
    if (element(inputs, i)->struct_size != inputs->struct_size) return MFP_ERR_STRUCT_SIZE;
  }
  return check_frame_input(chars[i]->core, element(inputs, i));
}

bool claim_member(const mfp_context *ctx, mfp_character *ch) {
  return ch->context == ctx && ch->in_batch.exchange(1, std::memory_order_relaxed) == 0;
}

void release_members(mfp_character *const *chars, int32_t count) {
  for (int32_t i = 0; i < count; ++i) release_member(chars[i]);
}

mfp_status check_output_item(const mfp_frame_output *outputs, int32_t i) {
  if (!is_struct_size<mfp_frame_output>(outputs->struct_size)) return MFP_ERR_STRUCT_SIZE;
  return element(outputs, i)->struct_size == outputs->struct_size ? MFP_OK : MFP_ERR_STRUCT_SIZE;
}

mfp_status check_inputs(const mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                        int32_t count) {
  mfp_status s = check_batch_head(ctx, chars, inputs, count);
  for (int32_t i = 0; s == MFP_OK && i < count; ++i) s = check_input_item(chars, inputs, i);
  return s;
}

namespace {

// Check 3 over the whole batch: MFP_ERR_INVALID_ARG when a character is not ctx's or appears
// twice.
mfp_status check_membership(const mfp_context *ctx, mfp_character *const *chars, int32_t count) {
  int32_t claimed = 0;
  while (claimed < count && claim_member(ctx, chars[claimed])) ++claimed;
  release_members(chars, claimed);
  return claimed == count ? MFP_OK : MFP_ERR_INVALID_ARG;
}

}  // namespace

mfp_status check_batch(const mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                       int32_t count) {
  mfp_status s = check_inputs(ctx, chars, inputs, count);
  return s != MFP_OK ? s : check_membership(ctx, chars, count);
}

mfp_status check_outputs(const mfp_frame_output *outputs, int32_t count) {
  if (count > 0 && !outputs) return MFP_ERR_NULL;
  return check_struct_sizes(outputs, count);
}

int32_t check_item(const mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                   const mfp_frame_output *outputs, bool check_outputs, int32_t i) {
  const mfp_status input = check_input_item(chars, inputs, i);
  if (input != MFP_OK) return pack_verdict(FailedCheck::kInput, input);
  if (!claim_member(ctx, chars[i])) return pack_verdict(FailedCheck::kMembership, MFP_ERR_INVALID_ARG);
  if (check_outputs && outputs) {
    const mfp_status output = check_output_item(outputs, i);
    if (output != MFP_OK) return pack_verdict(FailedCheck::kOutput, output);
  }
  return pack_verdict(FailedCheck::kNone, MFP_OK);
}

mfp_status reduce_verdicts(mfp_character *const *chars, const int32_t *verdicts, int32_t count,
                           const mfp_frame_output *outputs, bool check_outputs) {
  mfp_status input = MFP_OK, output = MFP_OK;
  bool membership_failed = false;
  for (int32_t i = 0; i < count && input == MFP_OK; ++i) {
    const FailedCheck failed = failed_check(verdicts[i]);
    if (failed == FailedCheck::kInput) input = verdict_status(verdicts[i]);
    membership_failed |= failed == FailedCheck::kMembership;
    if (failed == FailedCheck::kOutput && output == MFP_OK) output = verdict_status(verdicts[i]);
  }
  mfp_status s = input;
  if (s == MFP_OK && membership_failed) s = MFP_ERR_INVALID_ARG;
  if (s == MFP_OK && check_outputs && !outputs) s = MFP_ERR_NULL;
  if (s == MFP_OK) s = output;
  if (s != MFP_OK)
    for (int32_t i = 0; i < count; ++i)
      if (holds_member(verdicts[i])) release_member(chars[i]);
  return s;
}

}  // namespace mfp::core

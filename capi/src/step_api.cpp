// mfp_step, mfp_step_many and the debug rays of the last step.
#include "batch.h"
#include "boundary.h"
#include "export.h"
#include "frame_convert.h"

using namespace mfp::core;

namespace {

mfp_status check_step(const mfp_character *ch, const mfp_frame_input *in, const mfp_frame_output *out) {
  if (!ch || !in || !out) return MFP_ERR_NULL;
  if (out->struct_size != sizeof(mfp_frame_output)) return MFP_ERR_STRUCT_SIZE;
  return check_frame_input(ch->core, in);
}

// MFP_ERR_INVALID_ARG when a character is not ctx's or appears twice.
mfp_status check_membership(const mfp_context *ctx, mfp_character *const *chars, int32_t count) {
  mfp_status s = MFP_OK;
  int32_t marked = 0;
  for (; marked < count; ++marked) {
    mfp_character *ch = chars[marked];
    if (ch->context != ctx || ch->in_batch) {
      s = MFP_ERR_INVALID_ARG;
      break;
    }
    ch->in_batch = 1;
  }
  for (int32_t i = 0; i < marked; ++i) chars[i]->in_batch = 0;
  return s;
}

}  // namespace

MFP_EXPORT mfp_status mfp_step(mfp_character *ch, const mfp_frame_input *in, mfp_frame_output *out) {
  mfp_status s = check_step(ch, in, out);
  if (s != MFP_OK) return s;
  return step_batch(ch->context, &ch, in, out, 1);
}

MFP_EXPORT mfp_status mfp_step_many(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                                    mfp_frame_output *outputs, int32_t count) {
  if (!ctx) return MFP_ERR_NULL;
  if (count < 0) return MFP_ERR_RANGE;
  if (count == 0) return MFP_OK;
  if (!chars || !inputs || !outputs) return MFP_ERR_NULL;
  for (int32_t i = 0; i < count; ++i) {
    mfp_status s = check_step(chars[i], &inputs[i], &outputs[i]);
    if (s != MFP_OK) return s;
  }
  mfp_status s = check_membership(ctx, chars, count);
  if (s != MFP_OK) return s;
  return step_batch(ctx, chars, inputs, outputs, count);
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

// mfp_step and the debug rays of the last step.
#include "boundary.h"
#include "character_step.h"
#include "export.h"
#include "frame_convert.h"
#include "handles.h"

using namespace mfp;

MFP_EXPORT mfp_status mfp_step(mfp_character *ch, const mfp_frame_input *in, mfp_frame_output *out) {
  if (!ch || !in || !out) return MFP_ERR_NULL;
  if (out->struct_size != sizeof(mfp_frame_output)) return MFP_ERR_STRUCT_SIZE;
  mfp_status s = check_frame_input(ch->core, in);
  if (s != MFP_OK) return s;

  FrameInput input = to_core(ch->core, *in);
  StepScratch scratch;
  begin_step(ch->core, input, 0, &scratch);

  // The engine's answers. Misses by default, so a callback that leaves a hit
  // unwritten cannot feed garbage in.
  if (scratch.ray_count > 0) {
    mfp_ray rays[kMaxRaysPerCharacter];
    mfp_hit hits[kMaxRaysPerCharacter] = {};
    for (int32_t i = 0; i < scratch.ray_count; ++i) rays[i] = to_c(scratch.rays[i]);
    mfp_context *ctx = ch->context;
    if (ctx->raycast(rays, hits, scratch.ray_count, ctx->raycast_user) != 0) return MFP_ERR_CALLBACK;
    for (int32_t i = 0; i < scratch.ray_count; ++i) scratch.hits[i] = to_core(hits[i]);
  }

  // Nothing has changed so far; from here the step cannot fail.
  FrameOutput output;
  finish_step(&ch->core, input, scratch, &output);
  to_c(output, out);
  return MFP_OK;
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

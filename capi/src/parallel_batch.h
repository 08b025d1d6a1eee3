// The parallel forms of batch.h's two phases (mfp_step_many_parallel, mfp_step_begin_parallel,
// mfp_step_end_parallel): the same per-character halves, begin_character and finish_character,
// handed to the engine's parallel-for over the batch's characters, so the results are the serial
// path's bit for bit however the work is split.
//
// A pass is one parallel-for call over count items. Item i touches only slot i, character i, its
// output, its extras and its own slice of the batch's rays, hits and geometry; what else it reads
// (the context, the inputs, the first input's and output's struct_size, the other characters'
// first rays) nothing writes during the pass. The one exception is the first pass's claim on a
// character listed twice, which two items may make at once: it is an atomic exchange
// (batch_checks.h: claim_member). So items may run on any threads at once, in any order. Each
// item is marked as it starts (an atomic exchange), so an item handed out twice runs once; when
// the parallel-for returns, the calling thread runs every item it left unmarked. A parallel-for
// that fails, skips or repeats work costs time, never results, and a pass cannot fail.
#pragma once

#include "mfp.h"

#include "handles.h"

namespace mfp::core {

// The engine's parallel-for and its user pointer.
struct ParallelFor {
  mfp_parallel_for_fn run;
  void *user;
};

// Phase one's first pass: checks every item (batch_checks.h's checks 2-4, check 4 when
// check_outputs) and counts its rays; then, serially, reduces the checks to the serial order's
// status and places each character's rays in the batch (batch_extras' first_ray), their total in
// *total_rays. On MFP_OK every character is held (claim_member) until build_rays_parallel; on
// failure none is. Changes no character otherwise. ctx, chars and inputs have passed check 1,
// and count is within ctx->batch_capacity (the passes' arrays have room for that many items).
mfp_status check_and_count_parallel(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                                    const mfp_frame_output *outputs, bool check_outputs, int32_t count,
                                    ParallelFor pf, int32_t *total_rays);

// Where phase one's second pass puts the rays.
enum class RayTarget {
  kCallback,  // ctx->rays, for the context's callback
  kOpenStep,  // the caller's rays (mfp_step_begin_parallel); the characters join the open step
};

// Phase one's second pass, after check_and_count_parallel passed: releases every character and
// builds its rays (total in all) into rays, as begin_batch does.
void build_rays_parallel(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs, int32_t count,
                         int32_t total, mfp_ray *rays, RayTarget target, ParallelFor pf);

// Check 4 of batch_checks.h (outputs not NULL) item by item: MFP_ERR_STRUCT_SIZE when an
// output's struct_size is not valid or not the first's, as check_outputs gives it.
mfp_status check_outputs_parallel(mfp_context *ctx, const mfp_frame_output *outputs, int32_t count, ParallelFor pf);

// Phase two, as finish_batch, the batch's rays total in all; closing_step: the characters leave
// the open step as well (mfp_step_end_parallel).
void finish_batch_parallel(mfp_context *ctx, const mfp_hit *hits, int32_t total, mfp_frame_output *outputs,
                           int32_t count, bool closing_step, ParallelFor pf);

}  // namespace mfp::core

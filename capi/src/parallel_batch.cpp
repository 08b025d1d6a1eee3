#include "parallel_batch.h"

#include <atomic>

#include "batch.h"
#include "batch_checks.h"
#include "prefetch.h"
#include "struct_size.h"

namespace mfp::core {
namespace {

// One pass's job, as the engine's parallel-for hands it to run_range: the pass (Pass::run does
// item i) and its marks.
template <class Pass>
struct PassJob {
  Pass *pass;
  std::atomic<int32_t> *marks;
  int32_t count;
  int32_t mark;              // this pass's (next_pass_mark)
  std::atomic<int32_t> ran;  // items run (marked) by the parallel-for's ranges
};

// Runs item i unless it has run already in this pass; true when it ran.
template <class Pass>
bool run_once(PassJob<Pass> &j, int32_t i) {
  if (j.marks[i].exchange(j.mark, std::memory_order_relaxed) == j.mark) return false;
  j.pass->run(i);
  return true;
}

// The mfp_job_fn of every pass. A range outside [0, count) is ignored (its items that are inside
// run later if nobody else runs them). Relaxed atomics are enough: a mark is only exchanged, and
// the parallel-for returns only when every range has returned, which orders them all before the
// calling thread's look at the marks.
template <class Pass>
void run_range(void *job, int32_t first, int32_t n) {
  PassJob<Pass> &j = *static_cast<PassJob<Pass> *>(job);
  if (first < 0 || n < 0 || first > j.count - n) return;  // j.count - n cannot overflow: both in 0..INT32_MAX
  int32_t ran = 0;
  for (int32_t i = first; i < first + n; ++i) ran += run_once(j, i) ? 1 : 0;
  if (ran > 0) j.ran.fetch_add(ran, std::memory_order_relaxed);
}

// Runs pass over items [0, count) on pf, then on the calling thread whatever pf left unrun. What
// pf returns is not needed: the marks tell, and every item runs exactly once either way.
// A mark no item holds: each pass marks its items with a number of its own, so that no pass need
// clear the marks of the one before on the calling thread (whose stores would then cross to the
// workers' caches). Every mark is cleared once in 2^31 passes, when the numbers wrap.
int32_t next_pass_mark(mfp_context *ctx, std::atomic<int32_t> *marks) {
  if (ctx->pass_mark == INT32_MAX) {
    for (int32_t i = 0; i < ctx->batch_capacity; ++i) marks[i].store(0, std::memory_order_relaxed);
    ctx->pass_mark = 0;
  }
  return ++ctx->pass_mark;
}

template <class Pass>
void run_pass(mfp_context *ctx, int32_t count, ParallelFor pf, Pass &pass) {
  std::atomic<int32_t> *marks = batch_extras(ctx).marks;
  PassJob<Pass> job = {&pass, marks, count, next_pass_mark(ctx, marks), {0}};
  pf.run(&run_range<Pass>, &job, count, pf.user);
  if (job.ran.load(std::memory_order_relaxed) == count) return;  // each item marked once: all ran
  for (int32_t i = 0; i < count; ++i) run_once(job, i);
}

// Prefetches for writing, while item i runs, item i + 1's part of the batch's rays or hits
// (array), which the calling thread read or wrote around the one raycast (prefetch.h).
template <class T>
void prefetch_next(const int32_t *first_ray, int32_t count, int32_t total, int32_t i, T *array) {
  if (i + 1 >= count) return;
  const int32_t first = first_ray[i + 1], end = i + 2 < count ? first_ray[i + 2] : total;
  prefetch_for_write(array + first, sizeof *array * size_t(end - first));
}

struct CheckAndCountPass {
  const mfp_context *ctx;
  mfp_character *const *chars;
  const mfp_frame_input *inputs;
  const mfp_frame_output *outputs;
  bool check_outputs;
  int32_t count;
  int32_t *verdicts;
  int32_t *first_ray;  // each character's count, until the prefix sum makes it its first ray

  void run(int32_t i) {
    // The next cache line of verdicts and counts, which the calling thread read (and wrote) last
    // step: without the hint the item that writes it waits a round trip between the cores, and
    // the checks' atomic exchanges keep the next item from starting meanwhile.
    if (i % 16 == 0 && i + 16 < count) {
      prefetch_line_for_write(verdicts + i + 16);
      prefetch_line_for_write(first_ray + i + 16);
    }
    verdicts[i] = check_item(ctx, chars, inputs, outputs, check_outputs, i);
    first_ray[i] = failed_check(verdicts[i]) == FailedCheck::kNone ? step_ray_count(chars[i]->core) : 0;
  }
};

struct BuildPass {
  mfp_context *ctx;
  mfp_character *const *chars;
  const mfp_frame_input *inputs;
  const int32_t *first_ray;
  int32_t count, total;
  mfp_ray *rays;
  RayTarget target;

  void run(int32_t i) {
    // The next item's rays, while this one is built: the calling thread read them last step.
    prefetch_next(first_ray, count, total, i, rays);
    release_member(chars[i]);  // held since the first pass's checks
    begin_character(ctx, i, chars[i], element(inputs, i), first_ray[i], rays);
    if (target == RayTarget::kOpenStep) chars[i]->in_open_step = 1;
  }
};

struct OutputCheckPass {
  const mfp_frame_output *outputs;
  int32_t *verdicts;
  void run(int32_t i) {
    const mfp_status s = check_output_item(outputs, i);
    verdicts[i] = pack_verdict(s == MFP_OK ? FailedCheck::kNone : FailedCheck::kOutput, s);
  }
};

struct FinishPass {
  mfp_context *ctx;
  const int32_t *first_ray;
  int32_t count, total;
  const mfp_hit *hits;
  mfp_frame_output *outputs;
  bool closing_step;

  void run(int32_t i) {
    // The callback's hits, which this item clears after reading (clear_hits).
    if (hits == ctx->hits) prefetch_next(first_ray, count, total, i, ctx->hits);
    finish_character(ctx, i, first_ray[i], hits, element(outputs, i));
    if (closing_step) ctx->slots[i].character->in_open_step = 0;
  }
};

}  // namespace

mfp_status check_and_count_parallel(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                                    const mfp_frame_output *outputs, bool check_outputs, int32_t count,
                                    ParallelFor pf, int32_t *total_rays) {
  const BatchExtras extras = batch_extras(ctx);
  int32_t *first_ray = extras.first_ray;
  CheckAndCountPass pass = {ctx, chars, inputs, outputs, check_outputs, count, extras.verdicts, first_ray};
  run_pass(ctx, count, pf, pass);
  // The serial part of phase one: two scans of compact arrays.
  const mfp_status s = reduce_verdicts(chars, extras.verdicts, count, outputs, check_outputs);
  if (s != MFP_OK) return s;
  int32_t total = 0;
  for (int32_t i = 0; i < count; ++i) {
    const int32_t n = first_ray[i];
    first_ray[i] = total;
    total += n;
  }
  *total_rays = total;
  return MFP_OK;
}

void build_rays_parallel(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs, int32_t count,
                         int32_t total, mfp_ray *rays, RayTarget target, ParallelFor pf) {
  BuildPass pass = {ctx, chars, inputs, batch_extras(ctx).first_ray, count, total, rays, target};
  run_pass(ctx, count, pf, pass);
}

mfp_status check_outputs_parallel(mfp_context *ctx, const mfp_frame_output *outputs, int32_t count, ParallelFor pf) {
  int32_t *verdicts = batch_extras(ctx).verdicts;
  OutputCheckPass pass = {outputs, verdicts};
  run_pass(ctx, count, pf, pass);
  for (int32_t i = 0; i < count; ++i)
    if (failed_check(verdicts[i]) != FailedCheck::kNone) return verdict_status(verdicts[i]);
  return MFP_OK;
}

void finish_batch_parallel(mfp_context *ctx, const mfp_hit *hits, int32_t total, mfp_frame_output *outputs,
                           int32_t count, bool closing_step, ParallelFor pf) {
  FinishPass pass = {ctx, batch_extras(ctx).first_ray, count, total, hits, outputs, closing_step};
  run_pass(ctx, count, pf, pass);
}

}  // namespace mfp::core

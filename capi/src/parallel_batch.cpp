#include "parallel_batch.h"

#include <atomic>

#include "batch.h"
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
  std::atomic<int32_t> ran;  // items run (marked) by the parallel-for's ranges
};

// Runs item i unless it has run already; true when it ran.
template <class Pass>
bool run_once(PassJob<Pass> &j, int32_t i) {
  if (j.marks[i].exchange(1, std::memory_order_relaxed) != 0) return false;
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
template <class Pass>
void run_pass(mfp_context *ctx, int32_t count, ParallelFor pf, Pass &pass) {
  std::atomic<int32_t> *marks = batch_extras(ctx).marks;
  for (int32_t i = 0; i < count; ++i) marks[i].store(0, std::memory_order_relaxed);
  PassJob<Pass> job = {&pass, marks, count, {0}};
  pf.run(&run_range<Pass>, &job, count, pf.user);
  if (job.ran.load(std::memory_order_relaxed) == count) return;  // each item marked once: all ran
  for (int32_t i = 0; i < count; ++i) run_once(job, i);
}

struct CountPass {
  mfp_character *const *chars;
  int32_t *first_ray;  // each character's count, until the prefix sum makes it its first ray
  void run(int32_t i) { first_ray[i] = step_ray_count(chars[i]->core); }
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
    const int32_t first = first_ray[i], end = i + 1 < count ? first_ray[i + 1] : total;
    begin_character(ctx, i, chars[i], element(inputs, i), first, rays);
    if (target == RayTarget::kOpenStep) {
      chars[i]->in_open_step = 1;
    } else {
      // Misses by default, so a callback that leaves a hit unwritten cannot feed garbage in.
      for (int32_t r = first; r < end; ++r) ctx->hits[r] = mfp_hit{};
    }
  }
};

struct FinishPass {
  mfp_context *ctx;
  const int32_t *first_ray;
  const mfp_hit *hits;
  mfp_frame_output *outputs;
  bool closing_step;

  void run(int32_t i) {
    finish_character(ctx, i, first_ray[i], hits, element(outputs, i));
    if (closing_step) ctx->slots[i].character->in_open_step = 0;
  }
};

}  // namespace

int32_t count_rays_parallel(mfp_context *ctx, mfp_character *const *chars, int32_t count, ParallelFor pf) {
  int32_t *first_ray = batch_extras(ctx).first_ray;
  CountPass pass = {chars, first_ray};
  run_pass(ctx, count, pf, pass);
  // The one serial part of phase one: a prefix sum over a compact array.
  int32_t total = 0;
  for (int32_t i = 0; i < count; ++i) {
    const int32_t n = first_ray[i];
    first_ray[i] = total;
    total += n;
  }
  return total;
}

void build_rays_parallel(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs, int32_t count,
                         int32_t total, mfp_ray *rays, RayTarget target, ParallelFor pf) {
  BuildPass pass = {ctx, chars, inputs, batch_extras(ctx).first_ray, count, total, rays, target};
  run_pass(ctx, count, pf, pass);
}

void finish_batch_parallel(mfp_context *ctx, const mfp_hit *hits, mfp_frame_output *outputs, int32_t count,
                           bool closing_step, ParallelFor pf) {
  FinishPass pass = {ctx, batch_extras(ctx).first_ray, hits, outputs, closing_step};
  run_pass(ctx, count, pf, pass);
}

}  // namespace mfp::core

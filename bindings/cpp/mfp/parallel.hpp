// mfp C++ binding: the engine's parallel-for, as the parallel steps take it
// (Context::step_many(batch, parallel_for), Context::step_begin(batch, rays, parallel_for),
// OpenStep::end(hits, parallel_for)).
#ifndef MFP_CPP_PARALLEL_HPP
#define MFP_CPP_PARALLEL_HPP

#include <exception>
#include <type_traits>
#include <utility>

#include <mfp.h>

#include "result.hpp"

namespace mfp {

// A pass of a parallel step: job(first, count) does items [first, first + count) of it. Copy it
// freely and call it from any thread, on disjoint ranges at once (see mfp_job_fn).
class Job {
public:
    Job(mfp_job_fn run, void *job) noexcept : run_(run), job_(job) {}
    void operator()(int32_t first, int32_t count) const noexcept { run_(job_, first, count); }

private:
    mfp_job_fn run_;
    void *job_;
};

// A parallel-for is any callable void(int32_t count, Job job) or bool(int32_t count, Job job)
// that calls job over ranges covering [0, count) exactly once each, on any threads, and returns
// when they have all returned (see mfp_parallel_for_fn), e.g. over an engine's task system:
//
//   context.step_many(batch, [&](int32_t count, mfp::Job job) {
//       scheduler.parallel_for(0, count, /*grain*/ 64, [job](int32_t begin, int32_t end) { job(begin, end - begin); });
//   });
//
// Returning false says it could not run every range. Either way, whatever it left unrun (or what
// it threw) mfp runs on the calling thread, so the step's results are the serial step's.
template <class P>
inline constexpr bool is_parallel_for_v = std::is_invocable_v<P &, int32_t, Job>;

namespace detail {
// A parallel-for as mfp calls it (trampoline is its mfp_parallel_for_fn, this its user pointer),
// and what it threw: kept from C, and rethrown once the call is over. mfp did the work it left on
// the calling thread, so unlike a raycaster's exception it does not undo a step (but an OpenStep
// being begun is cancelled as the exception leaves).
template <class P>
struct ParallelForCall {
    P &parallel_for;
#if MFP_CPP_EXCEPTIONS
    std::exception_ptr thrown;
#endif

    explicit ParallelForCall(P &p) noexcept : parallel_for(p) {}

    static int32_t trampoline(mfp_job_fn run, void *job, int32_t count, void *user) noexcept {
        ParallelForCall &self = *static_cast<ParallelForCall *>(user);
#if MFP_CPP_EXCEPTIONS
        try {
            return self.invoke(count, Job(run, job)) ? 0 : 1;
        } catch (...) {
            self.thrown = std::current_exception();
            return 1;
        }
#else
        return self.invoke(count, Job(run, job)) ? 0 : 1;
#endif
    }

    bool invoke(int32_t count, Job job) {
        if constexpr (std::is_same_v<std::invoke_result_t<P &, int32_t, Job>, bool>) {
            return parallel_for(count, job);
        } else {
            parallel_for(count, job);
            return true;
        }
    }

    // After the step: what the parallel-for threw, if it threw.
    void rethrow() {
#if MFP_CPP_EXCEPTIONS
        if (thrown) std::rethrow_exception(std::exchange(thrown, nullptr));
#endif
    }
};
}  // namespace detail

}  // namespace mfp

#endif

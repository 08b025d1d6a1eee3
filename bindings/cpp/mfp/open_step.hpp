// mfp C++ binding: OpenStep, a step begun in two phases (mfp_step_begin) and not yet ended.
#ifndef MFP_CPP_OPEN_STEP_HPP
#define MFP_CPP_OPEN_STEP_HPP

#include <memory>
#include <utility>
#include <vector>

#include "context_core.hpp"
#include "parallel.hpp"
#include "values.hpp"

namespace mfp {

class OpenStep;
namespace detail {
inline Result<OpenStep> begin_step(const std::shared_ptr<ContextCore> &core, mfp_character *const *characters,
                                   const mfp_frame_input *inputs, int32_t count, std::vector<Ray> &rays,
                                   mfp_frame_output *outputs, mfp_parallel_for_fn parallel_for = nullptr,
                                   void *parallel_user = nullptr);
}  // namespace detail

// The open half of a two-phase step, from Context::step_begin or Character::step_begin (or their
// try_ forms): cast the rays it handed out your own way (a batched scene query, a job), then end()
// (try_end()) it with the hits. Until then the context refuses to step and its stepped characters
// refuse changes (MFP_ERR_IN_STEP); a stepped Character destroyed meanwhile stays in the C context
// until the context goes (the C ABI's rule). A Batch stepped must not change until the end, which
// writes its outputs. Destroying an OpenStep that was not ended cancels it (mfp_step_cancel:
// nothing changed), so an early return or an exception between the two phases leaves the context
// as it was. Move-only; it keeps the context alive.
class [[nodiscard]] OpenStep {
public:
    OpenStep(OpenStep &&other) noexcept
        : core_(std::move(other.core_)), outputs_(other.outputs_), count_(other.count_) {}
    OpenStep &operator=(OpenStep &&other) noexcept {
        if (this != &other) {
            cancel();
            core_ = std::move(other.core_);
            outputs_ = other.outputs_;
            count_ = other.count_;
        }
        return *this;
    }
    OpenStep(const OpenStep &) = delete;
    OpenStep &operator=(const OpenStep &) = delete;
    ~OpenStep() { cancel(); }

    // Finishes the step: hits[i] answers rays[i], outputs[i] is for the i-th character stepped. A
    // wrong hit count or outputs (MFP_ERR_INVALID_ARG, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE) fails and
    // leaves the step open, so it may be ended again; on success it is closed. Once closed (or
    // moved from): MFP_ERR_NULL.
    Status try_end(const mfp_hit *hits, int32_t hit_count, mfp_frame_output *outputs) noexcept {
        const Status status(mfp_step_end(context(), hits, hit_count, outputs), "mfp_step_end");
        if (status) core_.reset();
        return status;
    }
    Status try_end(const std::vector<Hit> &hits, mfp_frame_output *outputs) noexcept {
        return try_end(hits.data(), int32_t(hits.size()), outputs);
    }
    // Into the outputs the step was begun with (a Batch's, or the one of Character::step_begin).
    Status try_end(const std::vector<Hit> &hits) noexcept { return try_end(hits, outputs_); }

    // The same with the work split across an engine's parallel-for (mfp_step_end_parallel; see
    // is_parallel_for_v): the same outputs and state hashes, bit for bit. What the parallel-for
    // threw is rethrown once the step has ended.
    template <class P, class = std::enable_if_t<is_parallel_for_v<P>>>
    Status try_end(const mfp_hit *hits, int32_t hit_count, mfp_frame_output *outputs, P &&parallel_for) {
        detail::ParallelForCall<P> call{parallel_for};
        const Status status(mfp_step_end_parallel(context(), hits, hit_count, outputs, &call.trampoline, &call),
                            "mfp_step_end_parallel");
        if (status) core_.reset();
        call.rethrow();  // once the step is closed: mfp finished what the parallel-for left
        return status;
    }
    template <class P, class = std::enable_if_t<is_parallel_for_v<P>>>
    Status try_end(const std::vector<Hit> &hits, P &&parallel_for) {
        return try_end(hits.data(), int32_t(hits.size()), outputs_, std::forward<P>(parallel_for));
    }

#if MFP_CPP_EXCEPTIONS
    // The throwing forms of try_end: Error on failure, and the step stays open.
    void end(const mfp_hit *hits, int32_t hit_count, mfp_frame_output *outputs) {
        try_end(hits, hit_count, outputs).value();
    }
    void end(const std::vector<Hit> &hits, mfp_frame_output *outputs) { try_end(hits, outputs).value(); }
    void end(const std::vector<Hit> &hits) { try_end(hits).value(); }
    template <class P, class = std::enable_if_t<is_parallel_for_v<P>>>
    void end(const std::vector<Hit> &hits, P &&parallel_for) {
        try_end(hits, std::forward<P>(parallel_for)).value();
    }
#endif

    // Closes the step; nothing changes. A no-op once ended or cancelled.
    void cancel() noexcept {
        if (core_) mfp_step_cancel(core_->context);
        core_.reset();
    }

    // Whether the step is still open (neither ended nor cancelled, nor moved from).
    bool is_open() const noexcept { return core_ != nullptr; }
    // The number of characters stepped (outputs end() writes).
    int32_t count() const noexcept { return count_; }

private:
    friend Result<OpenStep> detail::begin_step(const std::shared_ptr<detail::ContextCore> &, mfp_character *const *,
                                               const mfp_frame_input *, int32_t, std::vector<Ray> &,
                                               mfp_frame_output *, mfp_parallel_for_fn, void *);

    OpenStep(std::shared_ptr<detail::ContextCore> core, mfp_frame_output *outputs, int32_t count) noexcept
        : core_(std::move(core)), outputs_(outputs), count_(count) {}

    mfp_context *context() const noexcept { return core_ ? core_->context : nullptr; }

    std::shared_ptr<detail::ContextCore> core_;  // null once closed
    mfp_frame_output *outputs_;                  // where end(hits) writes; may be null
    int32_t count_;
};

namespace detail {
// Phase one on core's context (mfp_step_begin, or mfp_step_begin_parallel on parallel_for) into
// rays, grown to the number needed (its capacity is reused, so a steady frame allocates nothing);
// the open step writes outputs at end(hits).
inline Result<OpenStep> begin_step(const std::shared_ptr<ContextCore> &core, mfp_character *const *characters,
                                   const mfp_frame_input *inputs, int32_t count, std::vector<Ray> &rays,
                                   mfp_frame_output *outputs, mfp_parallel_for_fn parallel_for, void *parallel_user) {
    mfp_context *context = core ? core->context : nullptr;
    const auto begin = [&](int32_t *needed) {
        return parallel_for ? mfp_step_begin_parallel(context, characters, inputs, count, rays.data(),
                                                      int32_t(rays.size()), needed, parallel_for, parallel_user)
                            : mfp_step_begin(context, characters, inputs, count, rays.data(), int32_t(rays.size()), needed);
    };
    rays.resize(rays.capacity());
    int32_t needed = 0;
    mfp_status status = begin(&needed);
    if (status == MFP_ERR_BUFFER_TOO_SMALL) {  // nothing changed: ask again with room enough
        rays.resize(size_t(needed));
        status = begin(&needed);
    }
    rays.resize(status == MFP_OK ? size_t(needed) : 0);
    if (status != MFP_OK) return Result<OpenStep>::failure(status, parallel_for ? "mfp_step_begin_parallel" : "mfp_step_begin");
    return OpenStep(core, outputs, count);
}
}  // namespace detail

}  // namespace mfp

#endif

// mfp C++ binding: Context, its raycast callback, and batched and two-phase stepping.
#ifndef MFP_CPP_CONTEXT_HPP
#define MFP_CPP_CONTEXT_HPP

#include <exception>
#include <functional>
#include <memory>
#include <type_traits>
#include <vector>

#include "context_core.hpp"
#include "error.hpp"
#include "ground.hpp"
#include "open_step.hpp"
#include "parallel.hpp"
#include "values.hpp"

namespace mfp {



class Character;

// Selects the Context constructor for a context without a raycaster, which steps in two phases
// only (step_begin; step_many and Character::step give MFP_ERR_NULL).
struct TwoPhaseOnly {};
inline constexpr TwoPhaseOnly two_phase_only{};

// Characters stepped together: one mfp_step_many call casts all their rays in one raycast call.
// Add characters once, then each frame fill input(i), step, and read output(i). It holds raw
// handles: every added Character must live as long as the batch is stepped. Stepping allocates
// nothing.
class Batch {
public:
    // Returns the character's index in the batch (mfp_ray.character in the raycaster).
    size_t add(const Character &character);
    size_t size() const noexcept { return characters_.size(); }
    // i out of range: std::out_of_range (an abort without exceptions).
    FrameInput &input(size_t i) { return inputs_.at(i); }
    const FrameOutput &output(size_t i) const { return outputs_.at(i); }

private:
    friend class Context;
    std::vector<mfp_character *> characters_;
    std::vector<FrameInput> inputs_;
    std::vector<FrameOutput> outputs_;
};

// An mfp context: the raycast callback, the allocator, scratch for stepping. Move-only. Use it and
// its characters from one thread at a time; separate contexts may run on separate threads.
class Context {
public:
    // On any callable void(RaySpan, HitSpan) or bool(RaySpan, HitSpan): a lambda over the engine's
    // physics, say (see Raycaster).
    template <class F, class = std::enable_if_t<std::is_invocable_v<F &, RaySpan, HitSpan>>>
    static Result<Context> try_create(F &&raycast, const mfp_allocator *allocator = nullptr) {
        auto core = std::make_shared<detail::ContextCore>();
        core->raycast = detail::to_raycast_fn(std::forward<F>(raycast));
        void *user = core.get();
        return create(std::move(core), &detail::ContextCore::trampoline, user, allocator);
    }
    // On the reference ground, which the library then casts into directly (no C++ in between).
    // The context shares the ground: it stays alive as long as the context or one of its
    // characters does, whatever becomes of the Ground object.
    static Result<Context> try_create(const Ground &ground, const mfp_allocator *allocator = nullptr) {
        if (!ground.get()) return Result<Context>::failure(MFP_ERR_NULL, "mfp_context_create");  // moved from
        auto core = std::make_shared<detail::ContextCore>();
        core->ground = ground.ground_;
        return create(std::move(core), &mfp_ground_raycast, ground.get(), allocator);
    }
    // Without a raycaster: the engine casts every step's rays itself (step_begin).
    static Result<Context> try_create(TwoPhaseOnly, const mfp_allocator *allocator = nullptr) {
        return create(std::make_shared<detail::ContextCore>(), nullptr, nullptr, allocator);
    }

    // Grows the stepping scratch for this many characters up front (see mfp_context_reserve).
    Status try_reserve(int32_t characters) noexcept {
        return Status(mfp_context_reserve(get(), characters), "mfp_context_reserve");
    }

    // Steps every character of the batch with one mfp_step_many: all or nothing. With exceptions,
    // what the raycaster threw is rethrown here.
    Status try_step_many(Batch &batch) {
        return try_step_many(batch.characters_.data(), batch.inputs_.data(), batch.outputs_.data(),
                             int32_t(batch.characters_.size()));
    }
    // The same on caller-owned arrays of count entries each.
    Status try_step_many(mfp_character *const *characters, const mfp_frame_input *inputs, mfp_frame_output *outputs,
                         int32_t count) {
        if (!core_) return Status(MFP_ERR_NULL, "mfp_step_many");
        return core_->finish(mfp_step_many(get(), characters, inputs, outputs, count), "mfp_step_many");
    }

    // Steps the batch with the work split across an engine's parallel-for (mfp_step_many_parallel;
    // see is_parallel_for_v): the same outputs and state hashes as try_step_many, bit for bit, and
    // one raycaster call on this thread. What the raycaster threw is rethrown here (nothing
    // changed), and what the parallel-for threw too, once the step has completed.
    template <class P, class = std::enable_if_t<is_parallel_for_v<P>>>
    Status try_step_many(Batch &batch, P &&parallel_for) {
        return try_step_many(batch.characters_.data(), batch.inputs_.data(), batch.outputs_.data(),
                             int32_t(batch.characters_.size()), std::forward<P>(parallel_for));
    }
    // The same on caller-owned arrays of count entries each.
    template <class P, class = std::enable_if_t<is_parallel_for_v<P>>>
    Status try_step_many(mfp_character *const *characters, const mfp_frame_input *inputs, mfp_frame_output *outputs,
                         int32_t count, P &&parallel_for) {
        if (!core_) return Status(MFP_ERR_NULL, "mfp_step_many_parallel");
        detail::ParallelForCall<P> call{parallel_for};
        const mfp_status status =
            mfp_step_many_parallel(get(), characters, inputs, outputs, count, &call.trampoline, &call);
        Status result = core_->finish(status, "mfp_step_many_parallel");
        call.rethrow();
        return result;
    }

    // Phase one of a two-phase step of the batch (mfp_step_begin): rays gets the rays to cast (its
    // capacity reused). End the step with the hits; that writes the batch's outputs. Fails (nothing
    // changed) as step_many would for the same batch, or with MFP_ERR_IN_STEP while a step is open
    // on this context.
    Result<OpenStep> try_step_begin(Batch &batch, std::vector<Ray> &rays) {
        return try_step_begin(batch.characters_.data(), batch.inputs_.data(), int32_t(batch.characters_.size()),
                              rays, batch.outputs_.data());
    }
    // The same on caller-owned arrays of count entries; end(hits) writes outputs when given, else
    // pass them to end.
    Result<OpenStep> try_step_begin(mfp_character *const *characters, const mfp_frame_input *inputs, int32_t count,
                                    std::vector<Ray> &rays, mfp_frame_output *outputs = nullptr) {
        return detail::begin_step(core_, characters, inputs, count, rays, outputs);
    }
    // Phase one with its work split across an engine's parallel-for (mfp_step_begin_parallel): the
    // same rays and open step. What the parallel-for threw is rethrown, the step cancelled.
    template <class P, class = std::enable_if_t<is_parallel_for_v<P>>>
    Result<OpenStep> try_step_begin(Batch &batch, std::vector<Ray> &rays, P &&parallel_for) {
        detail::ParallelForCall<P> call{parallel_for};
        Result<OpenStep> open = detail::begin_step(core_, batch.characters_.data(), batch.inputs_.data(),
                                                   int32_t(batch.characters_.size()), rays, batch.outputs_.data(),
                                                   &call.trampoline, &call);
        call.rethrow();  // the step, if open, cancels as the exception leaves
        return open;
    }

#if MFP_CPP_EXCEPTIONS
    // The throwing forms: each is its try_ twin, throwing Error on failure (nothing changed).
    template <class F, class = std::enable_if_t<std::is_invocable_v<F &, RaySpan, HitSpan>>>
    explicit Context(F &&raycast, const mfp_allocator *allocator = nullptr)
        : Context(try_create(std::forward<F>(raycast), allocator).value()) {}
    explicit Context(const Ground &ground, const mfp_allocator *allocator = nullptr)
        : Context(try_create(ground, allocator).value()) {}
    explicit Context(TwoPhaseOnly, const mfp_allocator *allocator = nullptr)
        : Context(try_create(two_phase_only, allocator).value()) {}
    void reserve(int32_t characters) { try_reserve(characters).value(); }
    void step_many(Batch &batch) { try_step_many(batch).value(); }
    void step_many(mfp_character *const *characters, const mfp_frame_input *inputs, mfp_frame_output *outputs,
                   int32_t count) {
        try_step_many(characters, inputs, outputs, count).value();
    }
    OpenStep step_begin(Batch &batch, std::vector<Ray> &rays) { return try_step_begin(batch, rays).value(); }
    template <class P, class = std::enable_if_t<is_parallel_for_v<P>>>
    void step_many(Batch &batch, P &&parallel_for) {
        try_step_many(batch, std::forward<P>(parallel_for)).value();
    }
    template <class P, class = std::enable_if_t<is_parallel_for_v<P>>>
    OpenStep step_begin(Batch &batch, std::vector<Ray> &rays, P &&parallel_for) {
        return try_step_begin(batch, rays, std::forward<P>(parallel_for)).value();
    }
    OpenStep step_begin(mfp_character *const *characters, const mfp_frame_input *inputs, int32_t count,
                        std::vector<Ray> &rays, mfp_frame_output *outputs = nullptr) {
        return try_step_begin(characters, inputs, count, rays, outputs).value();
    }
#endif

    mfp_context *get() const noexcept { return core_ ? core_->context : nullptr; }  // NULL once moved from

private:
    friend class Character;

    explicit Context(std::shared_ptr<detail::ContextCore> core) noexcept : core_(std::move(core)) {}

    static Result<Context> create(std::shared_ptr<detail::ContextCore> core, mfp_raycast_fn fn, void *user,
                                  const mfp_allocator *allocator) {
        mfp_context_def def;
        mfp_context_def_default(&def);
        def.raycast = fn;
        def.raycast_user = user;
        def.allocator = allocator;
        const mfp_status status = mfp_context_create(&def, &core->context);
        if (status != MFP_OK) return Result<Context>::failure(status, "mfp_context_create");
        return Context(std::move(core));
    }

    std::shared_ptr<detail::ContextCore> core_;
};

}  // namespace mfp

#endif

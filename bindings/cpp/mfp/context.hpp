// mfp C++ binding: Context, its raycast callback, and batched stepping.
#ifndef MFP_CPP_CONTEXT_HPP
#define MFP_CPP_CONTEXT_HPP

#include <exception>
#include <functional>
#include <memory>
#include <type_traits>
#include <vector>

#include "error.hpp"
#include "ground.hpp"
#include "values.hpp"

namespace mfp {

// The rays of one raycast call, and the hits to fill: hits[i] answers rays[i] (see mfp_raycast_fn
// for what a hit must hold).
template <class T>
class Span {
public:
    Span(T *data, int32_t size) noexcept : data_(data), size_(size_t(size > 0 ? size : 0)) {}
    T *begin() const noexcept { return data_; }
    T *end() const noexcept { return data_ + size_; }
    T &operator[](size_t i) const noexcept { return data_[i]; }
    size_t size() const noexcept { return size_; }
    T *data() const noexcept { return data_; }

private:
    T *data_;
    size_t size_;
};
using RaySpan = Span<const mfp_ray>;
using HitSpan = Span<mfp_hit>;

// The engine's ground query: fill every hit. To fail the step (MFP_ERR_CALLBACK, nothing changes),
// throw: the exception is caught before it reaches C, and the step rethrows it after the library
// returns.
using Raycaster = std::function<void(RaySpan rays, HitSpan hits)>;

namespace detail {
// What a Context and all of its Characters share; it outlives them all, so the C context is
// destroyed only when nothing can reach it any more, whatever order objects die in.
struct ContextCore {
    mfp_context *context = nullptr;
    Raycaster raycast;               // empty for a context on a Ground
    std::exception_ptr pending;      // what the raycaster threw during the current step

    ~ContextCore() { mfp_context_destroy(context); }

    static int32_t trampoline(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) noexcept {
        ContextCore *core = static_cast<ContextCore *>(user);
        try {
            core->raycast(RaySpan(rays, count), HitSpan(hits, count));
            return 0;
        } catch (...) {
            core->pending = std::current_exception();
            return 1;
        }
    }

    // After a call that may have run the raycaster: its exception first, then the status.
    void finish(mfp_status status, const char *function) {
        if (pending) std::rethrow_exception(std::exchange(pending, nullptr));
        check(status, function);
    }
};
}  // namespace detail

class Character;

// Characters stepped together: one mfp_step_many call casts all their rays in one raycast call.
// Add characters once, then each frame fill input(i), step, and read output(i). It holds raw
// handles: every added Character must live as long as the batch is stepped. Stepping allocates
// nothing.
class Batch {
public:
    // Returns the character's index in the batch (mfp_ray.character in the raycaster).
    size_t add(const Character &character);
    size_t size() const noexcept { return characters_.size(); }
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
    // On any callable void(RaySpan, HitSpan): a lambda over the engine's physics, say.
    template <class F, class = std::enable_if_t<std::is_invocable_v<F &, RaySpan, HitSpan>>>
    explicit Context(F &&raycast, const mfp_allocator *allocator = nullptr) {
        core_ = std::make_shared<detail::ContextCore>();
        core_->raycast = Raycaster(std::forward<F>(raycast));
        create(&detail::ContextCore::trampoline, core_.get(), allocator);
    }
    // On the reference ground, which the library then casts into directly (no C++ in between).
    // The ground must outlive the context and its characters.
    explicit Context(const Ground &ground, const mfp_allocator *allocator = nullptr) {
        core_ = std::make_shared<detail::ContextCore>();
        create(&mfp_ground_raycast, ground.get(), allocator);
    }

    // Grows the stepping scratch for this many characters up front (see mfp_context_reserve).
    void reserve(int32_t characters) { detail::check(mfp_context_reserve(get(), characters), "mfp_context_reserve"); }

    // Steps every character of the batch with one mfp_step_many: all or nothing.
    void step_many(Batch &batch) {
        step_many(batch.characters_.data(), batch.inputs_.data(), batch.outputs_.data(),
                  int32_t(batch.characters_.size()));
    }
    // The same on caller-owned arrays of count entries each.
    void step_many(mfp_character *const *characters, const mfp_frame_input *inputs, mfp_frame_output *outputs,
                   int32_t count) {
        core("mfp_step_many").finish(mfp_step_many(get(), characters, inputs, outputs, count), "mfp_step_many");
    }

    mfp_context *get() const noexcept { return core_ ? core_->context : nullptr; }  // NULL once moved from

private:
    friend class Character;

    detail::ContextCore &core(const char *function) const {
        if (!core_) throw Error(MFP_ERR_NULL, function);
        return *core_;
    }

    void create(mfp_raycast_fn fn, void *user, const mfp_allocator *allocator) {
        mfp_context_def def;
        mfp_context_def_default(&def);
        def.raycast = fn;
        def.raycast_user = user;
        def.allocator = allocator;
        detail::check(mfp_context_create(&def, &core_->context), "mfp_context_create");
    }

    std::shared_ptr<detail::ContextCore> core_;
};

}  // namespace mfp

#endif

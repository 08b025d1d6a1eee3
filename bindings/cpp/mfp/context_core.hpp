// mfp C++ binding: what a Context shares with its Characters and open steps (the C context, the
// raycaster), and the raycaster's types.
#ifndef MFP_CPP_CONTEXT_CORE_HPP
#define MFP_CPP_CONTEXT_CORE_HPP

#include <exception>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>

#include "result.hpp"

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
// returns. A callable that returns bool may instead return false to fail the step, the way to fail
// it without exceptions. (Any such callable is accepted where a Raycaster is.)
using Raycaster = std::function<void(RaySpan rays, HitSpan hits)>;

namespace detail {
// A raycaster as the core calls it: false fails the step.
using RaycastFn = std::function<bool(RaySpan rays, HitSpan hits)>;

// F returning bool as it is; returning anything else (void) as always succeeding.
template <class F>
RaycastFn to_raycast_fn(F &&raycast) {
    if constexpr (std::is_same_v<std::invoke_result_t<F &, RaySpan, HitSpan>, bool>) {
        return RaycastFn(std::forward<F>(raycast));
    } else {
        return [fn = std::decay_t<F>(std::forward<F>(raycast))](RaySpan rays, HitSpan hits) mutable {
            fn(rays, hits);
            return true;
        };
    }
}

// What a Context and all of its Characters and open steps share; it outlives them all, so the C
// context is destroyed only when nothing can reach it any more, whatever order objects die in.
struct ContextCore {
    mfp_context *context = nullptr;
    RaycastFn raycast;                  // empty for a context on a Ground or without a raycaster
    std::shared_ptr<mfp_ground> ground;  // the Ground cast into, kept until the C context is gone
#if MFP_CPP_EXCEPTIONS
    std::exception_ptr pending;  // what the raycaster threw during the current step
#endif

    ~ContextCore() { mfp_context_destroy(context); }

    static int32_t trampoline(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) noexcept {
        ContextCore *core = static_cast<ContextCore *>(user);
#if MFP_CPP_EXCEPTIONS
        try {
            return core->raycast(RaySpan(rays, count), HitSpan(hits, count)) ? 0 : 1;
        } catch (...) {
            core->pending = std::current_exception();
            return 1;
        }
#else
        return core->raycast(RaySpan(rays, count), HitSpan(hits, count)) ? 0 : 1;
#endif
    }

    // After a call that may have run the raycaster: the raycaster's exception is rethrown first;
    // otherwise the call's status.
    Status finish(mfp_status status, const char *function) {
#if MFP_CPP_EXCEPTIONS
        if (pending) std::rethrow_exception(std::exchange(pending, nullptr));
#endif
        return Status(status, function);
    }
};
}  // namespace detail

}  // namespace mfp

#endif

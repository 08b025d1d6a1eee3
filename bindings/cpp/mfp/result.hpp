// mfp C++ binding: Result, what every fallible call returns in its try_ form.
#ifndef MFP_CPP_RESULT_HPP
#define MFP_CPP_RESULT_HPP

#include <optional>
#include <utility>

#include "error.hpp"

namespace mfp {

// The outcome of a try_ call: its value, or the failing status and the C function that gave it
// (the failed call changed nothing). Check ok() (or the bool conversion) before using the value:
// value(), * and -> on a failed Result throw its Error, or abort when built without exceptions.
//
//   mfp::Result<mfp::Context> context = mfp::Context::try_create(ground);
//   if (!context) return log("%s: %s", context.function(), context.name());
template <class T>
class [[nodiscard]] Result {
public:
    // A success holding value.
    Result(T value) : value_(std::move(value)) {}
    // A failure: status (not MFP_OK) from function.
    static Result failure(mfp_status status, const char *function) { return Result(status, function); }

    bool ok() const noexcept { return status_ == MFP_OK; }
    explicit operator bool() const noexcept { return ok(); }
    mfp_status status() const noexcept { return status_; }                // MFP_OK or MFP_ERR_*
    const char *name() const noexcept { return mfp_status_name(status_); } // "MFP_ERR_RANGE", ...
    const char *function() const noexcept { return function_; }            // "" when ok

    // The value; a failure throws (or aborts), never returns.
    T &value() & { return check(), *value_; }
    const T &value() const & { return check(), *value_; }
    T value() && { return check(), std::move(*value_); }
    T &operator*() & { return value(); }
    const T &operator*() const & { return value(); }
    T *operator->() { return &value(); }
    const T *operator->() const { return &value(); }

private:
    Result(mfp_status status, const char *function) : status_(status), function_(function) {}
    void check() const {
        if (!ok()) detail::raise_failure(status_, function_);
    }

    std::optional<T> value_;
    mfp_status status_ = MFP_OK;
    const char *function_ = "";
};

// The outcome of a try_ call with nothing to return but its status.
template <>
class [[nodiscard]] Result<void> {
public:
    // MFP_OK from function, or its failing status.
    Result(mfp_status status, const char *function) noexcept
        : status_(status), function_(status == MFP_OK ? "" : function) {}
    // A success.
    Result() noexcept : Result(MFP_OK, "") {}

    bool ok() const noexcept { return status_ == MFP_OK; }
    explicit operator bool() const noexcept { return ok(); }
    mfp_status status() const noexcept { return status_; }
    const char *name() const noexcept { return mfp_status_name(status_); }
    const char *function() const noexcept { return function_; }

    // Insists on success: a failure throws (or aborts).
    void value() const {
        if (!ok()) detail::raise_failure(status_, function_);
    }

private:
    mfp_status status_;
    const char *function_;
};

// A status-only outcome: what a try_ call that only acts returns.
using Status = Result<void>;

namespace detail {
// The outcome of a C call that wrote value: value when status is MFP_OK. (Take the status into a
// variable first: as one argument list the value could be copied before the call wrote it.)
template <class T>
Result<T> outcome(mfp_status status, const char *function, T value) {
    if (status != MFP_OK) return Result<T>::failure(status, function);
    return Result<T>(std::move(value));
}

// A failed Result of another value type, carrying the same status and function.
template <class T, class U>
Result<T> forward_failure(const Result<U> &failed) {
    return Result<T>::failure(failed.status(), failed.function());
}
}  // namespace detail

}  // namespace mfp

#endif

// mfp C++ binding: errors. A failing C call becomes a failed mfp::Result, whose value() throws an
// mfp::Error (or, built without exceptions, reports the failure and aborts).
#ifndef MFP_CPP_ERROR_HPP
#define MFP_CPP_ERROR_HPP

#include "config.hpp"

#include <cstdio>
#include <cstdlib>
#if MFP_CPP_EXCEPTIONS
#include <stdexcept>
#include <string>
#endif

#include <mfp.h>

namespace mfp {

#if MFP_CPP_EXCEPTIONS
// A status code other than MFP_OK from the C ABI. what() is "<function>: <MFP_ERR_...>", so a log
// line says which call failed and how; status() is the code to branch on. The failed call changed
// nothing (the C ABI's guarantee), so the object it was called on is still usable.
class Error : public std::runtime_error {
public:
    Error(mfp_status status, const char *function)
        : std::runtime_error(std::string(function) + ": " + mfp_status_name(status)), status_(status) {}

    mfp_status status() const noexcept { return status_; }           // MFP_ERR_*
    const char *name() const noexcept { return mfp_status_name(status_); } // "MFP_ERR_RANGE", ...

private:
    mfp_status status_;
};
#endif

namespace detail {
// Insisting on a failed call's value: throws Error; without exceptions there is no way to go on,
// so it says which call failed and how on stderr, and aborts.
[[noreturn]] inline void raise_failure(mfp_status status, const char *function) {
#if MFP_CPP_EXCEPTIONS
    throw Error(status, function);
#else
    std::fprintf(stderr, "mfp: %s: %s\n", function, mfp_status_name(status));
    std::abort();
#endif
}
}  // namespace detail

}  // namespace mfp

#endif

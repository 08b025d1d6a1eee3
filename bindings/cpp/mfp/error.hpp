// mfp C++ binding: errors. Every failing C call becomes an mfp::Error.
#ifndef MFP_CPP_ERROR_HPP
#define MFP_CPP_ERROR_HPP

#include <stdexcept>
#include <string>

#include <mfp.h>

namespace mfp {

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

namespace detail {
// Throws Error for anything but MFP_OK.
inline void check(mfp_status status, const char *function) {
    if (status != MFP_OK) throw Error(status, function);
}
}  // namespace detail

}  // namespace mfp

#endif

// mfp C++ binding: Fixed, a Q16.16 value with the library's bits.
#ifndef MFP_CPP_FIXED_HPP
#define MFP_CPP_FIXED_HPP

#include "config.hpp"

#include <cstdint>
#include <cstdlib>
#include <limits>
#if MFP_CPP_EXCEPTIONS
#include <stdexcept>
#endif

#include <mfp.h>

namespace mfp {

// A Q16.16 fixed-point number: the same bits as mfp_fixed (and libfixmath's fix16_t), so arrays of
// Fixed and of mfp_fixed are interchangeable. Arithmetic is integer-only, hence identical on every
// platform, and never overflows silently or invokes undefined behaviour:
// - + and - saturate to [min(), max()];
// - * rounds to nearest, ties away from zero (libfixmath's fix16_mul rounding, bit for bit), and
//   saturates where fix16_mul would return its overflow marker;
// - / rounds the exact quotient to nearest, ties away from zero, and saturates; x / 0 throws
//   std::domain_error, as the C# (DivideByZeroException) and Rust (a panic) bindings fail too
//   (built without exceptions, it aborts).
// The C# and Rust bindings' operators follow the same rules, so clients in different languages
// compute the same bits.
class Fixed {
public:
    constexpr Fixed() noexcept : raw_(0) {}

    // The raw Q16.16 bits: from_raw(65536) is 1.
    static constexpr Fixed from_raw(mfp_fixed raw) noexcept { return Fixed(raw, 0); }
    // An integer, saturated to the Q16.16 range (about +-32768).
    static constexpr Fixed from_int(int32_t value) noexcept { return Fixed(saturate(int64_t(value) * MFP_FIXED_ONE), 0); }
    // Rounded to nearest (ties away from zero), saturated, NaN -> 0: the library's bit-exact
    // conversions, identical on every CPU whatever its floating-point settings.
    static Fixed from_float(float value) noexcept { return Fixed(mfp_fixed_from_float(value), 0); }
    static Fixed from_double(double value) noexcept { return Fixed(mfp_fixed_from_double(value), 0); }

    static constexpr Fixed min() noexcept { return Fixed(std::numeric_limits<int32_t>::min(), 0); }
    static constexpr Fixed max() noexcept { return Fixed(std::numeric_limits<int32_t>::max(), 0); }
    static constexpr Fixed one() noexcept { return Fixed(MFP_FIXED_ONE, 0); }

    constexpr mfp_fixed raw() const noexcept { return raw_; }
    // Exact for double; float rounds to nearest even (both by bit manipulation in the library).
    float to_float() const noexcept { return mfp_fixed_to_float(raw_); }
    double to_double() const noexcept { return mfp_fixed_to_double(raw_); }

    friend constexpr Fixed operator+(Fixed a, Fixed b) noexcept { return Fixed(saturate(int64_t(a.raw_) + b.raw_), 0); }
    friend constexpr Fixed operator-(Fixed a, Fixed b) noexcept { return Fixed(saturate(int64_t(a.raw_) - b.raw_), 0); }
    friend constexpr Fixed operator-(Fixed a) noexcept { return Fixed(saturate(-int64_t(a.raw_)), 0); }
    friend constexpr Fixed operator*(Fixed a, Fixed b) noexcept {
        return Fixed(saturate(divide_rounded(int64_t(a.raw_) * b.raw_, MFP_FIXED_ONE)), 0);
    }
    friend constexpr Fixed operator/(Fixed a, Fixed b) {
        if (b.raw_ == 0) divided_by_zero();
        return Fixed(saturate(divide_rounded(int64_t(a.raw_) * MFP_FIXED_ONE, b.raw_)), 0);
    }
    Fixed &operator+=(Fixed b) noexcept { return *this = *this + b; }
    Fixed &operator-=(Fixed b) noexcept { return *this = *this - b; }
    Fixed &operator*=(Fixed b) noexcept { return *this = *this * b; }
    Fixed &operator/=(Fixed b) { return *this = *this / b; }

    friend constexpr bool operator==(Fixed a, Fixed b) noexcept { return a.raw_ == b.raw_; }
    friend constexpr bool operator!=(Fixed a, Fixed b) noexcept { return a.raw_ != b.raw_; }
    friend constexpr bool operator<(Fixed a, Fixed b) noexcept { return a.raw_ < b.raw_; }
    friend constexpr bool operator<=(Fixed a, Fixed b) noexcept { return a.raw_ <= b.raw_; }
    friend constexpr bool operator>(Fixed a, Fixed b) noexcept { return a.raw_ > b.raw_; }
    friend constexpr bool operator>=(Fixed a, Fixed b) noexcept { return a.raw_ >= b.raw_; }

private:
    constexpr Fixed(mfp_fixed raw, int) noexcept : raw_(raw) {}

    [[noreturn]] static void divided_by_zero() {
#if MFP_CPP_EXCEPTIONS
        throw std::domain_error("mfp::Fixed: division by zero");
#else
        std::abort();
#endif
    }

    static constexpr mfp_fixed saturate(int64_t v) noexcept {
        return v > std::numeric_limits<int32_t>::max()   ? std::numeric_limits<int32_t>::max()
               : v < std::numeric_limits<int32_t>::min() ? std::numeric_limits<int32_t>::min()
                                                         : mfp_fixed(v);
    }
    // n / d rounded half away from zero; |n| < 2^63 and d != 0 here (both operands are 32-bit).
    static constexpr int64_t divide_rounded(int64_t n, int64_t d) noexcept {
        const bool negative = (n < 0) != (d < 0);
        const uint64_t un = n < 0 ? uint64_t(0) - uint64_t(n) : uint64_t(n);
        const uint64_t ud = d < 0 ? uint64_t(0) - uint64_t(d) : uint64_t(d);
        const uint64_t q = (un + ud / 2) / ud;
        return negative ? -int64_t(q) : int64_t(q);
    }

    mfp_fixed raw_;
};

static_assert(sizeof(Fixed) == sizeof(mfp_fixed), "Fixed has mfp_fixed's layout");

}  // namespace mfp

#endif

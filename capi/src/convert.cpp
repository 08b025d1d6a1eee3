// float/double <-> Q16.16 conversion for the C API (mfp.h "conversion").
//
// docs/DESIGN.md, "Integer arithmetic only": these are the only floating-point values in the library, and
// they are converted by bit manipulation of the IEEE-754 binary32/binary64
// representation. No floating-point arithmetic, comparison or conversion is
// performed here (a float/double is only ever copied to or from an integer
// with memcpy), so the results are identical on every platform: x87, any FPU
// rounding mode, flush-to-zero, -ffast-math.
#include <stdint.h>
#include <string.h>

#include "mfp.h"

#include "export.h"

namespace {

// Index of the highest set bit of a non-zero value.
int highest_bit(uint64_t v) {
  int p = 0;
  if (v >> 32) { v >>= 32; p += 32; }
  if (v >> 16) { v >>= 16; p += 16; }
  if (v >> 8) { v >>= 8; p += 8; }
  if (v >> 4) { v >>= 4; p += 4; }
  if (v >> 2) { v >>= 2; p += 2; }
  if (v >> 1) { p += 1; }
  return p;
}

// A finite value whose raw Q16.16 equivalent (value * 65536) is
// (-1)^negative * m * 2^e, with m < 2^54.
struct Scaled {
  bool negative;
  uint64_t m;
  int e;
};

enum class Kind { kFinite, kInfinite, kNaN };

// Decodes an IEEE-754 value of the given exponent and fraction widths.
Kind decode(uint64_t bits, int exp_bits, int frac_bits, Scaled *out) {
  const uint64_t frac_mask = ((uint64_t)1 << frac_bits) - 1;
  const uint64_t exp_max = ((uint64_t)1 << exp_bits) - 1;
  const int bias = (int)(exp_max >> 1);
  const uint64_t frac = bits & frac_mask;
  const uint64_t exp = (bits >> frac_bits) & exp_max;
  out->negative = ((bits >> (frac_bits + exp_bits)) & 1) != 0;
  if (exp == exp_max) return frac ? Kind::kNaN : Kind::kInfinite;
  if (exp == 0) {
    // Zero or subnormal: frac * 2^(1 - bias - frac_bits).
    out->m = frac;
    out->e = 1 - bias - frac_bits + 16;
  } else {
    out->m = frac | ((uint64_t)1 << frac_bits);
    out->e = (int)exp - bias - frac_bits + 16;
  }
  return Kind::kFinite;
}

// |round(m * 2^e)|, halves away from zero; false when it exceeds limit
// (then *mag is not set).
bool rounded_magnitude(uint64_t m, int e, uint64_t limit, uint64_t *mag) {
  if (m == 0) {
    *mag = 0;
    return true;
  }
  if (e >= 0) {
    // limit < 2^32: anything shifted left by 32 or more is over it.
    if (e >= 32 || m > (limit >> e)) return false;
    *mag = m << e;
    return true;
  }
  const int s = -e;
  if (s > 62) {
    // m < 2^54 <= 2^(s - 1): below one half, rounds to zero.
    *mag = 0;
    return true;
  }
  const uint64_t r = (m + ((uint64_t)1 << (s - 1))) >> s;  // m + 2^61 < 2^64
  if (r > limit) return false;
  *mag = r;
  return true;
}

const uint64_t kPositiveLimit = 0x7FFFFFFFu;  // INT32_MAX
const uint64_t kNegativeLimit = 0x80000000u;  // -INT32_MIN

int32_t apply_sign(bool negative, uint64_t mag) {
  // mag <= 2^31 when negative: 0 - mag then fits int32 (INT32_MIN included).
  return negative ? (int32_t)(uint32_t)((uint32_t)0 - (uint32_t)mag) : (int32_t)(uint32_t)mag;
}

// Saturating conversion of a decoded value.
int32_t to_fixed(Kind kind, const Scaled &s) {
  if (kind == Kind::kNaN) return 0;
  if (kind == Kind::kFinite) {
    uint64_t mag;
    if (rounded_magnitude(s.m, s.e, s.negative ? kNegativeLimit : kPositiveLimit, &mag))
      return apply_sign(s.negative, mag);
  }
  return s.negative ? INT32_MIN : INT32_MAX;
}

uint64_t double_bits(double v) {
  uint64_t b;
  memcpy(&b, &v, sizeof b);
  return b;
}

uint32_t float_bits(float v) {
  uint32_t b;
  memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

MFP_EXPORT mfp_fixed mfp_fixed_from_double(double v) {
  Scaled s;
  Kind k = decode(double_bits(v), 11, 52, &s);
  return to_fixed(k, s);
}

MFP_EXPORT mfp_fixed mfp_fixed_from_float(float v) {
  Scaled s;
  Kind k = decode(float_bits(v), 8, 23, &s);
  return to_fixed(k, s);
}

MFP_EXPORT mfp_status mfp_fixed_from_double_checked(double v, mfp_fixed *out) {
  if (!out) return MFP_ERR_NULL;
  Scaled s;
  if (decode(double_bits(v), 11, 52, &s) != Kind::kFinite) return MFP_ERR_RANGE;
  uint64_t mag;
  if (!rounded_magnitude(s.m, s.e, s.negative ? kNegativeLimit : kPositiveLimit, &mag)) return MFP_ERR_RANGE;
  *out = apply_sign(s.negative, mag);
  return MFP_OK;
}

MFP_EXPORT double mfp_fixed_to_double(mfp_fixed v) {
  uint64_t bits = 0;  // +0.0
  if (v != 0) {
    const uint64_t sign = v < 0 ? 1 : 0;
    const uint64_t mag = v < 0 ? (uint64_t)0 - (uint64_t)(int64_t)v : (uint64_t)v;  // <= 2^31
    const int p = highest_bit(mag);
    // value = mag * 2^-16 = 1.f * 2^(p - 16), exact: p <= 31 < 52.
    const uint64_t frac = (mag << (52 - p)) & (((uint64_t)1 << 52) - 1);
    const uint64_t exp = (uint64_t)(p - 16 + 1023);
    bits = (sign << 63) | (exp << 52) | frac;
  }
  double d;
  memcpy(&d, &bits, sizeof d);
  return d;
}

MFP_EXPORT float mfp_fixed_to_float(mfp_fixed v) {
  uint32_t bits = 0;  // +0.0f
  if (v != 0) {
    const uint32_t sign = v < 0 ? 1 : 0;
    uint64_t mag = v < 0 ? (uint64_t)0 - (uint64_t)(int64_t)v : (uint64_t)v;  // <= 2^31
    int p = highest_bit(mag);
    uint64_t sig;  // 24-bit significand, implicit bit included
    if (p <= 23) {
      sig = mag << (23 - p);
    } else {
      // Round to nearest, ties to even, on the bits below the 24 kept.
      const int s = p - 23;
      sig = mag >> s;
      const uint64_t rest = mag & (((uint64_t)1 << s) - 1);
      const uint64_t half = (uint64_t)1 << (s - 1);
      if (rest > half || (rest == half && (sig & 1))) ++sig;
      if (sig >> 24) {  // carried into a new binade
        sig >>= 1;
        ++p;
      }
    }
    // |value| in [2^-16, 2^15]: always a normal float.
    const uint32_t exp = (uint32_t)(p - 16 + 127);
    bits = (sign << 31) | (exp << 23) | ((uint32_t)sig & 0x7FFFFFu);
  }
  float f;
  memcpy(&f, &bits, sizeof f);
  return f;
}

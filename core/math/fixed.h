// Q16.16 scalar arithmetic on libfixmath's fix16_t.
//
// fix16_t is the number format. mul() is an inlined copy of fix16_mul's
// rounding and overflow rule (tests prove it bit-identical); fraction() is
// fix16_div's result for 0 <= a < b, likewise proven. add_sat/sub_sat are
// plain clamps of the exact sum: they equal fix16_sadd/ssub everywhere
// except fix16_sadd(0, INT32_MIN), which libfixmath saturates to INT32_MAX.
// Nothing here keeps state: libfixmath's cached trig is never used
// (docs/DESIGN.md, "What libfixmath provides").
#pragma once

#include <stdint.h>

#include <libfixmath/fix16.h>

#include "platform.h"

namespace mfp::core {

using fx = fix16_t;

constexpr fx kOne = 0x00010000;
constexpr fx kHalf = 0x00008000;
constexpr fx kMax = INT32_MAX;
constexpr fx kMin = INT32_MIN;
// What fix16_mul/fix16_div return on overflow.
constexpr fx kOverflow = INT32_MIN;

constexpr fx from_int(int32_t v) { return (fx)(v * kOne); }

// Saturates a 64-bit raw value to the fix16 range. Written as one unsigned range test that is
// expected to pass: it runs for nearly every operation of a step, and almost never clamps.
constexpr fx saturate(int64_t v) {
  if (MFP_LIKELY((uint64_t)v + 0x80000000u <= 0xFFFFFFFFu)) return (fx)v;
  return v < 0 ? kMin : kMax;
}

// v / 2^bits (bits >= 1) rounded half away from zero: a negative v's half is one less, and v >> 63
// (-1 for it, else 0) takes that one off without a comparison. |v| below 2^63 - 2^(bits - 1).
constexpr int64_t shift_round_half_away(int64_t v, int bits) {
  return (v + ((int64_t)1 << (bits - 1)) + (v >> 63)) >> bits;
}

// Rounds a raw Q32.32 value to Q16.16 by the fix16_mul rule (halves away
// from zero), without saturating. |v| must stay below 2^63 - 2^15, which any
// sum of a few int32 products does.
constexpr int64_t round_q32_wide(int64_t v) { return shift_round_half_away(v, 16); }

// The same, saturated to the fix16 range instead of reporting overflow.
constexpr fx round_q32(int64_t product) { return saturate(round_q32_wide(product)); }

// Bit-identical to fix16_mul: round half away from zero, kOverflow when the
// result does not fit.
inline fx mul(fx a, fx b) {
  int64_t product = (int64_t)a * b;
  uint32_t upper = (uint32_t)(product >> 47);
  if (product < 0) {
    if (~upper) return kOverflow;
    product--;  // so that -1/2 rounds away from zero, as fix16_mul does
  } else if (upper) {
    return kOverflow;
  }
  // Unsigned, so the one wrap fix16_mul relies on (a result of exactly
  // 2^31 - 1 rounding up to kOverflow) is defined behaviour here.
  uint32_t result = (uint32_t)(product >> 16);
  result += (uint32_t)((product & 0x8000) >> 15);
  return (fx)result;
}

// Like mul, but saturates. Used where a product may legitimately exceed the
// range (ray lengths from hostile but accepted settings).
inline fx mul_sat(fx a, fx b) { return round_q32((int64_t)a * b); }

// An overflowing sum or difference has the sign of a.
inline fx add_sat(fx a, fx b) {
  fx r;
  if (MFP_LIKELY(!add_overflows(a, b, &r))) return r;
  return a < 0 ? kMin : kMax;
}
inline fx sub_sat(fx a, fx b) {
  fx r;
  if (MFP_LIKELY(!sub_overflows(a, b, &r))) return r;
  return a < 0 ? kMin : kMax;
}

inline fx abs(fx a) { return a < 0 ? (a == kMin ? kMax : -a) : a; }
inline fx min(fx a, fx b) { return a < b ? a : b; }
inline fx max(fx a, fx b) { return a > b ? a : b; }
inline fx clamp(fx v, fx lo, fx hi) { return v < lo ? lo : (v > hi ? hi : v); }

// a + (b - a) * t, t in 0..1, in 64 bits: exact endpoints, and a and b may
// be the full range apart.
inline fx lerp(fx a, fx b, fx t) {
  return saturate((int64_t)a + round_q32_wide(((int64_t)b - a) * t));
}

// n / d rounded half away from zero, d > 0.
inline int64_t div_round(int64_t n, int64_t d) {
  int64_t q = n / d;
  int64_t r = n % d;
  if (r < 0) r = -r;
  if (2 * r >= d) q += n < 0 ? -1 : 1;
  return q;
}

// a / b for 0 <= a < b (a fraction of one), exactly as fix16_div gives it. Below 2^20 raw (16.0)
// that is a 2^16 / b rounded half up, one 64-bit division here, where libfixmath (built at -O0)
// does a long division: 5 against 14.5 ns, on the step's chain. From 2^20 on, fix16_div's first
// estimate leaves it an ulp high at times, so it is called itself (test_fixed_math: test_fraction).
inline fx fraction(fx a, fx b) {
  if (b >= ((fx)1 << 20)) return fix16_div(a, b);
  return (fx)div_round((int64_t)a * 65536, b);
}

// |v| as unsigned: exact for INT64_MIN too.
inline uint64_t magnitude(int64_t v) { return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v; }

// Moves v toward target by at most step (step >= 0).
inline fx move_toward(fx v, fx target, fx step) {
  if (v < target) return (int64_t)target - v <= step ? target : v + step;
  if (v > target) return (int64_t)v - target <= step ? target : v - step;
  return v;
}

}  // namespace mfp::core

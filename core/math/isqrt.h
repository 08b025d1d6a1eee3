// Integer square roots, correctly rounded, with no state.
//
// The vector code takes lengths of Q32.32 sums of squares: the square root of
// a Q32.32 value is a Q16.16 value, so isqrt_round(sum) is a length with one
// rounding. This stands in for no libfixmath function (fix16_sqrt takes a
// Q16.16 argument and is not correctly rounded at halves; we never call it).
//
// Inline, because normalisation calls it on every step's hot path.
#pragma once

#include <stdint.h>

#include <array>
#include <cstddef>

#include "platform.h"

namespace mfp::core {

namespace isqrt_detail {

// Digit-by-digit integer square root: slow, but constexpr, so it only builds the table below.
constexpr uint64_t digit_sqrt(uint64_t v) {
  uint64_t result = 0, bit = (uint64_t)1 << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= result + bit) {
      v -= result + bit;
      result = (result >> 1) + bit;
    } else {
      result >>= 1;
    }
    bit >>= 2;
  }
  return result;
}

// 1 / sqrt((i + 1/2) / 256) in Q30 for the top byte i (64..255) of a normalised argument, the
// middle of its interval (so within 2^-8 over it): sqrt(2^69 / (2i + 1)); and its square over
// 2^30, the first Newton step's first product, which so leaves the chain of every root (each
// y below 2^31, so the square below 2^62 and the quotient below 2^32).
struct RsqrtSeed {
  uint32_t y, y_squared;
};
constexpr std::array<RsqrtSeed, 256> make_rsqrt_table() {
  std::array<RsqrtSeed, 256> t{};
  for (int i = 64; i < 256; ++i) {
    const uint64_t y = digit_sqrt(((uint64_t)1 << 62) / (uint64_t)(2 * i + 1) * 128);
    t[(std::size_t)i] = RsqrtSeed{(uint32_t)y, (uint32_t)((y * y) >> 30)};
  }
  return t;
}
// Built at compile time: read-only data, no state, one copy for the program (C++17 inline).
inline constexpr std::array<RsqrtSeed, 256> kRsqrtQ30 = make_rsqrt_table();

}  // namespace isqrt_detail

// 1 / sqrt(x / 2^32) in Q30 for x in [2^30, 2^32) (so in (2^30, 2^31]), within a relative 2^-29:
// the table's 8 bits and two Newton steps y (3 - x y^2) / 2, each doubling them, multiplications
// only. (Measured: within 2^-29.6 of the truth at every table interval's ends and 10^8 random x.)
inline uint64_t rsqrt_q30(uint64_t x) {
  const isqrt_detail::RsqrtSeed &seed = isqrt_detail::kRsqrtQ30[x >> 24];
  uint64_t y = seed.y;
  uint64_t t = (x * seed.y_squared) >> 32;  // the first step's x (y^2 >> 30) >> 32
  y = (y * (((uint64_t)3 << 30) - t)) >> 31;
  t = (x * ((y * y) >> 30)) >> 32;
  y = (y * (((uint64_t)3 << 30) - t)) >> 31;
  return y;
}

// Where isqrt_floor and the normalisations (wide_normalize.h) both start, for v >= 1: the even
// shift that brings v's top bit into the top two (so the root scales by a whole power of two), and
// y = rsqrt_q30 of the top 32 bits of v << shift, 1 / sqrt(v 2^shift / 2^64) in Q30. A length and
// a direction of the same vector share it.
struct RsqrtEstimate {
  int shift;
  uint64_t y;
};
inline RsqrtEstimate rsqrt_estimate(uint64_t v) {
  const int shift = count_leading_zeros(v) & ~1;
  return RsqrtEstimate{shift, rsqrt_q30((v << shift) >> 32)};
}

// floor(sqrt(v)) for v >= 2, from rsqrt_estimate(v).
inline uint32_t isqrt_floor(uint64_t v, RsqrtEstimate estimate) {
  // Multiplications only: 1/sqrt, sqrt = m / sqrt(m), one correction by the residual, then the
  // exact +-1 settled by integer squares. Exact for every input whatever the estimate (and 2.4x
  // faster than Newton's iteration with its divisions).
  const uint64_t m = v << estimate.shift;  // [2^62, 2^64)
  const uint64_t x = m >> 32;              // m / 2^64 in Q32: [2^30, 2^32)
  const uint64_t y = estimate.y;           // 1/sqrt(m / 2^64) in Q30
  uint64_t s = (x * y) >> 30;              // sqrt(m), within a few units
  if (s > 0xFFFFFFFFu) s = 0xFFFFFFFFu;
  // s + (m - s^2) / (2 s), with 1 / (2 s) = y / 2^63; |m - s^2| < 2^40.
  const int64_t e = (int64_t)(m - s * s);
  const int64_t c = e >= 0 ? (int64_t)(((uint64_t)(e >> 7) * y) >> 56) : -(int64_t)(((uint64_t)(-e >> 7) * y) >> 56);
  s = (uint64_t)((int64_t)s + c);
  if (s > 0xFFFFFFFFu) s = 0xFFFFFFFFu;
  while (s * s > m) --s;
  while (s < 0xFFFFFFFFu && (s + 1) * (s + 1) <= m) ++s;
  return (uint32_t)(s >> (estimate.shift >> 1));
}

// floor(sqrt(v)) for every 64-bit v.
inline uint32_t isqrt_floor(uint64_t v) { return v < 2 ? (uint32_t)v : isqrt_floor(v, rsqrt_estimate(v)); }

// sqrt(v) rounded to the nearest integer (exact halves cannot occur), from floor(sqrt(v)).
inline uint64_t round_root(uint64_t v, uint64_t r) {
  // Round up when v >= (r + 1/2)^2 = r^2 + r + 1/4, i.e. v - r^2 > r
  // (integers). r^2 + r cannot overflow: r < 2^32.
  return (v - r * r > r) ? r + 1 : r;
}

// sqrt(v) rounded to the nearest integer. Returns a 33-bit value for v near 2^64, hence uint64_t.
inline uint64_t isqrt_round(uint64_t v) {
  if (v < 2) return v;
  const RsqrtEstimate e = rsqrt_estimate(v);
  const int down = e.shift >> 1;
  if (down < 4) return round_root(v, isqrt_floor(v, e));
  // Below 2^56 (lengths of positions and the like) the root is rounded straight from the
  // estimate, and one test of integer squares settles it: s is within 13 units of sqrt(v << shift)
  // (the estimate's 2^-29 and x's truncation, times s < 2^32), less than the 2^down that one unit
  // of the root is there, so r is at most one off. r rounds sqrt(v) exactly when
  // (r - 1/2)^2 < v < (r + 1/2)^2, i.e. -r < v - r^2 <= r in integers. This leaves isqrt_floor's
  // correction and round_root's square off the chain of the two-bone solve's bone lengths (8% of
  // the solve). The one shared root of distance_and_direction keeps round_root(isqrt_floor): with
  // this there, the leg-solve step ran 6% slower.
  const uint64_t m = v << e.shift;
  const uint64_t s = ((m >> 32) * e.y) >> 30;  // sqrt(m), within 13
  uint64_t r = (s + ((uint64_t)1 << (down - 1))) >> down;
  const int64_t off = (int64_t)(v - r * r);  // |off| < 2^57: r below 2^28 + 1
  if (off <= -(int64_t)r) --r;
  else if (off > (int64_t)r) ++r;
  return r;
}

}  // namespace mfp::core

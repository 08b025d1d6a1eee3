#include "math/trig.h"

namespace mfp::core {
namespace {

// Work in Q2.30 with 64-bit products (no __int128: i686 and armhf lack it).
// The series' rounding stays below 2^-26, far under one Q16.16 ulp (2^-16).
constexpr int kFrac = 30;
constexpr int64_t kQOne = (int64_t)1 << kFrac;
// round(pi / 180 * 2^44)
constexpr int64_t kRadPerDegQ44 = 307041569098LL;

int64_t mulq(int64_t a, int64_t b) { return shift_round_half_away(a * b, kFrac); }

// Radians (Q30) of a Q16.16 angle in [0, 45] degrees: Q16 * Q44 = Q60.
int64_t to_radians(int64_t degrees_q16) {
  return (degrees_q16 * kRadPerDegQ44 + ((int64_t)1 << 29)) >> 30;
}

// Taylor series on [0, pi/4], seven terms from the first (x^p / p!): each term is the last
// times -x^2 / ((n)(n + 1)). The first omitted term is below 2^-40 there.
int64_t taylor_series(int64_t x, int64_t first_term, int first_power) {
  const int64_t x2 = mulq(x, x);
  int64_t term = first_term, sum = first_term;
  for (int n = first_power + 1; n <= first_power + 11; n += 2) {
    term = -mulq(term, x2) / (n * (n + 1));
    sum += term;
  }
  return sum;
}

int64_t sin_series(int64_t x) { return taylor_series(x, x, 1); }
int64_t cos_series(int64_t x) { return taylor_series(x, kQOne, 0); }

struct SinCos {
  int64_t s, c;  // Q30
};

// Exact range reduction in Q16.16 degrees: 360, 90 and 45 are exact.
SinCos sincos(fx degrees) {
  const int64_t full = (int64_t)360 * kOne;
  const int64_t quarter = (int64_t)90 * kOne;
  const int64_t eighth = (int64_t)45 * kOne;
  int64_t a = (int64_t)degrees % full;
  if (a < 0) a += full;
  int quadrant = (int)(a / quarter);
  int64_t r = a - quadrant * quarter;  // [0, 90)
  int64_t s, c;
  if (r <= eighth) {
    int64_t x = to_radians(r);
    s = sin_series(x);
    c = cos_series(x);
  } else {
    int64_t x = to_radians(quarter - r);
    s = cos_series(x);
    c = sin_series(x);
  }
  switch (quadrant) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

fx q30_to_fx(int64_t v) {
  return saturate(shift_round_half_away(v, kFrac - 16));
}

}  // namespace

fx sin_deg(fx degrees) { return q30_to_fx(sincos(degrees).s); }
fx cos_deg(fx degrees) { return q30_to_fx(sincos(degrees).c); }

fx tan_deg(fx degrees) {
  SinCos sc = sincos(degrees);
  if (sc.c == 0) return sc.s >= 0 ? kMax : kMin;
  // s / c in Q16.16, rounded half away from zero; |s| <= 2^30 so s << 16 fits.
  int64_t n = sc.s * kOne;
  int64_t q = n / sc.c;
  int64_t rem = n % sc.c;
  int64_t abs_rem = rem < 0 ? -rem : rem;
  int64_t abs_c = sc.c < 0 ? -sc.c : sc.c;
  if (2 * abs_rem >= abs_c) q += ((n < 0) != (sc.c < 0)) ? -1 : 1;
  return saturate(q);
}

}  // namespace mfp::core

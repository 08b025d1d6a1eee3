// The core's integer math (core/math/fixed.h, isqrt, trig, vec3, quat,
// wide_normalize) against libfixmath, exact integer identities and double.
//
// Expectations never come from the code under test: scalar rounding is
// checked bit for bit against libfixmath or an independent integer formula
// (division and remainder, not shifts); square roots and lengths by the exact
// identities (r-1/2)^2 <= v < (r+1/2)^2 in 128-bit arithmetic built from
// 64-bit halves (no __int128: the suite also runs on i686 and armhf);
// trigonometry, directions and rotations against double. Sweeps are seeded
// and reproducible; each test counts its failures, prints the first few and
// the worst error, then asserts.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
// This cmocka.h (1.1.x) has no extern "C" guard of its own.
extern "C" {
#include <cmocka.h>
}

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libfixmath/fix16.h>

#include "math/fixed.h"
#include "foot_placement.h"
#include "ground/wide_math.h"
#include "math/isqrt.h"
#include "math/quat.h"
#include "math/trig.h"
#include "math/vec3.h"
#include "math/wide_normalize.h"

using mfp::core::fx;

namespace {

// ------------------------------------------------------------- utilities

struct Rng {  // splitmix64
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  uint32_t u32() { return (uint32_t)(next() >> 32); }
  int32_t i32() { return (int32_t)u32(); }
  // Uniform in [0, n).
  uint64_t below(uint64_t n) { return next() % n; }
  // Uniform in [lo, hi].
  int64_t range(int64_t lo, int64_t hi) { return lo + (int64_t)below((uint64_t)(hi - lo) + 1); }
  // A random int32 of random magnitude: uniform within +-2^b, b in 0..31.
  int32_t scaled32() {
    int b = (int)below(32);
    int64_t lim = ((int64_t)1 << b);
    int64_t v = range(-lim, lim);
    if (v > INT32_MAX) v = INT32_MAX;
    return (int32_t)v;
  }
  // Uniform in [-1, 1].
  double unit() { return ((double)(next() >> 11) / 9007199254740992.0) * 2.0 - 1.0; }
};

Rng rng = {0x6D66702D6D617468ull};

// Failure bookkeeping: count, print the first few.
long g_failures;
void failf(const char *what, const char *fmt, ...) {
  if (g_failures++ < 8) {
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "FAIL %s: ", what);
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
  }
}
void begin() { g_failures = 0; }
void end() { assert_int_equal(g_failures, 0); }

struct Worst {
  const char *name;
  double max = 0;
  long n = 0;
  void add(double e) {
    e = fabs(e);
    if (e > max) max = e;
    ++n;
  }
  void print() const { printf("  %-34s max %.4f ulp over %ld cases\n", name, max, n); }
};

double d(fx v) { return (double)v / 65536.0; }

// p / 65536 rounded half away from zero, by division and remainder.
int64_t div65536_round(int64_t p) {
  int64_t q = p / 65536, r = p % 65536;
  if (r >= 32768) ++q;
  if (r <= -32768) --q;
  return q;
}
fx sat(int64_t v) { return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : (fx)v); }

// Unsigned 128-bit values from 64-bit halves.
struct U128 {
  uint64_t hi, lo;
};
bool operator<(U128 a, U128 b) { return a.hi != b.hi ? a.hi < b.hi : a.lo < b.lo; }
bool operator<=(U128 a, U128 b) { return !(b < a); }
U128 operator+(U128 a, U128 b) {
  U128 r = {a.hi + b.hi, a.lo + b.lo};
  if (r.lo < a.lo) ++r.hi;
  return r;
}
U128 mul64(uint64_t a, uint64_t b) {
  uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32, b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
  uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
  return {p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (p00 & 0xFFFFFFFFu) | (mid << 32)};
}
U128 times4(U128 a) { return {(a.hi << 2) | (a.lo >> 62), a.lo << 2}; }
uint64_t mag(int64_t v) { return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v; }
U128 sq(int64_t v) { return mul64(mag(v), mag(v)); }

// Is r the correctly rounded square root of s, i.e. (2r-1)^2 <= 4s < (2r+1)^2
// (lower bound 0 for r = 0)?
bool is_rounded_sqrt(U128 s, uint64_t r) {
  U128 four_s = times4(s);
  U128 upper = mul64(2 * r + 1, 2 * r + 1);
  if (!(four_s < upper)) return false;
  if (r == 0) return true;
  return mul64(2 * r - 1, 2 * r - 1) <= four_s;
}

// ------------------------------------------------------------- scalars

const int32_t kEdges[] = {
    0, 1, -1, 2, -2, 3, -3, 0x7FFF, -0x7FFF, 0x8000, -0x8000, 0x8001, -0x8001, 0xFFFF, -0xFFFF,
    0x10000, -0x10000, 0x10001, -0x10001, 0x18000, -0x18000, 0x7FFFFF, -0x800000, 11863283, -11863283,
    11863284, -11863284, 0x1000000, -0x1000000, 0x40000000, -0x40000000, INT32_MAX, INT32_MIN,
    INT32_MAX - 1, INT32_MIN + 1, 0x7FFF8000, -0x7FFF8000, 181 << 16, -(181 << 16), 182 << 16, -(182 << 16),
    16777472, 8388480, -16777472, -8388480};

// fix16_mul's contract, independently: round half away from zero; the
// overflow value (INT32_MIN) when the rounded result does not fit.
fx exact_mul(fx a, fx b) {
  int64_t r = div65536_round((int64_t)a * b);
  return (r > INT32_MAX || r < INT32_MIN) ? INT32_MIN : (fx)r;
}

void check_mul(fx a, fx b) {
  fx got = mfp::core::mul(a, b), lib = fix16_mul(a, b), exact = exact_mul(a, b);
  if (got != lib || got != exact)
    failf("mul", "a=%ld b=%ld: mfp %ld fix16_mul %ld exact %ld", (long)a, (long)b, (long)got, (long)lib, (long)exact);
}

void test_mul(void **) {
  begin();
  long n = 0;
  for (int32_t a : kEdges)
    for (int32_t b : kEdges) {
      check_mul(a, b);
      ++n;
    }
  // Random operands of random magnitudes (most products in range).
  for (int i = 0; i < 1500000; ++i, ++n) check_mul(rng.scaled32(), rng.scaled32());
  // Uniform operands (most products overflow).
  for (int i = 0; i < 200000; ++i, ++n) check_mul(rng.i32(), rng.i32());
  // Products at the overflow boundary +-2^47 and at exact halves.
  for (int i = 0; i < 200000; ++i, ++n) {
    int64_t a = rng.range(1, INT32_MAX);
    int64_t b = ((int64_t)1 << 47) / a + rng.range(-3, 3);
    if (b > INT32_MAX) continue;
    check_mul((fx)a, (fx)b);
    check_mul((fx)-a, (fx)b);
    check_mul((fx)a, (fx)-b);
    check_mul((fx)-a, (fx)-b);
  }
  for (int i = 0; i < 200000; ++i, ++n) {
    // a * b = odd * 2^15: exactly half an ulp, both signs.
    int j = (int)rng.below(16);
    int64_t odd = (int64_t)(rng.below(1 << 15) * 2 + 1);
    fx a = (fx)((int64_t)1 << j), b = (fx)(odd << (15 - j));
    check_mul(a, b);
    check_mul(-a, b);
    check_mul(b, -a);
  }
  // The overflow boundary exactly: (2^32 - 1) * 2^15 rounds to 2^31.
  check_mul(16777472, 8388480);
  check_mul(INT32_MIN, 65536);
  check_mul(INT32_MIN, 65537);
  check_mul(INT32_MIN, 65535);
  printf("  mul: %ld pairs bit-identical to fix16_mul and the exact rule\n", n);
  end();
}

// The reference ground's div_q16: round(num 2^16 / den), halves up, or false past limit, checked
// by the exact 128-bit identity (2t - 1) den <= num 2^17 < (2t + 1) den. Numerators on both sides
// of 2^47, where it takes one division or two.
void test_div_q16(void **) {
  begin();
  long n = 0, refused = 0;
  for (int i = 0; i < 2000000; ++i) {
    const int64_t num = (int64_t)(rng.next() >> (2 + rng.below(62)));
    const int64_t den = 1 + (int64_t)(rng.next() >> (17 + rng.below(47)));
    const int64_t limit = i % 3 ? ((int64_t)1 << 46) - 1 : (int64_t)(rng.next() >> (18 + rng.below(46)));
    int64_t t = -7;
    ++n;
    const U128 twice = mul64((uint64_t)num, (uint64_t)1 << 17);
    if (!mfp::core::div_q16(num, den, limit, &t)) {
      ++refused;
      // Refused: the rounded quotient must exceed limit, i.e. (2 limit + 1) den <= num 2^17.
      if (t != -7 || twice < mul64(2 * (uint64_t)limit + 1, (uint64_t)den))
        failf("div_q16", "%lld / %lld refused under limit %lld", (long long)num, (long long)den, (long long)limit);
      continue;
    }
    const bool above = t > 0 && twice < mul64(2 * (uint64_t)t - 1, (uint64_t)den);
    if (t < 0 || t > limit || above || !(twice < mul64(2 * (uint64_t)t + 1, (uint64_t)den)))
      failf("div_q16", "%lld / %lld (limit %lld): %lld", (long long)num, (long long)den, (long long)limit, (long long)t);
  }
  printf("  div_q16: %ld quotients (%ld past their limit), correctly rounded\n", n, refused);
  end();
}

// fraction(a, b) for 0 <= a < b: fix16_div's result bit for bit. Every a for divisors at the
// edges (the pelvis ease time, powers of two, 2^20 - 1 below the switch to fix16_div itself,
// 2^20 past it) and random pairs of random magnitudes; fix16_div's own rounding is checked
// against the exact rule where fraction relies on it (below 2^20).
void check_fraction(fx a, fx b) {
  const fx got = mfp::core::fraction(a, b), lib = fix16_div(a, b);
  if (got != lib) failf("fraction", "%ld / %ld: mfp %ld fix16_div %ld", (long)a, (long)b, (long)got, (long)lib);
  if (b < (1 << 20) && a >= 0) {
    // (2q - 1) b <= a 2^17 < (2q + 1) b: a 2^16 / b rounded half up.
    const int64_t twice = (int64_t)a * 131072, q = lib;
    if (!((2 * q - 1) * b <= twice && twice < (2 * q + 1) * b))
      failf("fraction", "%ld / %ld: fix16_div %ld is not rounded half up", (long)a, (long)b, (long)lib);
  }
}

void test_fraction(void **) {
  begin();
  long n = 0;
  const fx divisors[] = {1, 2, 3, 9830, 13107, 65535, 65536, 65537, 1 << 19, (1 << 20) - 1, 1 << 20};
  for (fx b : divisors)
    for (fx a = 0; a < b; ++a, ++n) check_fraction(a, b);
  for (int i = 0; i < 3000000; ++i, ++n) {
    const fx b = (fx)(1 + rng.below((uint64_t)1 << (1 + rng.below(30))));
    const fx a = (fx)rng.below((uint64_t)b);
    check_fraction(a, b);
    check_fraction(-a, b);  // no caller's, but fix16_div's answer too
  }
  printf("  fraction: %ld pairs bit-identical to fix16_div\n", n);
  end();
}

void test_add_sub_sat(void **) {
  begin();
  long n = 0;
  auto check = [&](fx a, fx b) {
    ++n;
    // The one pair where libfixmath is wrong: fix16_sadd(0, INT32_MIN) returns
    // INT32_MAX, because fix16_add's legitimate result INT32_MIN equals
    // fix16_overflow. Checked separately in test_add_sat_zero_plus_min.
    if (!(a == 0 && b == INT32_MIN) && mfp::core::add_sat(a, b) != fix16_sadd(a, b))
      failf("add_sat", "a=%ld b=%ld: mfp %ld fix16_sadd %ld", (long)a, (long)b, (long)mfp::core::add_sat(a, b),
            (long)fix16_sadd(a, b));
    if (mfp::core::sub_sat(a, b) != fix16_ssub(a, b))
      failf("sub_sat", "a=%ld b=%ld: mfp %ld fix16_ssub %ld", (long)a, (long)b, (long)mfp::core::sub_sat(a, b),
            (long)fix16_ssub(a, b));
    // And the exact rule.
    if (mfp::core::add_sat(a, b) != sat((int64_t)a + b) || mfp::core::sub_sat(a, b) != sat((int64_t)a - b))
      failf("add/sub_sat exact", "a=%ld b=%ld", (long)a, (long)b);
  };
  for (int32_t a : kEdges)
    for (int32_t b : kEdges) check(a, b);
  for (int i = 0; i < 500000; ++i) check(rng.i32(), rng.i32());
  for (int i = 0; i < 500000; ++i) check(rng.scaled32(), rng.scaled32());
  for (int i = 0; i < 100000; ++i) {  // sums at the saturation boundaries
    fx a = rng.i32();
    int64_t b = (a >= 0 ? (int64_t)INT32_MAX - a : (int64_t)INT32_MIN - a) + rng.range(-2, 2);
    if (b >= INT32_MIN && b <= INT32_MAX) check(a, (fx)b);
    int64_t c = (a >= 0 ? (int64_t)a - INT32_MAX : (int64_t)a - INT32_MIN) + rng.range(-2, 2);
    if (c >= INT32_MIN && c <= INT32_MAX) check(a, (fx)c);
  }
  printf("  add_sat/sub_sat: %ld pairs bit-identical to fix16_sadd/fix16_ssub\n", n);
  end();
}

// fix16_sadd(0, INT32_MIN) is INT32_MAX (a libfixmath quirk: fix16_add's
// result INT32_MIN is mistaken for fix16_overflow, and a >= 0 picks the
// maximum). mfp::core::add_sat returns the true sum, INT32_MIN. This pins both
// facts down; which one the project wants is the lead's decision (see report).
void test_add_sat_zero_plus_min(void **) {
  assert_int_equal(fix16_sadd(0, INT32_MIN), INT32_MAX);
  assert_int_equal(fix16_sadd(INT32_MIN, 0), INT32_MIN);
  assert_int_equal(mfp::core::add_sat(0, INT32_MIN), INT32_MIN);
  assert_int_equal(mfp::core::add_sat(INT32_MIN, 0), INT32_MIN);
}

void test_round_q32(void **) {
  begin();
  long n = 0;
  auto check = [&](int64_t p) {
    ++n;
    fx want = sat(div65536_round(p));
    if (mfp::core::round_q32(p) != want) failf("round_q32", "p=%lld: want %ld got %ld", (long long)p, (long)want, (long)mfp::core::round_q32(p));
  };
  // Exact halves and neighbours at every scale, both signs.
  for (int64_t k = -70000; k <= 70000; ++k) {
    check(k * 65536 + 32768);
    check(k * 65536 + 32767);
    check(k * 65536 + 32769);
    check(k * 65536 - 32768);
    check(k * 65536);
  }
  for (int i = 0; i < 1000000; ++i) {
    int b = (int)rng.below(63);  // |p| < 2^62: any product of two int32 (round_q32's domain)
    int64_t lim = (int64_t)1 << b;
    check(rng.range(-lim, lim - 1));
  }
  // The saturation boundaries.
  const int64_t edges[] = {(int64_t)INT32_MAX * 65536 + 32767, (int64_t)INT32_MAX * 65536 + 32768,
                           (int64_t)INT32_MIN * 65536 - 32767, (int64_t)INT32_MIN * 65536 - 32768,
                           (int64_t)INT32_MIN * 65536 - 32769, (int64_t)1 << 62, -((int64_t)1 << 62), 0, -1, 1};
  for (int64_t p : edges) check(p);
  assert_int_equal(mfp::core::round_q32((int64_t)INT32_MAX * 65536 + 32768), INT32_MAX);
  assert_int_equal(mfp::core::round_q32(-32768), -1);
  assert_int_equal(mfp::core::round_q32(-32767), 0);
  assert_int_equal(mfp::core::round_q32(32768), 1);
  assert_int_equal(mfp::core::round_q32(98304), 2);  // 1.5 -> 2
  assert_int_equal(mfp::core::round_q32(163840), 3); // 2.5 -> 3 (not to even)
  printf("  round_q32: %ld values exact\n", n);
  end();
}

void check_lerp(fx a, fx b, fx t) {
  fx want = sat((int64_t)a + div65536_round(((int64_t)b - a) * t));
  fx got = mfp::core::lerp(a, b, t);
  if (got != want) failf("lerp", "a=%ld b=%ld t=%ld: want %ld got %ld", (long)a, (long)b, (long)t, (long)want, (long)got);
  if (t == 0 && got != a) failf("lerp t=0", "a=%ld b=%ld got %ld", (long)a, (long)b, (long)got);
  if (t == 65536 && got != b) failf("lerp t=1", "a=%ld b=%ld got %ld", (long)a, (long)b, (long)got);
}

void test_lerp_move_toward(void **) {
  begin();
  long n = 0;
  for (int i = 0; i < 1000000; ++i, ++n) {
    fx a = (i & 1) ? rng.i32() : rng.scaled32(), b = (i & 2) ? rng.i32() : rng.scaled32();
    fx t = (fx)rng.range(0, 65536);
    if (i % 16 == 0) t = 0;
    if (i % 16 == 1) t = 65536;
    if (i % 16 == 2) t = 32768;
    // |b - a| >= 2^31: see test_lerp_far_apart.
    if ((int64_t)b - a <= INT32_MAX && (int64_t)b - a >= -(int64_t)INT32_MAX) check_lerp(a, b, t);

    fx step = (i & 4) ? (fx)rng.range(0, INT32_MAX) : (fx)rng.range(0, 1 << (int)rng.below(31));
    int64_t gap = (int64_t)b - a;
    fx mwant = (gap >= -(int64_t)step && gap <= step) ? b : (fx)(gap > 0 ? (int64_t)a + step : (int64_t)a - step);
    fx mgot = mfp::core::move_toward(a, b, step);
    if (mgot != mwant)
      failf("move_toward", "v=%ld target=%ld step=%ld: want %ld got %ld", (long)a, (long)b, (long)step, (long)mwant, (long)mgot);
  }
  assert_int_equal(mfp::core::move_toward(INT32_MIN, INT32_MAX, INT32_MAX), -1);
  assert_int_equal(mfp::core::move_toward(INT32_MAX, INT32_MIN, INT32_MAX), 0);
  assert_int_equal(mfp::core::move_toward(5, 5, 0), 5);
  assert_int_equal(mfp::core::move_toward(5, 9, 4), 9);
  assert_int_equal(mfp::core::move_toward(5, 9, 3), 8);
  assert_int_equal(mfp::core::lerp(0, 3, 32768), 2);                   // 1.5 ulp -> 2
  assert_int_equal(mfp::core::lerp(0, -3, 32768), -2);
  printf("  lerp/move_toward: %ld cases exact\n", n);
  end();
}

// lerp works in 64 bits: a and b may be the whole range apart, and the
// endpoints are exact. lerp(-2^30, 2^30, 1.0) spans +-16384 m, the C
// boundary's range.
void test_lerp_far_apart(void **) {
  begin();
  const fx one = mfp::core::kOne, h = (fx)1 << 30;
  check_lerp(-h, h, one);
  check_lerp(h, -h, one);
  check_lerp(1579267140, -910123189, one);
  check_lerp(INT32_MIN, INT32_MAX, one);
  check_lerp(INT32_MAX, INT32_MIN, one);
  check_lerp(INT32_MIN, INT32_MAX, one / 2);  // -2^31 + round((2^32 - 1) / 2) = 0; gives -1
  for (int i = 0; i < 200000; ++i) check_lerp(rng.i32(), rng.i32(), (fx)rng.range(0, 65536));
  end();
}

// ------------------------------------------------------------ isqrt

void check_isqrt(uint64_t v) {
  uint64_t f = mfp::core::isqrt_floor(v);
  // f^2 <= v < (f+1)^2
  if (!(mul64(f, f) <= U128{0, v}) || !(U128{0, v} < mul64(f + 1, f + 1)))
    failf("isqrt_floor", "v=%llu got %llu", (unsigned long long)v, (unsigned long long)f);
  uint64_t r = mfp::core::isqrt_round(v);
  if (!is_rounded_sqrt(U128{0, v}, r)) failf("isqrt_round", "v=%llu got %llu", (unsigned long long)v, (unsigned long long)r);
}

void test_isqrt(void **) {
  begin();
  long n = 0;
  for (uint64_t v = 0; v < (1u << 20); ++v, ++n) check_isqrt(v);
  // Perfect squares, their neighbours and the rounding boundaries k^2 + k
  // (rounds down) and k^2 + k + 1 (up), k stepping by a prime over 32 bits.
  for (uint64_t k = 1; k < ((uint64_t)1 << 32); k += 40009) {
    uint64_t s = k * k;
    const uint64_t vs[] = {s - 2, s - 1, s, s + 1, s + 2, s + k - 1, s + k, s + k + 1, s + 2 * k, s + 2 * k + 1};
    for (uint64_t v : vs) {
      check_isqrt(v);
      ++n;
    }
  }
  // Below 2^56 isqrt_round rounds from the estimate and corrects by one: the boundaries densely.
  for (uint64_t k = 1; k < ((uint64_t)1 << 28); k += 997) {
    const uint64_t s = k * k;
    const uint64_t vs[] = {s - 1, s, s + 1, s + k - 1, s + k, s + k + 1, s - k, s - k + 1};
    for (uint64_t v : vs) {
      check_isqrt(v);
      ++n;
    }
  }
  for (int i = 0; i < 600000; ++i, ++n) {
    int b = (int)rng.below(64);
    uint64_t v = rng.next() >> b;
    check_isqrt(v);
  }
  const uint64_t m = 0xFFFFFFFFull;  // the largest 32-bit root
  const uint64_t edges[] = {0, 1, 2, 3, 4, 5, UINT64_MAX, UINT64_MAX - 1, m * m, m * m - 1, m * m + 1,
                            m * m + m, m * m + m + 1, (uint64_t)1 << 63, ((uint64_t)1 << 62) - 1, (uint64_t)1 << 62};
  for (uint64_t v : edges) {
    check_isqrt(v);
    ++n;
  }
  assert_int_equal(mfp::core::isqrt_floor(UINT64_MAX), 0xFFFFFFFFu);
  assert_true(mfp::core::isqrt_round(UINT64_MAX) == (uint64_t)1 << 32);
  assert_true(mfp::core::isqrt_round(m * m + m) == m);
  assert_true(mfp::core::isqrt_round(m * m + m + 1) == m + 1);
  assert_true(mfp::core::isqrt_round(2) == 1 && mfp::core::isqrt_round(3) == 2 && mfp::core::isqrt_round(0) == 0);
  printf("  isqrt_floor/isqrt_round: %ld values exact\n", n);
  end();
}

// ------------------------------------------------------------- trig

const double kPi = 3.14159265358979323846;

// sin and cos of raw degrees, exact range reduction (fmod is exact).
void exact_sincos(fx deg, double *s, double *c) {
  double r = fmod(d(deg), 360.0) * (kPi / 180.0);
  *s = sin(r);
  *c = cos(r);
}

// Claimed (trig.cpp) bound on the Q30 sine and cosine before the final
// rounding; the tan tolerance below propagates it through s / c.
const double kSinCosErr = 0x1p-26;

Worst w_sin{"sin_deg (vs double)"}, w_cos{"cos_deg (vs double)"}, w_tan{"tan_deg abs, |tan| <= 1"},
    w_tan_rel{"tan_deg, err / (1 + tan^2)"};

void check_trig(fx deg) {
  double s, c;
  exact_sincos(deg, &s, &c);
  double es = mfp::core::sin_deg(deg) - s * 65536.0, ec = mfp::core::cos_deg(deg) - c * 65536.0;
  w_sin.add(es);
  w_cos.add(ec);
  // trig.h claims 1 ulp; trig.cpp's Q30 error bound (kSinCosErr) gives half
  // an ulp plus 65536 * 2^-26 = 2^-10 ulp, and that is what is held here.
  const double sc_tol = 0.5 + 65536.0 * kSinCosErr;
  if (fabs(es) > sc_tol) failf("sin_deg", "deg raw %ld (%.9f): err %.4f ulp", (long)deg, d(deg), es);
  if (fabs(ec) > sc_tol) failf("cos_deg", "deg raw %ld (%.9f): err %.4f ulp", (long)deg, d(deg), ec);

  fx t = mfp::core::tan_deg(deg);
  // The poles (odd multiples of 90 degrees): the sign of double's tiny
  // cosine there is arbitrary. Checked exactly in test_trig.
  if ((int64_t)deg % (90 * 65536) == 0 && ((int64_t)deg / (90 * 65536)) % 2 != 0) return;
  double exact = s / c;  // |error| ~ 1e-16 relative, far below the tolerance
  // s and c each within kSinCosErr: tan within kSinCosErr * (|s| + |c|) / c^2
  // <= kSinCosErr * sqrt(2) * (1 + tan^2), plus the final rounding.
  double tol = 0.5 + 1e-9 + 65536.0 * kSinCosErr * sqrt(2.0) * (1.0 + exact * exact);
  double want = exact * 65536.0;
  if (want > (double)INT32_MAX + tol) {
    if (t != INT32_MAX) failf("tan_deg saturation", "deg raw %ld: tan %.3f got %ld", (long)deg, exact, (long)t);
    return;
  }
  if (want < (double)INT32_MIN - tol) {
    if (t != INT32_MIN) failf("tan_deg saturation", "deg raw %ld: tan %.3f got %ld", (long)deg, exact, (long)t);
    return;
  }
  double clamped = want > INT32_MAX ? INT32_MAX : (want < INT32_MIN ? INT32_MIN : want);
  double e = t - clamped;
  if (fabs(exact) <= 1.0) w_tan.add(e);
  w_tan_rel.add((fabs(e) > 0.5 ? fabs(e) - 0.5 : 0.0) / (1.0 + exact * exact));
  if (fabs(e) > tol) failf("tan_deg", "deg raw %ld (%.9f): tan %.9f err %.4f ulp, tol %.4f", (long)deg, d(deg), exact, e, tol);
}

void test_trig(void **) {
  begin();
  const int64_t lim = (int64_t)720 * 65536;
  for (int64_t v = -lim; v <= lim; v += 37) check_trig((fx)v);
  // Every multiple of 45 degrees in +-32768 (the whole input range), +-3 raw.
  for (int64_t k = -728; k <= 728; ++k)
    for (int j = -3; j <= 3; ++j) {
      int64_t v = k * 45 * 65536 + j;
      if (v >= INT32_MIN && v <= INT32_MAX) check_trig((fx)v);
    }
  for (int i = 0; i < 100000; ++i) check_trig(rng.i32());
  // Just inside +-90 degrees, where tan is near saturation.
  for (int j = 1; j < 20000; ++j) {
    check_trig((fx)(90 * 65536 - j));
    check_trig((fx)(-90 * 65536 + j));
    check_trig((fx)(270 * 65536 - j));
  }
  check_trig(INT32_MAX);
  check_trig(INT32_MIN);
  w_sin.print();
  w_cos.print();
  w_tan.print();
  printf("  %-34s max %.3g ulp (tolerance uses %.3g ulp)\n", w_tan_rel.name, w_tan_rel.max,
         65536.0 * kSinCosErr * sqrt(2.0));
  // Exact values.
  const fx one = mfp::core::kOne;
  assert_int_equal(mfp::core::sin_deg(0), 0);
  assert_int_equal(mfp::core::cos_deg(0), one);
  assert_int_equal(mfp::core::sin_deg(30 * one), one / 2);
  assert_int_equal(mfp::core::cos_deg(60 * one), one / 2);
  assert_int_equal(mfp::core::sin_deg(90 * one), one);
  assert_int_equal(mfp::core::cos_deg(90 * one), 0);
  assert_int_equal(mfp::core::sin_deg(-90 * one), -one);
  assert_int_equal(mfp::core::sin_deg(180 * one), 0);
  assert_int_equal(mfp::core::cos_deg(180 * one), -one);
  assert_int_equal(mfp::core::sin_deg(45 * one), 46341);  // 46340.950
  assert_int_equal(mfp::core::cos_deg(-45 * one), 46341);
  assert_int_equal(mfp::core::sin_deg(-30 * one), -one / 2);
  assert_int_equal(mfp::core::cos_deg(720 * one + 60 * one), one / 2);
  assert_int_equal(mfp::core::tan_deg(45 * one), one);
  assert_int_equal(mfp::core::tan_deg(-45 * one), -one);
  assert_int_equal(mfp::core::tan_deg(135 * one), -one);
  assert_int_equal(mfp::core::tan_deg(0), 0);
  assert_int_equal(mfp::core::tan_deg(180 * one), 0);
  assert_int_equal(mfp::core::tan_deg(90 * one), INT32_MAX);
  assert_int_equal(mfp::core::tan_deg(-270 * one), INT32_MAX);
  assert_int_equal(mfp::core::tan_deg(-90 * one), INT32_MIN);
  assert_int_equal(mfp::core::tan_deg(270 * one), INT32_MIN);
  assert_int_equal(mfp::core::tan_deg(60 * one), 113512);  // 1.7320508 * 65536 = 113511.68
  end();
}

// ------------------------------------------------------------- vec3

Worst w_norm_dir{"normalize direction (per comp.)"}, w_norm_len{"normalize |out| - 1"},
    w_wide_dir{"normalize(wide3) direction"};

// length: the correctly rounded sqrt of the exact sum of squares, saturated.
void check_length_of(fx got, int64_t x, int64_t y, int64_t z, const char *what) {
  U128 s = sq(x) + sq(y) + sq(z);
  U128 four_s = times4(s);
  const uint64_t m = (uint64_t)INT32_MAX;
  if (mul64(2 * m + 1, 2 * m + 1) <= four_s) {  // the rounded length exceeds INT32_MAX
    if (got != INT32_MAX) failf(what, "(%lld, %lld, %lld): want saturation, got %ld", (long long)x, (long long)y, (long long)z, (long)got);
    return;
  }
  if (got < 0 || !is_rounded_sqrt(s, (uint64_t)got))
    failf(what, "(%lld, %lld, %lld): got %ld, not the rounded length (%.3f)", (long long)x, (long long)y, (long long)z,
          (long)got, sqrt((double)x * x + (double)y * y + (double)z * z));
}

mfp::core::vec3 random_vec(int kind) {
  switch (kind) {
    case 0: return {rng.i32(), rng.i32(), rng.i32()};                      // huge
    case 1: return {rng.scaled32(), rng.scaled32(), rng.scaled32()};       // mixed scales
    case 2: return {(fx)rng.range(-1000, 1000), (fx)rng.range(-1000, 1000), (fx)rng.range(-1000, 1000)};  // tiny
    case 3: {  // near +-2^31
      auto big = [] { fx v = (fx)(INT32_MAX - (int32_t)rng.below(1 << 20)); return (rng.next() & 1) ? v : -v; };
      return {big(), big(), big()};
    }
    default: {  // one dominant component
      mfp::core::vec3 v = {(fx)rng.range(-3, 3), (fx)rng.range(-3, 3), (fx)rng.range(-3, 3)};
      fx *c = kind % 3 == 0 ? &v.x : (kind % 3 == 1 ? &v.y : &v.z);
      *c = rng.i32();
      return v;
    }
  }
}

void test_vec3_length_distance(void **) {
  begin();
  long n = 0;
  for (int i = 0; i < 400000; ++i, ++n) {
    mfp::core::vec3 v = random_vec(i % 7);
    check_length_of(mfp::core::length(v), v.x, v.y, v.z, "length");
    mfp::core::vec3 a = random_vec((i / 7) % 7), b = random_vec(i % 5);
    check_length_of(mfp::core::distance(a, b), (int64_t)a.x - b.x, (int64_t)a.y - b.y, (int64_t)a.z - b.z, "distance");
  }
  const fx M = INT32_MAX, m = INT32_MIN;
  const mfp::core::vec3 edges[] = {{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, {1, 1, 1}, {m, 0, 0}, {m, m, m}, {M, M, M}, {M, 0, 0},
                             {m, M, m}, {46340, 46341, 0}, {3 << 16, 4 << 16, 0}};
  for (const mfp::core::vec3 &a : edges) {
    check_length_of(mfp::core::length(a), a.x, a.y, a.z, "length");
    for (const mfp::core::vec3 &b : edges)
      check_length_of(mfp::core::distance(a, b), (int64_t)a.x - b.x, (int64_t)a.y - b.y, (int64_t)a.z - b.z, "distance");
  }
  assert_int_equal(mfp::core::length({3 << 16, 4 << 16, 0}), 5 << 16);
  assert_int_equal(mfp::core::length({1, 1, 1}), 2);  // sqrt(3) = 1.73
  assert_int_equal(mfp::core::length({m, 0, 0}), INT32_MAX);
  assert_int_equal(mfp::core::distance({M, M, M}, {m, m, m}), INT32_MAX);
  assert_int_equal(mfp::core::distance({-5, 7, 1}, {-5, 7, 1}), 0);
  printf("  length/distance: %ld vectors each, correctly rounded (exact 128-bit check)\n", n);
  end();
}

// distance_exceeds, length_exceeds and length_below compare squares instead of taking the root;
// they must give length()'s answer (proven correctly rounded above) for every input and limit,
// the limits right at the length and the clamped kMax included.
void check_comparisons(mfp::core::vec3 a, mfp::core::vec3 b, fx limit, long *n) {
  using namespace mfp::core;
  const fx d = distance(a, b), l = length(a);
  ++*n;
  if (distance_exceeds(a, b, limit) != (d > limit))
    failf("distance_exceeds", "(%d, %d, %d)-(%d, %d, %d) vs %d: distance %d", a.x, a.y, a.z, b.x, b.y, b.z, limit, d);
  if (length_exceeds(a, limit) != (l > limit))
    failf("length_exceeds", "(%d, %d, %d) vs %d: length %d", a.x, a.y, a.z, limit, l);
  if (length_below(a, limit) != (l < limit))
    failf("length_below", "(%d, %d, %d) vs %d: length %d", a.x, a.y, a.z, limit, l);
}

void test_vec3_length_comparisons(void **) {
  begin();
  long n = 0;
  const fx M = INT32_MAX;
  for (int i = 0; i < 300000; ++i) {
    const mfp::core::vec3 a = random_vec(i % 7), b = random_vec((i / 7) % 7);
    const fx d = mfp::core::distance(a, b), l = mfp::core::length(a);
    const fx limits[] = {d, l, d - 1, l - 1, d == M ? M : d + 1, l == M ? M : l + 1, rng.i32(),
                         0, -1, M, M - 1, (fx)rng.below(1 << 16)};
    for (fx limit : limits) check_comparisons(a, b, limit, &n);
  }
  printf("  distance_exceeds/length_exceeds/length_below: %ld comparisons, all as length() answers\n", n);
  end();
}

// length_and_direction and distance_and_direction share one sum of squares and one reciprocal
// root; they must give exactly what the separate length / distance and normalize calls give, on
// the shared path (components below 2^30) and off it.
void test_length_and_direction(void **) {
  using namespace mfp::core;
  begin();
  long n = 0, shared = 0;
  for (int i = 0; i < 400000; ++i) {
    const vec3 a = random_vec(i % 7), b = i % 3 ? random_vec((i / 7) % 7) : vec3{a.x + (fx)rng.range(-3, 3), a.y, a.z};
    const vec3 v = sub(b, a);
    ++n;
    shared += ((int64_t)b.x - a.x < (1 << 30) && (int64_t)a.x - b.x < (1 << 30) && (int64_t)b.y - a.y < (1 << 30) &&
               (int64_t)a.y - b.y < (1 << 30) && (int64_t)b.z - a.z < (1 << 30) && (int64_t)a.z - b.z < (1 << 30));
    const vec3 untouched = {12345, -6789, 1};
    vec3 unit = untouched, want_unit = untouched, unit2 = untouched, want_unit2 = untouched;
    fx d = -1, l = -1;
    const bool ok = distance_and_direction(a, b, &d, &unit), want_ok = normalize(sub(b, a), &want_unit);
    if (ok != want_ok || d != distance(a, b) || !(unit == want_unit))
      failf("distance_and_direction", "(%d, %d, %d) to (%d, %d, %d): %d (%d, %d, %d) vs %d (%d, %d, %d)", a.x, a.y, a.z,
            b.x, b.y, b.z, d, unit.x, unit.y, unit.z, distance(a, b), want_unit.x, want_unit.y, want_unit.z);
    const bool ok2 = length_and_direction(v, &l, &unit2), want_ok2 = normalize(v, &want_unit2);
    if (ok2 != want_ok2 || l != length(v) || !(unit2 == want_unit2))
      failf("length_and_direction", "(%d, %d, %d): %d vs %d", v.x, v.y, v.z, l, length(v));
  }
  fx l = -1;
  vec3 unit = {7, 7, 7};
  assert_false(length_and_direction(kZero3, &l, &unit));
  assert_int_equal(l, 0);
  assert_int_equal(unit.x, 7);
  printf("  length/distance_and_direction: %ld cases (%ld on the shared path), as the separate calls\n", n, shared);
  end();
}

// clamp_elevation limits v's elevation out of the plane normal to up to theta. Its shortcut (no
// root while the rise is inside the limit of a lower bound of the length) must not change a bit,
// so every answer is compared with the plain formula; and for moderate vectors the answer is
// compared with the same clamp in double, within the roundings' 2 + 2 tan(theta) ulps.
mfp::core::vec3 plain_clamp_elevation(mfp::core::vec3 v, mfp::core::vec3 up, fx tan_limit) {
  using namespace mfp::core;
  const fx rise = dot(v, up);
  const vec3 flat = sub(v, scale(up, rise));
  const fx limit = mul_sat(length(flat), tan_limit);
  if (rise > limit) return add(flat, scale(up, limit));
  if (rise < -limit) return sub(flat, scale(up, limit));
  return v;
}

void test_clamp_elevation(void **) {
  using namespace mfp::core;
  begin();
  long n = 0, clamped = 0;
  double worst = 0;
  for (int i = 0; i < 400000; ++i) {
    vec3 up = {0, kOne, 0};
    if (i % 4) normalize(vec3{rng.scaled32(), rng.scaled32(), rng.scaled32()}, &up);
    const bool moderate = i % 3 != 0;
    vec3 v = moderate ? vec3{(fx)rng.range(-(10 << 16), 10 << 16), (fx)rng.range(-(10 << 16), 10 << 16),
                             (fx)rng.range(-(10 << 16), 10 << 16)}
                      : random_vec(i % 7);
    if (i % 8 == 0) v.y = 0;  // level along up = (0, 1, 0): no rise at all
    const fx tan_limit = i % 5 == 0 ? (fx)rng.range(0, 60 << 16) : tan_deg((fx)rng.range(0, 89 << 16));
    const vec3 got = clamp_elevation(v, up, tan_limit), want = plain_clamp_elevation(v, up, tan_limit);
    ++n;
    if (!(got == want))
      failf("clamp_elevation", "v (%d, %d, %d) up (%d, %d, %d) tan %d: (%d, %d, %d), plainly (%d, %d, %d)", v.x, v.y,
            v.z, up.x, up.y, up.z, tan_limit, got.x, got.y, got.z, want.x, want.y, want.z);
    if (!moderate) continue;
    const double u[3] = {up.x / 65536.0, up.y / 65536.0, up.z / 65536.0}, w[3] = {v.x / 65536.0, v.y / 65536.0, v.z / 65536.0};
    const double t = tan_limit / 65536.0, rise = w[0] * u[0] + w[1] * u[1] + w[2] * u[2];
    const double flat[3] = {w[0] - u[0] * rise, w[1] - u[1] * rise, w[2] - u[2] * rise};
    const double limit = sqrt(flat[0] * flat[0] + flat[1] * flat[1] + flat[2] * flat[2]) * t;
    const double r = rise > limit ? limit : (rise < -limit ? -limit : rise);
    clamped += r != rise;
    const double tol = (2 + 2 * t) / 65536.0;
    for (int k = 0; k < 3; ++k) {
      const double e = fabs((&got.x)[k] / 65536.0 - (flat[k] + u[k] * r));
      worst = e > worst ? e : worst;
      if (e > tol) failf("clamp_elevation vs double", "v (%d, %d, %d) tan %d: component %d off by %.3g m", v.x, v.y, v.z, tan_limit, k, e);
    }
  }
  printf("  clamp_elevation: %ld cases (%ld clamped), as the plain formula; worst %.2f ulp from double\n", n, clamped,
         worst * 65536.0);
  end();
}

// vec3.h claims half an ulp plus 2^-12, and this holds it to that: the
// sum of squares is shifted so its top 32 bits feed the estimate (as if the
// largest component were scaled to >= 2^29), and each component multiplied by a
// reciprocal square root within a relative 2^-29 (isqrt.h), with the sum's
// low 32 bits dropped (2^-31), so the error before the one rounding is about
// 65536 * 2^-28.7 = 2^-12.7 ulp. The same bound serves every user of
// normalize_components (quat normalise, mul, nlerp, rotation_between).
const double kNormTol = 0.5 + 0x1p-12;

// The exact direction of v in doubles, as Q16.16.
void check_direction(const int64_t *v, const int32_t *out, int n, Worst &w, const char *what) {
  double dv[4], len2 = 0;
  for (int i = 0; i < n; ++i) {
    dv[i] = (double)v[i];
    len2 += dv[i] * dv[i];
  }
  double len = sqrt(len2);
  double out2 = 0;
  for (int i = 0; i < n; ++i) {
    double e = out[i] - dv[i] / len * 65536.0;
    w.add(e);
    if (fabs(e) > kNormTol)
      failf(what, "component %d of (%lld, %lld, %lld): err %.4f ulp", i, (long long)v[0], (long long)v[1], (long long)v[2], e);
    out2 += (double)out[i] * out[i];
  }
  double le = sqrt(out2) - 65536.0;
  w_norm_len.add(le);
  if (fabs(le) > 2.0) failf(what, "(%lld, %lld, %lld): |out| off by %.4f ulp", (long long)v[0], (long long)v[1], (long long)v[2], le);
}

void test_vec3_normalize(void **) {
  begin();
  long n = 0;
  for (int i = 0; i < 500000; ++i) {
    mfp::core::vec3 v = random_vec(i % 7);
    if (i % 11 == 0) v = {(fx)rng.range(-1, 1), (fx)rng.range(-1, 1), (fx)rng.range(-1, 1)};  // tiniest
    if (v.x == INT32_MIN) v.x = INT32_MIN + 1;  // so that -v exists
    if (v.y == INT32_MIN) v.y = INT32_MIN + 1;
    if (v.z == INT32_MIN) v.z = INT32_MIN + 1;
    mfp::core::vec3 out = {12345, 23456, 34567}, neg_out = out;
    bool ok = mfp::core::normalize(v, &out);
    if (v.x == 0 && v.y == 0 && v.z == 0) {
      if (ok || out.x != 12345 || out.y != 23456 || out.z != 34567) failf("normalize zero", "returned true or touched out");
      continue;
    }
    ++n;
    if (!ok) {
      failf("normalize", "false for non-zero (%ld, %ld, %ld)", (long)v.x, (long)v.y, (long)v.z);
      continue;
    }
    int64_t vv[3] = {v.x, v.y, v.z};
    int32_t oo[3] = {out.x, out.y, out.z};
    check_direction(vv, oo, 3, w_norm_dir, "normalize");
    mfp::core::vec3 nv = {-v.x, -v.y, -v.z};
    if (!mfp::core::normalize(nv, &neg_out) || neg_out.x != -out.x || neg_out.y != -out.y || neg_out.z != -out.z)
      failf("normalize(-v)", "(%ld, %ld, %ld): not -normalize(v)", (long)v.x, (long)v.y, (long)v.z);
  }
  // INT32_MIN components.
  {
    const fx m = INT32_MIN;
    const mfp::core::vec3 vs[] = {{m, 0, 0}, {m, m, m}, {m, INT32_MAX, 1}, {0, m, -1}};
    for (const mfp::core::vec3 &v : vs) {
      mfp::core::vec3 out = {};
      assert_true(mfp::core::normalize(v, &out));
      int64_t vv[3] = {v.x, v.y, v.z};
      int32_t oo[3] = {out.x, out.y, out.z};
      check_direction(vv, oo, 3, w_norm_dir, "normalize");
    }
  }
  // Wide vectors: Q32.32 cross products (up to +-2^62) and tiny ones.
  for (int i = 0; i < 300000; ++i) {
    int b = (int)rng.below(63);
    int64_t lim = (int64_t)1 << b;
    mfp::core::wide3 v = {rng.range(-lim, lim - 1), rng.range(-lim, lim - 1), rng.range(-lim, lim - 1)};
    if (i % 5 == 0) v.y >>= rng.below(40);
    mfp::core::vec3 out = {1, 2, 3}, neg_out;
    bool ok = mfp::core::normalize(v, &out);
    if (v.x == 0 && v.y == 0 && v.z == 0) {
      if (ok || out.x != 1 || out.y != 2 || out.z != 3) failf("normalize(wide3) zero", "returned true or touched out");
      continue;
    }
    ++n;
    int64_t vv[3] = {v.x, v.y, v.z};
    int32_t oo[3] = {out.x, out.y, out.z};
    if (!ok) failf("normalize(wide3)", "false for non-zero");
    check_direction(vv, oo, 3, w_wide_dir, "normalize(wide3)");
    if (!mfp::core::normalize(mfp::core::wide3{-v.x, -v.y, -v.z}, &neg_out) || neg_out.x != -out.x || neg_out.y != -out.y ||
        neg_out.z != -out.z)
      failf("normalize(-wide3)", "(%lld, %lld, %lld): not -normalize(v)", (long long)v.x, (long long)v.y, (long long)v.z);
  }
  mfp::core::vec3 out = {7, 8, 9};
  assert_false(mfp::core::normalize(mfp::core::kZero3, &out));
  assert_false(mfp::core::normalize(mfp::core::wide3{0, 0, 0}, &out));
  assert_true(out.x == 7 && out.y == 8 && out.z == 9);
  assert_true(mfp::core::normalize(mfp::core::vec3{0, -1, 0}, &out));
  assert_true(out.x == 0 && out.y == -65536 && out.z == 0);
  assert_true(mfp::core::normalize(mfp::core::vec3{0, 0, INT32_MIN}, &out));
  assert_true(out.x == 0 && out.y == 0 && out.z == -65536);
  assert_true(mfp::core::normalize(mfp::core::vec3{5, 5, 0}, &out));
  assert_true(out.x == 46341 && out.y == 46341 && out.z == 0);
  w_norm_dir.print();
  w_wide_dir.print();
  w_norm_len.print();
  printf("  normalize: %ld non-zero vectors\n", n);
  end();
}

void test_vec3_cross_dot(void **) {
  begin();
  long n = 0;
  const int64_t lim = (int64_t)1 << 30;  // cross_raw's documented input range (+-16384 m)
  for (int i = 0; i < 500000; ++i, ++n) {
    mfp::core::vec3 a, b;
    if (i & 1) {
      a = {(fx)rng.range(-lim, lim), (fx)rng.range(-lim, lim), (fx)rng.range(-lim, lim)};
      b = {(fx)rng.range(-lim, lim), (fx)rng.range(-lim, lim), (fx)rng.range(-lim, lim)};
    } else {
      a = {rng.scaled32() / 2, rng.scaled32() / 2, rng.scaled32() / 2};
      b = {rng.scaled32() / 2, rng.scaled32() / 2, rng.scaled32() / 2};
    }
    // Exact: each product < 2^60, sums of three < 2^62.
    int64_t cx = (int64_t)a.y * b.z - (int64_t)a.z * b.y, cy = (int64_t)a.z * b.x - (int64_t)a.x * b.z,
            cz = (int64_t)a.x * b.y - (int64_t)a.y * b.x;
    int64_t dt = (int64_t)a.x * b.x + (int64_t)a.y * b.y + (int64_t)a.z * b.z;
    mfp::core::wide3 cr = mfp::core::cross_raw(a, b);
    if (cr.x != cx || cr.y != cy || cr.z != cz) failf("cross_raw", "mismatch");
    mfp::core::vec3 c = mfp::core::cross(a, b);
    if (c.x != sat(div65536_round(cx)) || c.y != sat(div65536_round(cy)) || c.z != sat(div65536_round(cz)))
      failf("cross", "(%ld %ld %ld) x (%ld %ld %ld)", (long)a.x, (long)a.y, (long)a.z, (long)b.x, (long)b.y, (long)b.z);
    if (mfp::core::dot_raw(a, b) != dt) failf("dot_raw", "mismatch");
    if (mfp::core::dot(a, b) != sat(div65536_round(dt))) failf("dot", "mismatch");
    // Identities: a x b is normal to a and b; a x a = 0.
    if (mfp::core::cross_raw(a, a).x != 0 || mfp::core::cross_raw(a, a).y != 0 || mfp::core::cross_raw(a, a).z != 0)
      failf("cross_raw(a, a)", "not zero");
  }
  const fx one = mfp::core::kOne;
  mfp::core::vec3 z = mfp::core::cross({one, 0, 0}, {0, one, 0});
  assert_true(z.x == 0 && z.y == 0 && z.z == one);
  assert_int_equal(mfp::core::dot({one, 2 * one, 3 * one}, {4 * one, -5 * one, 6 * one}), 12 * one);
  assert_int_equal(mfp::core::dot({1, 0, 0}, {32768, 0, 0}), 1);   // half away from zero
  assert_int_equal(mfp::core::dot({-1, 0, 0}, {32768, 0, 0}), -1);
  printf("  cross/dot: %ld pairs exact (components within +-2^30)\n", n);
  end();
}

// dot_raw is exact for components within +-2^31 / sqrt(3), as vec3.h says:
// at that bound three squares still sum below 2^63, and dot saturates.
void test_dot_documented_range(void **) {
  const fx m = 1239850262;  // floor(2^31 / sqrt(3))
  const int64_t sq = (int64_t)m * m;
  assert_true(sq <= INT64_MAX / 3);
  assert_true(mfp::core::dot_raw(mfp::core::vec3{m, m, m}, mfp::core::vec3{m, m, m}) == 3 * sq);
  assert_true(mfp::core::dot_raw(mfp::core::vec3{m, -m, m}, mfp::core::vec3{-m, m, -m}) == -3 * sq);
  assert_int_equal(mfp::core::dot({m, m, m}, {m, m, m}), INT32_MAX);
  assert_int_equal(mfp::core::dot({m, -m, m}, {-m, m, -m}), INT32_MIN);
}

// ------------------------------------------------------------- quat

struct DQ {
  double x, y, z, w;
};
DQ dq(mfp::core::quat q) { return {d(q.x), d(q.y), d(q.z), d(q.w)}; }
DQ dnormalize(DQ q) {
  double n = sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return {q.x / n, q.y / n, q.z / n, q.w / n};
}
DQ dmul(DQ a, DQ b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
// A random unit quaternion (uniform direction in 4D by rejection).
DQ random_dq() {
  for (;;) {
    DQ q = {rng.unit(), rng.unit(), rng.unit(), rng.unit()};
    double n2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
    if (n2 > 1e-4 && n2 <= 1.0) return dnormalize(q);
  }
}
fx round_fx(double v) { return (fx)lround(v * 65536.0); }
mfp::core::quat to_fx(DQ q) { return {round_fx(q.x), round_fx(q.y), round_fx(q.z), round_fx(q.w)}; }
// The rotation matrix of a unit quaternion, row-major.
void dmatrix(DQ q, double m[3][3]) {
  double x = q.x, y = q.y, z = q.z, w = q.w;
  m[0][0] = 1 - 2 * (y * y + z * z);
  m[0][1] = 2 * (x * y - z * w);
  m[0][2] = 2 * (x * z + y * w);
  m[1][0] = 2 * (x * y + z * w);
  m[1][1] = 1 - 2 * (x * x + z * z);
  m[1][2] = 2 * (y * z - x * w);
  m[2][0] = 2 * (x * z - y * w);
  m[2][1] = 2 * (y * z + x * w);
  m[2][2] = 1 - 2 * (x * x + y * y);
}
// Largest component difference in ulps between q and the Q16.16 of e, up to sign.
double quat_err(mfp::core::quat q, DQ e) {
  double s = (q.x * e.x + q.y * e.y + q.z * e.z + q.w * e.w) < 0 ? -1.0 : 1.0;
  double m = fabs(q.x - s * e.x * 65536.0);
  m = fmax(m, fabs(q.y - s * e.y * 65536.0));
  m = fmax(m, fabs(q.z - s * e.z * 65536.0));
  return fmax(m, fabs(q.w - s * e.w * 65536.0));
}
double quat_err_signed(mfp::core::quat q, DQ e) {  // no sign freedom
  double m = fabs(q.x - e.x * 65536.0);
  m = fmax(m, fabs(q.y - e.y * 65536.0));
  m = fmax(m, fabs(q.z - e.z * 65536.0));
  return fmax(m, fabs(q.w - e.w * 65536.0));
}

Worst w_rot{"rotate vs exact rotation (excess)"}, w_rot_formula{"rotate vs v+2w(uxv)+2ux(uxv)"},
    w_qmul{"quat mul (normalised product)"}, w_basis{"rotation_between(identity, F) (up to sign)"}, w_between{"rotation_between(A, B, r)"}, w_nlerp{"nlerp"},
    w_nlerp_end{"nlerp endpoints"};

void test_quat_rotate(void **) {
  begin();
  const int64_t lim = (int64_t)1 << 30;  // rotate's documented range
  for (int i = 0; i < 300000; ++i) {
    DQ e = random_dq();
    mfp::core::quat q = to_fx(e);
    if (i & 1) mfp::core::normalize(q, &q);  // as the core would hand it over
    int64_t vl = (i % 3 == 0) ? lim : ((i % 3 == 1) ? (int64_t)1 << (int)rng.below(31) : 1000);
    mfp::core::vec3 v = {(fx)rng.range(-vl, vl), (fx)rng.range(-vl, vl), (fx)rng.range(-vl, vl)};
    mfp::core::vec3 r = mfp::core::rotate(q, v);

    // (1) The formula's arithmetic on the quaternion's exact value: t = 2 u x v,
    //     v' = v + w t + u x t. Rounding t (half an ulp per component, weighted
    //     by |w| + |u_j| + |u_k| <= sqrt 3) and the result: < 1.5 ulp.
    DQ qd = dq(q);
    double vx = v.x, vy = v.y, vz = v.z;  // raw units
    double tx = 2 * (qd.y * vz - qd.z * vy), ty = 2 * (qd.z * vx - qd.x * vz), tz = 2 * (qd.x * vy - qd.y * vx);
    double fx_ = vx + qd.w * tx + (qd.y * tz - qd.z * ty), fy = vy + qd.w * ty + (qd.z * tx - qd.x * tz),
           fz = vz + qd.w * tz + (qd.x * ty - qd.y * tx);
    double ef = fmax(fabs(r.x - fx_), fmax(fabs(r.y - fy), fabs(r.z - fz)));
    w_rot_formula.add(ef);
    if (ef > 1.5) failf("rotate (formula)", "err %.4f ulp", ef);

    // (2) The true rotation by q / |q|. The formula applied to q = lambda q^,
    //     lambda^2 = 1 + eps, gives R v + eps (R v - v): allow 2 |eps| |v| more.
    DQ qn = dnormalize(qd);
    double m[3][3];
    dmatrix(qn, m);
    double rx = m[0][0] * vx + m[0][1] * vy + m[0][2] * vz, ry = m[1][0] * vx + m[1][1] * vy + m[1][2] * vz,
           rz = m[2][0] * vx + m[2][1] * vy + m[2][2] * vz;
    double eps = fabs(qd.x * qd.x + qd.y * qd.y + qd.z * qd.z + qd.w * qd.w - 1.0);
    double vlen = sqrt(vx * vx + vy * vy + vz * vz);
    double er = fmax(fabs(r.x - rx), fmax(fabs(r.y - ry), fabs(r.z - rz)));
    w_rot.add(fmax(0.0, er - 2 * eps * vlen));
    if (er > 1.5 + 2 * eps * vlen + 1e-6 * vlen / 65536.0)
      failf("rotate", "err %.4f ulp, allowed %.4f", er, 1.5 + 2 * eps * vlen);
  }
  // Exact cases: the identity, 180 degrees about z, 90 degrees about z.
  const fx one = mfp::core::kOne;
  mfp::core::vec3 v = {123456789, -987654321, 5};
  mfp::core::vec3 r = mfp::core::rotate(mfp::core::kIdentity, v);
  assert_true(r == v);
  r = mfp::core::rotate({0, 0, 0, one}, {one, 0, 0});
  assert_true(r.x == one && r.y == 0 && r.z == 0);
  r = mfp::core::rotate({0, 0, one, 0}, {one, 2 * one, 3 * one});  // 180 degrees about z
  assert_true(r.x == -one && r.y == -2 * one && r.z == 3 * one);
  mfp::core::quat qz;
  assert_true(mfp::core::normalize(mfp::core::quat{0, 0, one, one}, &qz));  // 90 degrees about z
  r = mfp::core::rotate(qz, {one, 0, 0});
  assert_true(abs(r.x) <= 1 && abs(r.y - one) <= 1 && r.z == 0);
  w_rot_formula.print();
  w_rot.print();
  end();
}

void test_quat_mul(void **) {
  begin();
  for (int i = 0; i < 300000; ++i) {
    mfp::core::quat a = to_fx(random_dq()), b = to_fx(random_dq());
    if (i % 4 == 0) {  // non-unit inputs: mul normalises anyway
      a = {a.x / 3, a.y / 3, a.z / 3, a.w / 3};
    }
    mfp::core::quat p = mfp::core::mul(a, b);
    // The exact product of the inputs' values, normalised (no sign freedom).
    double e = quat_err_signed(p, dnormalize(dmul(dq(a), dq(b))));
    w_qmul.add(e);
    if (e > kNormTol) failf("quat mul", "err %.4f ulp", e);
  }
  const fx one = mfp::core::kOne;
  // Hamilton: i j = k, j i = -k; a * b applies b first.
  mfp::core::quat k = mfp::core::mul({one, 0, 0, 0}, {0, one, 0, 0});
  assert_true(k.x == 0 && k.y == 0 && k.z == one && k.w == 0);
  k = mfp::core::mul({0, one, 0, 0}, {one, 0, 0, 0});
  assert_true(k.x == 0 && k.y == 0 && k.z == -one && k.w == 0);
  mfp::core::quat id = mfp::core::mul(mfp::core::kIdentity, mfp::core::kIdentity);
  assert_true(id == mfp::core::kIdentity);
  // 90 about x, then 90 about z (z * x): x axis -> y axis; y axis -> z axis.
  mfp::core::quat qx, qz;
  mfp::core::normalize(mfp::core::quat{one, 0, 0, one}, &qx);
  mfp::core::normalize(mfp::core::quat{0, 0, one, one}, &qz);
  mfp::core::quat zx = mfp::core::mul(qz, qx);
  mfp::core::vec3 r = mfp::core::rotate(zx, {0, one, 0});  // y -x-> z -z-> z
  assert_true(abs(r.x) <= 2 && abs(r.y) <= 2 && abs(r.z - one) <= 2);
  r = mfp::core::rotate(zx, {0, 0, one});  // z -x-> -y -z-> x
  assert_true(abs(r.x - one) <= 2 && abs(r.y) <= 2 && abs(r.z) <= 2);
  w_qmul.print();
  end();
}

// The frame whose columns are the rotation e's matrix, rounded to Q16.16.
mfp::core::Frame rounded_frame(DQ e) {
  double m[3][3];
  dmatrix(e, m);
  return {{round_fx(m[0][0]), round_fx(m[1][0]), round_fx(m[2][0])},
          {round_fx(m[0][1]), round_fx(m[1][1]), round_fx(m[2][1])},
          {round_fx(m[0][2]), round_fx(m[1][2]), round_fx(m[2][2])}};
}

void test_quat_rotation_between(void **) {
  begin();
  const fx one = mfp::core::kOne;
  const mfp::core::Frame identity = {{one, 0, 0}, {0, one, 0}, {0, 0, one}};
  int branch_w = 0, branch_other = 0;
  for (int i = 0; i < 300000; ++i) {
    // From the identity: the rotation whose matrix the frame is (Shepperd's four branches).
    DQ e = random_dq();
    mfp::core::quat q = mfp::core::rotation_between(identity, rounded_frame(e));
    if (fabs(e.w) >= fmax(fabs(e.x), fmax(fabs(e.y), fabs(e.z)))) ++branch_w; else ++branch_other;
    // Half-ulp matrix rounding reaches a component through sums of up to
    // three elements over 4 |largest component| >= 2, then the normalise:
    // about 1.3 ulp at worst.
    double err = quat_err(q, e);
    w_basis.add(err);
    if (err > 1.5) failf("rotation_between", "err %.4f ulp (q = %.6f %.6f %.6f %.6f)", err, e.x, e.y, e.z, e.w);
    // Between two frames, applied to a third rotation: b a^-1 r, with both frames' rounding
    // (each entry of G F^T is three products of half-ulp-rounded entries) and one rounding.
    DQ a = random_dq(), b = random_dq(), r = random_dq();
    const mfp::core::quat r_fx = to_fx(r);
    const DQ want = dmul(dmul(b, DQ{-a.x, -a.y, -a.z, a.w}), dq(r_fx));
    q = mfp::core::rotation_between(rounded_frame(a), rounded_frame(b), r_fx);
    err = quat_err(q, dnormalize(want));
    w_between.add(err);
    if (err > 3.0) failf("rotation_between(a, b, r)", "err %.4f ulp", err);
  }
  // The identity, 180 degrees about each axis (trace -1: the other branches)
  // and 90 degrees about z.
  auto from = [&identity](mfp::core::vec3 x, mfp::core::vec3 y, mfp::core::vec3 z) {
    return mfp::core::rotation_between(identity, mfp::core::Frame{x, y, z});
  };
  mfp::core::quat q = from({one, 0, 0}, {0, one, 0}, {0, 0, one});
  assert_true(q == mfp::core::kIdentity);
  q = from({one, 0, 0}, {0, -one, 0}, {0, 0, -one});
  assert_true(abs(q.x) == one && q.y == 0 && q.z == 0 && q.w == 0);
  q = from({-one, 0, 0}, {0, one, 0}, {0, 0, -one});
  assert_true(q.x == 0 && abs(q.y) == one && q.z == 0 && q.w == 0);
  q = from({-one, 0, 0}, {0, -one, 0}, {0, 0, one});
  assert_true(q.x == 0 && q.y == 0 && abs(q.z) == one && q.w == 0);
  q = from({0, one, 0}, {-one, 0, 0}, {0, 0, one});
  assert_true(q.x == 0 && q.y == 0 && q.z == 46341 && q.w == 46341);
  // A frame onto itself is the identity, and applied to r gives r.
  const mfp::core::Frame f = rounded_frame(random_dq());
  const mfp::core::quat r = to_fx(random_dq());
  assert_true(quat_err(mfp::core::rotation_between(f, f), DQ{0, 0, 0, 1}) <= 1.5);
  assert_true(quat_err(mfp::core::rotation_between(f, f, r), dnormalize(dq(r))) <= 1.5);
  printf("  rotation_between: %d cases with |w| largest, %d others\n", branch_w, branch_other);
  w_basis.print();
  w_between.print();
  end();
}

void test_quat_nlerp_normalize(void **) {
  begin();
  for (int i = 0; i < 200000; ++i) {
    mfp::core::quat a = to_fx(random_dq()), b = to_fx(random_dq());
    if (i % 8 == 0) b = {-a.x, -a.y, -a.z, -a.w};  // antipodal: the same rotation
    if (i % 8 == 1) b = a;
    fx t = (fx)rng.range(0, 65536);
    // Shortest arc: interpolate toward -b when a . b < 0 (exact integer dot).
    int64_t dt = (int64_t)a.x * b.x + (int64_t)a.y * b.y + (int64_t)a.z * b.z + (int64_t)a.w * b.w;
    DQ da = dq(a), db = dq(b);
    if (dt < 0) db = {-db.x, -db.y, -db.z, -db.w};
    double td = d(t);
    DQ mix = {da.x + (db.x - da.x) * td, da.y + (db.y - da.y) * td, da.z + (db.z - da.z) * td, da.w + (db.w - da.w) * td};
    mfp::core::quat r = mfp::core::nlerp(a, b, t);
    double err = quat_err_signed(r, dnormalize(mix));
    w_nlerp.add(err);
    if (err > kNormTol) failf("nlerp", "t=%ld err %.4f ulp", (long)t, err);
    // The result is on the short arc: never farther from a than from -a.
    int64_t ra = (int64_t)r.x * a.x + (int64_t)r.y * a.y + (int64_t)r.z * a.z + (int64_t)r.w * a.w;
    if (ra < 0) failf("nlerp shortest arc", "result faces away from a (t=%ld)", (long)t);
    // Endpoints: a itself, and b (or -b).
    mfp::core::quat r0 = mfp::core::nlerp(a, b, 0), r1 = mfp::core::nlerp(a, b, mfp::core::kOne);
    double e0 = quat_err_signed(r0, dnormalize(da)), e1 = quat_err_signed(r1, dnormalize(db));
    w_nlerp_end.add(fmax(e0, e1));
    if (e0 > kNormTol || e1 > kNormTol) failf("nlerp endpoints", "err %.4f / %.4f ulp", e0, e1);
  }
  // Unit inputs come back bit for bit at the endpoints.
  const fx one = mfp::core::kOne;
  mfp::core::quat qz = {0, 0, one, 0};
  assert_true(mfp::core::nlerp(mfp::core::kIdentity, qz, 0) == mfp::core::kIdentity);
  assert_true(mfp::core::nlerp(mfp::core::kIdentity, qz, one) == qz);
  // Shortest arc: from the identity toward -identity's neighbour stays put.
  mfp::core::quat far = {0, 0, 1000, -65528};  // nearly -identity: the same rotation
  mfp::core::quat h = mfp::core::nlerp(mfp::core::kIdentity, far, one / 2);
  assert_true(h.w > 65500 && h.z < 0);
  // Midway between identity and 180 degrees about z: 90 degrees about z.
  h = mfp::core::nlerp(mfp::core::kIdentity, qz, one / 2);
  assert_true(h.x == 0 && h.y == 0 && h.z == 46341 && h.w == 46341);

  // normalize(quat)
  mfp::core::quat out = {1, 2, 3, 4};
  assert_false(mfp::core::normalize(mfp::core::quat{0, 0, 0, 0}, &out));
  assert_true(out.x == 1 && out.y == 2 && out.z == 3 && out.w == 4);
  assert_true(mfp::core::normalize(mfp::core::quat{0, 0, 0, -7}, &out));
  assert_true(out.x == 0 && out.y == 0 && out.z == 0 && out.w == -one);
  assert_true(mfp::core::normalize(mfp::core::quat{3, 3, 3, 3}, &out));
  assert_true(out.x == one / 2 && out.y == one / 2 && out.z == one / 2 && out.w == one / 2);
  w_nlerp.print();
  w_nlerp_end.print();
  end();
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_mul),
      cmocka_unit_test(test_div_q16),
      cmocka_unit_test(test_fraction),
      cmocka_unit_test(test_add_sub_sat),
      cmocka_unit_test(test_add_sat_zero_plus_min),
      cmocka_unit_test(test_round_q32),
      cmocka_unit_test(test_lerp_move_toward),
      cmocka_unit_test(test_lerp_far_apart),
      cmocka_unit_test(test_isqrt),
      cmocka_unit_test(test_trig),
      cmocka_unit_test(test_vec3_length_distance),
      cmocka_unit_test(test_vec3_length_comparisons),
      cmocka_unit_test(test_length_and_direction),
      cmocka_unit_test(test_clamp_elevation),
      cmocka_unit_test(test_vec3_normalize),
      cmocka_unit_test(test_vec3_cross_dot),
      cmocka_unit_test(test_dot_documented_range),
      cmocka_unit_test(test_quat_rotate),
      cmocka_unit_test(test_quat_mul),
      cmocka_unit_test(test_quat_rotation_between),
      cmocka_unit_test(test_quat_nlerp_normalize),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

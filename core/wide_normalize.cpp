#include "wide_normalize.h"

#include "isqrt.h"

namespace mfp::core {

int64_t div_round(int64_t n, int64_t d) {
  int64_t q = n / d;
  int64_t r = n % d;
  if (r < 0) r = -r;
  if (2 * r >= d) q += n < 0 ? -1 : 1;
  return q;
}

namespace {

// Arithmetic shift right, rounding half away from zero so that
// normalize(-v) == -normalize(v) exactly.
int64_t shift_right_round(int64_t v, int k) {
  uint64_t m = magnitude(v);
  m = (m + ((uint64_t)1 << (k - 1))) >> k;
  return v < 0 ? -(int64_t)m : (int64_t)m;
}

// The shifts that bring the largest magnitude into [2^29, 2^30]: left by *up or right by *down,
// the least that does (what stepping one bit at a time would find).
void scale_shifts(uint64_t largest, int *up, int *down) {
  const int bits = 64 - __builtin_clzll(largest);  // largest in [2^(bits-1), 2^bits)
  *up = largest < ((uint64_t)1 << 29) ? 30 - bits : 0;
  *down = 0;
  if (largest > ((uint64_t)1 << 30)) {
    *down = bits - 31;  // leaves [2^30, 2^31): one more unless exactly 2^30
    if ((largest >> *down) > ((uint64_t)1 << 30)) ++*down;
  }
}

template <int N>
bool scale_n(const int64_t *v, int64_t *s) {
  uint64_t largest = 0;
  for (int i = 0; i < N; ++i) {
    const uint64_t m = magnitude(v[i]);
    largest = m > largest ? m : largest;
  }
  if (largest == 0) return false;
  int up, down;
  scale_shifts(largest, &up, &down);
  for (int i = 0; i < N; ++i) s[i] = down ? shift_right_round(v[i], down) : v[i] * ((int64_t)1 << up);
  return true;
}

// Unrolled for each vector size.
template <int N>
bool normalize_n(const int64_t *v, int32_t *out) {
  // Components below 2^30 need no scaling: scaling up by 2^k is exact and the shifts below absorb
  // it, so the result is the same bit for bit. Only larger ones are scaled down (with rounding).
  uint64_t any = 0;
  for (int i = 0; i < N; ++i) any |= magnitude(v[i]);
  if (any == 0) return false;
  int64_t scaled[N];
  const int64_t *s = v;
  if (any >> 30) {
    scale_n<N>(v, scaled);
    s = scaled;
  }

  uint64_t sum = 0;  // below 2^62 either way
  for (int i = 0; i < N; ++i) sum += (uint64_t)(s[i] * s[i]);
  // 65536 / sqrt(sum) = y 2^(shift / 2 - 46) for y = rsqrt_q30 of the top 32 bits of sum << shift
  // (shift even): each component s y / 2^k rounded half away from zero, no root and no
  // division. y's relative error (2^-29) and the dropped bits (2^-31) keep a component within
  // 2^-12 ulp of s / |s| before the rounding (measured: 2^-14).
  const int shift = __builtin_clzll(sum) & ~1;
  const uint64_t y = rsqrt_q30((sum << shift) >> 32);  // (2^30, 2^31]
  const int k = 46 - shift / 2;                         // >= 15
  for (int i = 0; i < N; ++i) {
    const uint64_t q = (magnitude(s[i]) * y + ((uint64_t)1 << (k - 1))) >> k;  // |s| y < 2^61
    out[i] = s[i] < 0 ? -(int32_t)q : (int32_t)q;
  }
  return true;
}

}  // namespace

bool normalize_components(int64_t *v, int n, int32_t *out) {
  return n == 3 ? normalize_n<3>(v, out) : normalize_n<4>(v, out);
}

bool scale_components(const int64_t *v, int n, int64_t *out) {
  return n == 3 ? scale_n<3>(v, out) : scale_n<4>(v, out);
}

}  // namespace mfp::core

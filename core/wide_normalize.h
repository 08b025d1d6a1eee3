// Shared by vec3 and quat normalisation: a vector of 64-bit raw components,
// scaled by a power of two when it is large, times a reciprocal square root of
// the sum of squares (isqrt.h rsqrt_q30), rounded once.
#pragma once

#include "fixed.h"
#include "isqrt.h"

namespace mfp::core {

// v times a power of two (rounded half away from zero when it is a division) so that its largest
// component lies in [2^29, 2^30] (n = 3 or 4). False when every component is zero.
bool scale_components(const int64_t *v, int n, int64_t *out);

// The N (3 or 4) components s, each at most 2^30 in magnitude, times 65536 / sqrt(sum of their squares), each
// rounded half away from zero, given rsqrt_estimate of that (non-zero) sum: no root and no
// division. The estimate's relative error (2^-29) and the sum's dropped bits (2^-31) keep a
// component within 2^-12 ulp of s / |s| before the rounding (measured: 2^-14).
template <int N>
inline void unit_components(const int64_t *s, RsqrtEstimate e, int32_t *out) {
  // 65536 / sqrt(sum) = y 2^(shift / 2 - 46): each component is s y / 2^k.
  const int k = 46 - e.shift / 2;  // >= 15
  for (int i = 0; i < N; ++i) {
    const uint64_t q = (magnitude(s[i]) * e.y + ((uint64_t)1 << (k - 1))) >> k;  // |s| y <= 2^61
    out[i] = s[i] < 0 ? -(int32_t)q : (int32_t)q;
  }
}

// The N (3 or 4) components of v as a unit vector in Q16.16. False, and out untouched, when every
// component is zero. Inline: about ten run in every step.
template <int N>
inline bool normalize_components(const int64_t *v, int32_t *out) {
  // Components below 2^30 need no scaling: scaling up by 2^k is exact and the shifts absorb it,
  // so the result is the same bit for bit. Only larger ones are scaled down (with rounding), to
  // [2^29, 2^30].
  uint64_t any = 0;
  for (int i = 0; i < N; ++i) any |= magnitude(v[i]);
  if (any == 0) return false;
  int64_t scaled[N];
  const int64_t *s = v;
  if (any >> 30) {
    scale_components(v, N, scaled);
    s = scaled;
  }
  uint64_t sum = 0;  // below 2^62 either way
  for (int i = 0; i < N; ++i) sum += (uint64_t)(s[i] * s[i]);
  unit_components<N>(s, rsqrt_estimate(sum), out);
  return true;
}

// n / d rounded half away from zero, d > 0.
int64_t div_round(int64_t n, int64_t d);

}  // namespace mfp::core

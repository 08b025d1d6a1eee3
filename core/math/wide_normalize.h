// Shared by vec3 and quat normalisation: a vector of 64-bit raw components,
// scaled by a power of two when it is large, times a reciprocal square root of
// the sum of squares (isqrt.h rsqrt_q30), rounded once.
#pragma once

#include "math/fixed.h"
#include "math/isqrt.h"

namespace mfp::core {

namespace normalize_detail {

// The shifts that bring the largest magnitude into [2^29, 2^30]: left by *up or right by *down,
// the least that does (what stepping one bit at a time would find).
inline void scale_shifts(uint64_t largest, int *up, int *down) {
  const int bits = 64 - count_leading_zeros(largest);  // largest in [2^(bits-1), 2^bits)
  *up = largest < ((uint64_t)1 << 29) ? 30 - bits : 0;
  *down = 0;
  if (largest > ((uint64_t)1 << 30)) {
    *down = bits - 31;  // leaves [2^30, 2^31): one more unless exactly 2^30
    if ((largest >> *down) > ((uint64_t)1 << 30)) ++*down;
  }
}

}  // namespace normalize_detail

// The N (3 or 4) components of v times a power of two so that the largest lies in [2^29, 2^30]:
// exact when that scales up; a division rounds half away from zero, so that scaling -v gives
// exactly minus the scaled v. False, and out untouched, when every component is zero.
template <int N>
inline bool scale_components(const int64_t *v, int64_t *out) {
  uint64_t m[N], largest = 0;
  MFP_UNROLL(4) for (int i = 0; i < N; ++i) {
    m[i] = magnitude(v[i]);
    largest = m[i] > largest ? m[i] : largest;
  }
  if (largest == 0) return false;
  int up, down;
  normalize_detail::scale_shifts(largest, &up, &down);
  if (down) {
    const uint64_t half = (uint64_t)1 << (down - 1);
    MFP_UNROLL(4) for (int i = 0; i < N; ++i) {
      const int64_t r = (int64_t)((m[i] + half) >> down);
      out[i] = v[i] < 0 ? -r : r;
    }
  } else {
    MFP_UNROLL(4) for (int i = 0; i < N; ++i) out[i] = v[i] * ((int64_t)1 << up);
  }
  return true;
}

// The N (3 or 4) components s, each at most 2^30 in magnitude, times 65536 / sqrt(sum of their
// squares), each rounded half away from zero, given rsqrt_estimate of that (non-zero) sum: no
// root and no division. The estimate's relative error (2^-29) and the sum's dropped bits (2^-31) keep a
// component within 2^-12 ulp of s / |s| before the rounding (measured: 2^-14).
template <int N>
inline void unit_components(const int64_t *s, RsqrtEstimate e, int32_t *out) {
  // 65536 / sqrt(sum) = y 2^(shift / 2 - 46): each component is s y / 2^k.
  const int k = 46 - (e.shift >> 1);  // >= 15 (shift is even and non-negative: no division)
  MFP_UNROLL(4) for (int i = 0; i < N; ++i) {
    const uint64_t q = (magnitude(s[i]) * e.y + ((uint64_t)1 << (k - 1))) >> k;  // |s| y <= 2^61
    out[i] = s[i] < 0 ? -(int32_t)q : (int32_t)q;
  }
}

// The N (3 or 4) components of v as a unit vector in Q16.16. False, and out untouched, when every
// component is zero. Inline: about ten run in every step.
template <int N>
MFP_ALWAYS_INLINE_UNDER_CLANG bool normalize_components(const int64_t *v, int32_t *out) {
  // Components below 2^30 need no scaling: scaling up by 2^k is exact and the shifts absorb it,
  // so the result is the same bit for bit. Only larger ones are scaled down (with rounding), to
  // [2^29, 2^30].
  uint64_t any = 0;
  MFP_UNROLL(4) for (int i = 0; i < N; ++i) any |= magnitude(v[i]);
  if (any == 0) return false;
  int64_t scaled[N] = {};  // (initialised only to quiet -Wmaybe-uninitialized)
  const int64_t *s = v;
  if (any >> 30) {
    scale_components<N>(v, scaled);
    s = scaled;
  }
  uint64_t sum = 0;  // below 2^62 either way
  MFP_UNROLL(4) for (int i = 0; i < N; ++i) sum += (uint64_t)(s[i] * s[i]);
  unit_components<N>(s, rsqrt_estimate(sum), out);
  return true;
}

}  // namespace mfp::core

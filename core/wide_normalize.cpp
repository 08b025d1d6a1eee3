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

}  // namespace

bool normalize_components(int64_t *v, int n, int32_t *out) {
  uint64_t largest = 0;
  for (int i = 0; i < n; ++i) {
    uint64_t m = magnitude(v[i]);
    if (m > largest) largest = m;
  }
  if (largest == 0) return false;

  int64_t s[4];
  const uint64_t low = (uint64_t)1 << 29, high = (uint64_t)1 << 30;
  int up = 0, down = 0;
  while ((largest << up) < low) ++up;
  while ((largest >> down) > high) ++down;
  for (int i = 0; i < n; ++i) s[i] = down ? shift_right_round(v[i], down) : v[i] * ((int64_t)1 << up);

  uint64_t sum = 0;  // <= 4 * 2^60
  for (int i = 0; i < n; ++i) sum += (uint64_t)(s[i] * s[i]);
  const uint64_t len = isqrt_round(sum);  // 2^29 - 1 .. 2^31
  // Each component s * 65536 / len rounded half away from zero, as div_round would, with one
  // division for all of them: q from a reciprocal is the floor or one below it (|s| <= 2^30, so
  // |s| * inv < 2^63 and its error is under 2^-16), and the exact remainder settles it.
  const uint64_t inv = ((uint64_t)1 << 62) / len;
  for (int i = 0; i < n; ++i) {
    const uint64_t a = magnitude(s[i]);
    uint64_t q = (a * inv) >> 46;
    uint64_t r = (a << 16) - q * len;
    if (r >= len) ++q, r -= len;
    if (2 * r >= len) ++q;
    out[i] = s[i] < 0 ? -(int32_t)q : (int32_t)q;
  }
  return true;
}

}  // namespace mfp::core

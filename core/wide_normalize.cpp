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

}  // namespace

bool scale_components(const int64_t *v, int n, int64_t *out) {
  return n == 3 ? scale_n<3>(v, out) : scale_n<4>(v, out);
}

}  // namespace mfp::core

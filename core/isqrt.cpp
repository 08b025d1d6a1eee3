#include "isqrt.h"

namespace mfp::core {

uint32_t isqrt_floor(uint64_t v) {
  // Newton's iteration from a power of two at least sqrt(v): it decreases
  // monotonically to floor(sqrt(v)) and then stops decreasing, which ends it.
  // Exact; five or six divisions for 64-bit values (the digit-by-digit method
  // it replaces took 32 rounds and five times as long).
  if (v < 2) return (uint32_t)v;
  const int bits = 64 - __builtin_clzll(v);
  uint64_t x = (uint64_t)1 << ((bits + 1) / 2);  // <= 2^32, so x + v / x < 2^33
  for (;;) {
    const uint64_t y = (x + v / x) >> 1;
    if (y >= x) return (uint32_t)x;
    x = y;
  }
}

uint64_t isqrt_round(uint64_t v) {
  uint64_t r = isqrt_floor(v);
  // Round up when v >= (r + 1/2)^2 = r^2 + r + 1/4, i.e. v - r^2 > r
  // (integers). r^2 + r cannot overflow: r < 2^32.
  return (v - r * r > r) ? r + 1 : r;
}

}  // namespace mfp::core

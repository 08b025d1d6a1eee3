#include "isqrt.h"

namespace mfp::core {

uint32_t isqrt_floor(uint64_t v) {
  // Digit-by-digit (base 4) method: exact, constant 32 iterations at most.
  uint64_t result = 0;
  uint64_t bit = (uint64_t)1 << 62;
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
  return (uint32_t)result;
}

uint64_t isqrt_round(uint64_t v) {
  uint64_t r = isqrt_floor(v);
  // Round up when v >= (r + 1/2)^2 = r^2 + r + 1/4, i.e. v - r^2 > r
  // (integers). r^2 + r cannot overflow: r < 2^32.
  return (v - r * r > r) ? r + 1 : r;
}

}  // namespace mfp::core

#include "wide_math.h"

#include "math/isqrt.h"
#include "math/wide_normalize.h"

namespace mfp::core {

wide3 reduce_normal(i128 x, i128 y, i128 z) {
  int bits = bit_length(x);
  if (bit_length(y) > bits) bits = bit_length(y);
  if (bit_length(z) > bits) bits = bit_length(z);
  // |v| < 2^bits; after the shift every component is at most 2^kNormalBits.
  int shift = bits > kNormalBits ? bits - kNormalBits : 0;
  return {shift_round(x, shift), shift_round(y, shift), shift_round(z, shift)};
}

int64_t floor_div(int64_t a, int64_t b) {
  int64_t q = a / b;
  if (a % b != 0 && ((a < 0) != (b < 0))) --q;
  return q;
}

int64_t div_round_wide(i128 num, int64_t den) {
  const bool negative = is_negative(num);
  const i128 m = negative ? -num : num;
  const uint64_t d = (uint64_t)den;
  uint64_t quotient, rest;
  if (m.hi == 0) {
    quotient = m.lo / d;
    rest = m.lo % d;
  } else {
    // Long division, a bit at a time from the top: the remainder stays below d < 2^63, so
    // doubling it cannot overflow. Only the low 64 bits of the quotient are kept (it fits).
    quotient = 0;
    rest = 0;
    for (int bit = 127; bit >= 0; --bit) {
      const uint64_t next = bit >= 64 ? (m.hi >> (bit - 64)) & 1u : (m.lo >> bit) & 1u;
      rest = (rest << 1) | next;
      quotient <<= 1;
      if (rest >= d) {
        rest -= d;
        quotient |= 1u;
      }
    }
  }
  if (2 * rest >= d) ++quotient;
  return negative ? -(int64_t)quotient : (int64_t)quotient;
}

uint64_t isqrt_wide(i128 v) {
  if (v.hi == 0) return isqrt_floor(v.lo);
  const int bits = bit_length(v);
  const int shift = (bits - 61) & ~1;  // even, and leaves at most 62 bits
  return (uint64_t)isqrt_floor((uint64_t)shift_round(v, shift)) << (shift / 2);
}

int64_t times_length(int64_t r, wide3 n) {
  const int64_t nn = n.x * n.x + n.y * n.y + n.z * n.z;  // < 2^57.6
  if (nn == 0) return 0;
  // |n| * 2^(j/2) from nn * 2^j, j even, with the product near 2^120 (j <= 62).
  int j = (120 - (64 - count_leading_zeros((uint64_t)nn))) & ~1;
  if (j > 62) j = 62;
  const int64_t length = (int64_t)isqrt_wide(mul_wide(nn, (int64_t)1 << j));  // < 2^61
  return shift_round(mul_wide(r, length), j / 2);
}

i128 triple_product(const int64_t d[3], const int64_t a[3], const int64_t b[3]) {
  return mul_wide(d[0] * a[1], b[2]) - mul_wide(d[0] * a[2], b[1]) + mul_wide(d[1] * a[2], b[0]) -
         mul_wide(d[1] * a[0], b[2]) + mul_wide(d[2] * a[0], b[1]) - mul_wide(d[2] * a[1], b[0]);
}

}  // namespace mfp::core

#include "wide_math.h"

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

bool div_q16(int64_t num, int64_t den, int64_t limit, int64_t *out) {
  // A numerator below 2^47 takes one division: num * 2^16 fits, and the whole part below is an
  // integer times 2^16, so rounding the whole quotient rounds only the remainder's part, as below.
  // (A result past limit fails either way: the whole-part test only guards the product.)
  if (num < ((int64_t)1 << 47)) {
    const int64_t t = div_round(num * 65536, den);
    if (t > limit) return false;
    *out = t;
    return true;
  }
  int64_t whole = num / den;
  if (whole > limit / 65536 + 1) return false;  // also keeps whole * 65536 in range
  int64_t rest = num - whole * den;             // < den < 2^47: rest * 65536 fits
  int64_t t = whole * 65536 + div_round(rest * 65536, den);
  if (t > limit) return false;
  *out = t;
  return true;
}

int64_t floor_div(int64_t a, int64_t b) {
  int64_t q = a / b;
  if (a % b != 0 && ((a < 0) != (b < 0))) --q;
  return q;
}

}  // namespace mfp::core

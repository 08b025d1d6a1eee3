#include "int128.h"

namespace mfp::core {
namespace {

int bits64(uint64_t v) {
  int n = 0;
  while (v) {
    v >>= 1;
    ++n;
  }
  return n;
}

// Logical right shift of an unsigned 128-bit value, 0 <= s < 128.
i128 shift_right(i128 m, int s) {
  if (s == 0) return m;
  if (s < 64) return {(m.lo >> s) | (m.hi << (64 - s)), m.hi >> s};
  return {m.hi >> (s - 64), 0};
}

}  // namespace

int bit_length(i128 a) {
  i128 m = is_negative(a) ? -a : a;
  return m.hi ? 64 + bits64(m.hi) : bits64(m.lo);
}

int64_t shift_round(i128 a, int shift) {
  bool negative = is_negative(a);
  i128 m = negative ? -a : a;
  if (shift > 0) {
    // Add half of the last kept unit, then truncate the magnitude.
    int h = shift - 1;
    i128 half = h < 64 ? i128{(uint64_t)1 << h, 0} : i128{0, (uint64_t)1 << (h - 64)};
    m = shift_right(m + half, shift);
  }
  int64_t r = (int64_t)m.lo;
  return negative ? -r : r;
}

}  // namespace mfp::core

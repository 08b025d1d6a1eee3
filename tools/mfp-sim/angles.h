// Integer sine and cosine of Q16.16 degrees for the procedural gaits
// (Bhaskara's rational approximation, within 0.002): animation input, so it
// need not be accurate, only the same on every machine.
#pragma once

#include <stdint.h>

#include "mfp.h"

namespace sim {

inline mfp_fixed sin_deg(mfp_fixed degrees) {
  const int64_t full = (int64_t)360 << 16, half = (int64_t)180 << 16;
  int64_t x = (int64_t)degrees % full;
  if (x < 0) x += full;
  const bool negative = x > half;
  if (negative) x -= half;
  const int64_t p = (x * (half - x)) >> 16;  // x (180 - x) in Q16 degrees^2
  const int64_t value = ((4 * p) << 16) / (((int64_t)40500 << 16) - p);
  return (mfp_fixed)(negative ? -value : value);
}

inline mfp_fixed cos_deg(mfp_fixed degrees) { return sin_deg(degrees + (90 << 16)); }

inline mfp_fixed fmul(mfp_fixed a, mfp_fixed b) { return (mfp_fixed)(((int64_t)a * b) >> 16); }
inline mfp_fixed fdiv(mfp_fixed a, mfp_fixed b) { return (mfp_fixed)(((int64_t)a << 16) / b); }

inline mfp_vec3 add(mfp_vec3 a, mfp_vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline mfp_vec3 sub(mfp_vec3 a, mfp_vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline mfp_vec3 scale(mfp_vec3 v, mfp_fixed s) { return {fmul(v.x, s), fmul(v.y, s), fmul(v.z, s)}; }
inline mfp_fixed dot(mfp_vec3 a, mfp_vec3 b) { return fmul(a.x, b.x) + fmul(a.y, b.y) + fmul(a.z, b.z); }

}  // namespace sim

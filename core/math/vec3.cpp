#include "math/vec3.h"

#include "math/isqrt.h"
#include "math/wide_normalize.h"

namespace mfp::core {
namespace {

fx length_of(int64_t x, int64_t y, int64_t z) {
  uint64_t m[3] = {magnitude(x), magnitude(y), magnitude(z)};
  // Three squares of at most 2^31 each sum below 2^64; halve anything larger
  // (only differences of extreme points get there) and double the result.
  int down = 0;
  while ((m[0] >> down) > ((uint64_t)1 << 31) || (m[1] >> down) > ((uint64_t)1 << 31) ||
         (m[2] >> down) > ((uint64_t)1 << 31))
    ++down;
  uint64_t sum = 0;
  MFP_UNROLL(4) for (uint64_t c : m) sum += (c >> down) * (c >> down);
  uint64_t r = isqrt_round(sum) << down;
  return r > (uint64_t)kMax ? kMax : (fx)r;
}

// Components below 2^30: there length_of takes no shortcut and normalize_components no scaling,
// so both start from the plain sum of squares and its rsqrt_estimate.
bool shares_root(int64_t x, int64_t y, int64_t z) {
  return ((magnitude(x) | magnitude(y) | magnitude(z)) >> 30) == 0;
}

// length_of(x, y, z) and normalize's unit vector for such components, not all zero, from one sum
// of squares and one reciprocal root.
void length_and_unit(int64_t x, int64_t y, int64_t z, fx *length, vec3 *unit) {
  const uint64_t sum = (uint64_t)(x * x + y * y + z * z);  // in 1 .. 3 * 2^60
  const RsqrtEstimate e = rsqrt_estimate(sum);
  *length = sum < 2 ? (fx)sum : (fx)round_root(sum, isqrt_floor(sum, e));
  const int64_t c[3] = {x, y, z};
  int32_t r[3];
  unit_components<3>(c, e, r);
  *unit = {r[0], r[1], r[2]};
}

}  // namespace

fx length(vec3 v) { return length_of(v.x, v.y, v.z); }

fx distance(vec3 a, vec3 b) {
  return length_of((int64_t)a.x - b.x, (int64_t)a.y - b.y, (int64_t)a.z - b.z);
}

bool distance_and_direction(vec3 a, vec3 b, fx *distance_out, vec3 *unit) {
  const int64_t x = (int64_t)b.x - a.x, y = (int64_t)b.y - a.y, z = (int64_t)b.z - a.z;
  if (!shares_root(x, y, z)) {
    *distance_out = distance(a, b);
    return normalize(sub(b, a), unit);
  }
  if (a == b) {
    *distance_out = 0;
    return false;
  }
  length_and_unit(x, y, z, distance_out, unit);  // below 2^30 the difference is exact, as sub gives it
  return true;
}

// The distance from the origin: distance(0, v) is length(v), and sub(v, 0) is v.
bool length_and_direction(vec3 v, fx *length_out, vec3 *unit) {
  return distance_and_direction(kZero3, v, length_out, unit);
}

bool scale_to_30_bits(wide3 v, wide3 *out) {
  const int64_t c[3] = {v.x, v.y, v.z};
  int64_t s[3];
  if (!scale_components<3>(c, s)) return false;
  *out = wide3{s[0], s[1], s[2]};
  return true;
}

wide3 reject_scaled(wide3 v, vec3 n) {
  // |along| < 2^31 (|v| <= 2^30 sqrt(3)), so each product stays below 2^48.
  const int64_t along = round_q32_wide(dot_scaled(v, n));
  return wide3{v.x - round_q32_wide(along * n.x), v.y - round_q32_wide(along * n.y),
               v.z - round_q32_wide(along * n.z)};
}

vec3 any_perpendicular(vec3 u) {
  const vec3 axis = abs(u.x) <= abs(u.y) && abs(u.x) <= abs(u.z) ? vec3{kOne, 0, 0}
                    : abs(u.y) <= abs(u.z)                       ? vec3{0, kOne, 0}
                                                                 : vec3{0, 0, kOne};
  vec3 out = {0, kOne, 0};
  normalize(cross_raw(axis, u), &out);
  return out;
}

}  // namespace mfp::core

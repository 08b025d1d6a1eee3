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

}  // namespace

fx length(vec3 v) { return length_of(v.x, v.y, v.z); }

fx distance(vec3 a, vec3 b) {
  return length_of((int64_t)a.x - b.x, (int64_t)a.y - b.y, (int64_t)a.z - b.z);
}

bool vec3_detail::distance_and_direction_apart(vec3 a, vec3 b, fx *distance_out, vec3 *unit) {
  *distance_out = distance(a, b);
  return normalize(sub(b, a), unit);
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

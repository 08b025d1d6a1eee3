#include "quat.h"

#include "wide_normalize.h"

namespace mfp::core {
namespace {

quat normalized(int64_t x, int64_t y, int64_t z, int64_t w) {
  int64_t c[4] = {x, y, z, w};
  int32_t r[4];
  if (!normalize_components(c, 4, r)) return kIdentity;
  return {r[0], r[1], r[2], r[3]};
}

}  // namespace

bool normalize(quat q, quat *out) {
  if (q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0) return false;
  *out = normalized(q.x, q.y, q.z, q.w);
  return true;
}

quat mul(quat a, quat b) {
  // Unrounded Q32.32 components; normalising them is scale-free.
  int64_t x = (int64_t)a.w * b.x + (int64_t)a.x * b.w + (int64_t)a.y * b.z - (int64_t)a.z * b.y;
  int64_t y = (int64_t)a.w * b.y - (int64_t)a.x * b.z + (int64_t)a.y * b.w + (int64_t)a.z * b.x;
  int64_t z = (int64_t)a.w * b.z + (int64_t)a.x * b.y - (int64_t)a.y * b.x + (int64_t)a.z * b.w;
  int64_t w = (int64_t)a.w * b.w - (int64_t)a.x * b.x - (int64_t)a.y * b.y - (int64_t)a.z * b.z;
  return normalized(x, y, z, w);
}

vec3 rotate(quat q, vec3 v) {
  // v' = v + w t + u x t, with u = (x, y, z) and t = 2 u x v, in 64 bits.
  int64_t tx = round_q32_wide(2 * ((int64_t)q.y * v.z - (int64_t)q.z * v.y));
  int64_t ty = round_q32_wide(2 * ((int64_t)q.z * v.x - (int64_t)q.x * v.z));
  int64_t tz = round_q32_wide(2 * ((int64_t)q.x * v.y - (int64_t)q.y * v.x));
  int64_t rx = (int64_t)v.x * kOne + q.w * tx + (q.y * tz - q.z * ty);
  int64_t ry = (int64_t)v.y * kOne + q.w * ty + (q.z * tx - q.x * tz);
  int64_t rz = (int64_t)v.z * kOne + q.w * tz + (q.x * ty - q.y * tx);
  return {saturate(round_q32_wide(rx)), saturate(round_q32_wide(ry)), saturate(round_q32_wide(rz))};
}

quat nlerp(quat a, quat b, fx t) {
  if (dot_raw(a, b) < 0) b = {-b.x, -b.y, -b.z, -b.w};
  int64_t x = (int64_t)a.x * kOne + ((int64_t)b.x - a.x) * t;
  int64_t y = (int64_t)a.y * kOne + ((int64_t)b.y - a.y) * t;
  int64_t z = (int64_t)a.z * kOne + ((int64_t)b.z - a.z) * t;
  int64_t w = (int64_t)a.w * kOne + ((int64_t)b.w - a.w) * t;
  return normalized(x, y, z, w);
}

quat from_basis(vec3 x, vec3 y, vec3 z) {
  // Shepperd's method, with every candidate scaled by 4 times its largest
  // component: then no square root is needed, only the normalise.
  int64_t m00 = x.x, m11 = y.y, m22 = z.z;
  int64_t trace = m00 + m11 + m22;
  const int64_t one = kOne;
  if (trace > 0)
    return normalized((int64_t)y.z - z.y, (int64_t)z.x - x.z, (int64_t)x.y - y.x, one + trace);
  if (m00 >= m11 && m00 >= m22)
    return normalized(one + m00 - m11 - m22, (int64_t)y.x + x.y, (int64_t)z.x + x.z, (int64_t)y.z - z.y);
  if (m11 >= m22)
    return normalized((int64_t)y.x + x.y, one + m11 - m00 - m22, (int64_t)z.y + y.z, (int64_t)z.x - x.z);
  return normalized((int64_t)z.x + x.z, (int64_t)z.y + y.z, one + m22 - m00 - m11, (int64_t)x.y - y.x);
}

}  // namespace mfp::core

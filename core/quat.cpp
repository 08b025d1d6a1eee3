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

// The Hamilton product's components, unrounded: Q32.32 for Q16.16 a, and Q48.48 for a Q32.32 a
// (a unit quaternion's Q32.32 components are below 2^33 and c's below 2^17, so four products of
// them stay below 2^52).
template <class A>
void product(const A a[4], quat b, int64_t out[4]) {
  const int64_t ax = a[0], ay = a[1], az = a[2], aw = a[3];
  out[0] = aw * b.x + ax * b.w + ay * b.z - az * b.y;
  out[1] = aw * b.y - ax * b.z + ay * b.w + az * b.x;
  out[2] = aw * b.z + ax * b.y - ay * b.x + az * b.w;
  out[3] = aw * b.w - ax * b.x - ay * b.y - az * b.z;
}

quat mul(quat a, quat b) {
  // Normalising the unrounded components is scale-free.
  const fx pa[4] = {a.x, a.y, a.z, a.w};
  int64_t p[4];
  product(pa, b, p);
  return normalized(p[0], p[1], p[2], p[3]);
}

quat mul(quat a, quat b, quat c) {
  const fx pa[4] = {a.x, a.y, a.z, a.w};
  int64_t ab[4], abc[4];
  product(pa, b, ab);
  product(ab, c, abc);
  return normalized(abc[0], abc[1], abc[2], abc[3]);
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

quat from_matrix(const int64_t m[3][3], int64_t one) {
  // Shepperd's method, with every candidate scaled by 4 times its largest
  // component: then no square root is needed, only the normalise.
  const int64_t m00 = m[0][0], m11 = m[1][1], m22 = m[2][2];
  const int64_t trace = m00 + m11 + m22;
  if (trace > 0) return normalized(m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1], one + trace);
  if (m00 >= m11 && m00 >= m22)
    return normalized(one + m00 - m11 - m22, m[0][1] + m[1][0], m[0][2] + m[2][0], m[2][1] - m[1][2]);
  if (m11 >= m22)
    return normalized(m[0][1] + m[1][0], one + m11 - m00 - m22, m[1][2] + m[2][1], m[0][2] - m[2][0]);
  return normalized(m[0][2] + m[2][0], m[1][2] + m[2][1], one + m22 - m00 - m11, m[1][0] - m[0][1]);
}

quat from_basis(vec3 x, vec3 y, vec3 z) {
  const int64_t m[3][3] = {{x.x, y.x, z.x}, {x.y, y.y, z.y}, {x.z, y.z, z.z}};
  return from_matrix(m, kOne);
}

}  // namespace mfp::core

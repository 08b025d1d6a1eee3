#include "math/quat.h"

#include "math/wide_normalize.h"

namespace mfp::core {
namespace {

quat normalized(int64_t x, int64_t y, int64_t z, int64_t w) {
  int64_t c[4] = {x, y, z, w};
  int32_t r[4];
  if (!normalize_components<4>(c, r)) return kIdentity;
  return {r[0], r[1], r[2], r[3]};
}

}  // namespace

bool normalize(quat q, quat *out) {
  if (q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0) return false;
  *out = normalized(q.x, q.y, q.z, q.w);
  return true;
}

// The Hamilton product a * b's components, unrounded, for a Q16.16 b: Q32.32 for a Q16.16 a;
// a wide a (an unnormalised quaternion within 2^35) keeps four products below 2^53.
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

void mul_raw(quat a, quat b, int64_t out[4]) {
  const fx pa[4] = {a.x, a.y, a.z, a.w};
  product(pa, b, out);
}

quat mul_wide(const int64_t a[4], quat b) {
  int64_t p[4];
  product(a, b, p);
  return normalized(p[0], p[1], p[2], p[3]);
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

namespace {

// Shepperd's method, with every candidate scaled by 4 times its largest component: then no
// square root is needed, only a normalise. q is that unnormalised quaternion (x, y, z, w), its
// components within +-8 * one.
MFP_ALWAYS_INLINE void matrix_quaternion(const int64_t m[3][3], int64_t one, int64_t q[4]) {
  const int64_t m00 = m[0][0], m11 = m[1][1], m22 = m[2][2];
  const int64_t trace = m00 + m11 + m22;
  if (trace > 0) {
    q[0] = m[2][1] - m[1][2], q[1] = m[0][2] - m[2][0], q[2] = m[1][0] - m[0][1], q[3] = one + trace;
  } else if (m00 >= m11 && m00 >= m22) {
    q[0] = one + m00 - m11 - m22, q[1] = m[0][1] + m[1][0], q[2] = m[0][2] + m[2][0], q[3] = m[2][1] - m[1][2];
  } else if (m11 >= m22) {
    q[0] = m[0][1] + m[1][0], q[1] = one + m11 - m00 - m22, q[2] = m[1][2] + m[2][1], q[3] = m[0][2] - m[2][0];
  } else {
    q[0] = m[0][2] + m[2][0], q[1] = m[1][2] + m[2][1], q[2] = one + m22 - m00 - m11, q[3] = m[1][0] - m[0][1];
  }
}

// to * from^T in Q32.32. (This and matrix_quaternion are inlined into each rotation_between.)
MFP_ALWAYS_INLINE void frame_matrix(const Frame &from, const Frame &to, int64_t m[3][3]) {
  const fx f[3][3] = {{from.x.x, from.x.y, from.x.z}, {from.y.x, from.y.y, from.y.z}, {from.z.x, from.z.y, from.z.z}};
  const fx t[3][3] = {{to.x.x, to.x.y, to.x.z}, {to.y.x, to.y.y, to.y.z}, {to.z.x, to.z.y, to.z.z}};
  MFP_UNROLL(4) for (int row = 0; row < 3; ++row)
    MFP_UNROLL(4) for (int col = 0; col < 3; ++col)
      m[row][col] = (int64_t)t[0][row] * f[0][col] + (int64_t)t[1][row] * f[1][col] + (int64_t)t[2][row] * f[2][col];
}

constexpr int64_t kOneQ32 = (int64_t)1 << 32;

}  // namespace


void rotation_between_raw(const Frame &from, const Frame &to, int64_t one, int64_t q[4]) {
  int64_t m[3][3];
  frame_matrix(from, to, m);
  matrix_quaternion(m, one, q);
}

quat rotation_between(const Frame &from, const Frame &to) {
  int64_t q[4];
  rotation_between_raw(from, to, kOneQ32, q);
  return normalized(q[0], q[1], q[2], q[3]);
}

quat rotation_between(const Frame &from, const Frame &to, quat r) {
  int64_t m[3][3], q[4], p[4];
  frame_matrix(from, to, m);
  matrix_quaternion(m, kOneQ32, q);  // within 2^35, times r's 2^16: four products below 2^53
  product(q, r, p);
  return normalized(p[0], p[1], p[2], p[3]);
}

}  // namespace mfp::core

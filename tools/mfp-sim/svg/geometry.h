// Fixed point to double, and the few vector operations the picture's
// projections need.
//
// Floating point is fine here: the picture only draws what the fixed-point
// run produced, and nothing in it feeds back into a step.
#pragma once

#include <math.h>

#include "mfp.h"

namespace sim {
namespace svg_detail {

inline double d(mfp_fixed v) { return mfp_fixed_to_double(v); }

struct V3 {
  double x = 0, y = 0, z = 0;
};
inline V3 dv(const mfp_vec3 &p) { return {d(p.x), d(p.y), d(p.z)}; }
inline double dot(const V3 &a, const V3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(const V3 &a, const V3 &b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 add(const V3 &a, const V3 &b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 sub(const V3 &a, const V3 &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 mul(const V3 &a, double k) { return {a.x * k, a.y * k, a.z * k}; }
inline double len(const V3 &a) { return sqrt(dot(a, a)); }
// a scaled to unit length (zero stays zero).
inline V3 unit(const V3 &a) {
  const double n = len(a);
  return n > 0 ? mul(a, 1 / n) : a;
}
// a without its component along the unit n.
inline V3 flatten(const V3 &a, const V3 &n) { return sub(a, mul(n, dot(a, n))); }

// A quaternion (x, y, z, w) in double; rotations are taken normalised.
struct Quat {
  double x = 0, y = 0, z = 0, w = 1;
};
inline Quat dq(const mfp_quat &q) {
  Quat r{d(q.x), d(q.y), d(q.z), d(q.w)};
  const double n = sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
  return n > 0 ? Quat{r.x / n, r.y / n, r.z / n, r.w / n} : Quat{};
}
inline Quat conjugate(const Quat &q) { return {-q.x, -q.y, -q.z, q.w}; }
inline Quat mul(const Quat &a, const Quat &b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
// v rotated by the unit q: v + 2 q.w (u x v) + 2 u x (u x v), u the vector part.
inline V3 rotate(const Quat &q, const V3 &v) {
  const V3 u{q.x, q.y, q.z};
  const V3 t = mul(cross(u, v), 2);
  return add(add(v, mul(t, q.w)), cross(u, t));
}

}  // namespace svg_detail
}  // namespace sim

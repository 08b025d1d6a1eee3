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
inline V3 sub(const V3 &a, const V3 &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 mul(const V3 &a, double k) { return {a.x * k, a.y * k, a.z * k}; }
inline double len(const V3 &a) { return sqrt(dot(a, a)); }
// a without its component along the unit n.
inline V3 flatten(const V3 &a, const V3 &n) { return sub(a, mul(n, dot(a, n))); }

}  // namespace svg_detail
}  // namespace sim

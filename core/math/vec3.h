// Fixed-point 3-vectors. Products and sums of squares accumulate in 64 bits,
// so dot products and lengths are exact up to one final rounding, and
// normalisation within 2^-12 ulp of that, wherever the inputs are in range
// (docs/DESIGN.md, "What mfp adds": GLM's generic versions overflow above |v| ~ 181 and lose
// precision below 0.005).
#pragma once

#include "math/fixed.h"
#include "math/wide_normalize.h"

namespace mfp::core {

struct vec3 {
  fx x, y, z;
};

// A vector of raw 64-bit components, e.g. a cross product in Q32.32.
struct wide3 {
  int64_t x, y, z;
};

constexpr vec3 kZero3 = {0, 0, 0};

inline bool operator==(vec3 a, vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
inline bool operator!=(vec3 a, vec3 b) { return !(a == b); }

inline vec3 add(vec3 a, vec3 b) { return {add_sat(a.x, b.x), add_sat(a.y, b.y), add_sat(a.z, b.z)}; }
inline vec3 sub(vec3 a, vec3 b) { return {sub_sat(a.x, b.x), sub_sat(a.y, b.y), sub_sat(a.z, b.z)}; }
inline vec3 neg(vec3 a) { return sub(kZero3, a); }
inline vec3 scale(vec3 v, fx s) { return {mul_sat(v.x, s), mul_sat(v.y, s), mul_sat(v.z, s)}; }
inline vec3 lerp(vec3 a, vec3 b, fx t) { return {lerp(a.x, b.x, t), lerp(a.y, b.y, t), lerp(a.z, b.z, t)}; }

// Raw Q32.32 dot product. Exact for components within +-2^31 / sqrt(3)
// (about +-18900 m), which covers every position the C boundary admits;
// beyond that the sum can overflow int64.
inline int64_t dot_raw(vec3 a, vec3 b) {
  return (int64_t)a.x * b.x + (int64_t)a.y * b.y + (int64_t)a.z * b.z;
}
inline fx dot(vec3 a, vec3 b) { return round_q32(dot_raw(a, b)); }

// Raw Q32.32 cross product (inputs within +-2^30 raw, i.e. +-16384 m).
inline wide3 cross_raw(vec3 a, vec3 b) {
  return {(int64_t)a.y * b.z - (int64_t)a.z * b.y, (int64_t)a.z * b.x - (int64_t)a.x * b.z,
          (int64_t)a.x * b.y - (int64_t)a.y * b.x};
}
inline vec3 cross(vec3 a, vec3 b) {
  wide3 c = cross_raw(a, b);
  return {round_q32(c.x), round_q32(c.y), round_q32(c.z)};
}

// |v|, saturating. Exact to half an ulp.
fx length(vec3 v);
// |a - b| without intermediate saturation.
fx distance(vec3 a, vec3 b);
// distance(a, b) and normalize(sub(b, a), unit), bit for bit, sharing their sum of squares and
// reciprocal root (for components below 2^30; two separate calls otherwise). False, and *unit
// untouched, for a == b. Inline: the leg solve takes one a solve, and out of line its call cost
// more than its root did.
inline bool distance_and_direction(vec3 a, vec3 b, fx *distance, vec3 *unit);
// distance_and_direction(0, v): length(v) and normalize(v, unit).
inline bool length_and_direction(vec3 v, fx *length, vec3 *unit) {
  return distance_and_direction(kZero3, v, length, unit);
}
// distance(a, b) > limit and length(v) > limit / < limit, exactly (the same answer for every
// input), but by comparing squares: no square root in the usual case. Inline: the hit check
// calls the first for every ray.
inline bool distance_exceeds(vec3 a, vec3 b, fx limit);
inline bool length_exceeds(vec3 v, fx limit);
inline bool length_below(vec3 v, fx limit);

// Unit vector along v for any non-zero v however tiny or large (components
// past 2^30 are rescaled by a power of two first): each component within half
// an ulp of v / |v|, plus at most 2^-12 ulp (test_fixed_math and fuzz_math
// check it), by a reciprocal square root: no root, no division.
// Returns false and leaves *out alone when v is zero. Always inline: a step takes about ten, and
// out of line the wide3 went through the stack.
MFP_ALWAYS_INLINE bool normalize(wide3 v, vec3 *out) {
  const int64_t c[3] = {v.x, v.y, v.z};
  int32_t r[3];
  if (!normalize_components<3>(c, r)) return false;
  *out = {r[0], r[1], r[2]};
  return true;
}
inline bool normalize(vec3 v, vec3 *out) { return normalize(wide3{v.x, v.y, v.z}, out); }

// A unit vector normal to the unit vector u (crossed with the world axis
// least aligned with it): for frames that must exist when their input gives
// no direction.
vec3 any_perpendicular(vec3 u);

// The part of v normal to the unit vector n.
inline vec3 reject(vec3 v, vec3 n) { return sub(v, scale(n, dot(v, n))); }

// A wide vector of any size (a raw cross product) times a power of two that brings its largest
// component into [2^29, 2^30] (scale_components): its direction with 30 bits, small enough for
// the products below. False, and *out untouched, for zero.
bool scale_to_30_bits(wide3 v, wide3 *out);

// For such a scaled v: its dot with a Q16.16 vector, in v's units times 2^16 (below 2^48 for a
// unit a), and its part normal to the unit vector n, in v's units.
inline int64_t dot_scaled(wide3 v, vec3 a) { return v.x * a.x + v.y * a.y + v.z * a.z; }
wide3 reject_scaled(wide3 v, vec3 n);

namespace vec3_detail {

// length(x, y, z) > limit, exactly as length() would answer, with no square root. A component
// past the limit decides it (the rounded root is at least the largest component, and below kMax
// only kMax clamps); otherwise the squares, each at most 2^62, sum without overflow, and
// isqrt_round(s) > L exactly when s > L^2 + L (integers).
inline bool exceeds(int64_t x, int64_t y, int64_t z, fx limit) {
  if (limit < 0) return true;
  if (limit == kMax) return false;  // length() clamps to kMax
  const uint64_t l = (uint64_t)limit, mx = magnitude(x), my = magnitude(y), mz = magnitude(z);
  if (mx > l || my > l || mz > l) return true;
  return mx * mx + my * my + mz * mz > l * l + l;
}

// length(x, y, z) < limit, likewise: a component at the limit or past it rules it out, and
// isqrt_round(s) < L exactly when s <= L^2 - L.
inline bool below(int64_t x, int64_t y, int64_t z, fx limit) {
  if (limit <= 0) return false;
  const uint64_t l = (uint64_t)limit, mx = magnitude(x), my = magnitude(y), mz = magnitude(z);
  if (mx >= l || my >= l || mz >= l) return false;
  return mx * mx + my * my + mz * mz <= l * l - l;
}

// Components below 2^30: there length() takes no shortcut and normalize() no scaling, so both
// start from the plain sum of squares and its rsqrt_estimate.
inline bool shares_root(int64_t x, int64_t y, int64_t z) {
  return ((magnitude(x) | magnitude(y) | magnitude(z)) >> 30) == 0;
}

// length() and normalize()'s unit vector for such components, not all zero, from one sum of
// squares and one reciprocal root.
inline void length_and_unit(int64_t x, int64_t y, int64_t z, fx *length, vec3 *unit) {
  const uint64_t sum = (uint64_t)(x * x + y * y + z * z);  // in 1 .. 3 * 2^60
  const RsqrtEstimate e = rsqrt_estimate(sum);
  *length = sum < 2 ? (fx)sum : (fx)round_root(sum, isqrt_floor(sum, e));
  const int64_t c[3] = {x, y, z};
  int32_t r[3];
  unit_components<3>(c, e, r);
  *unit = {r[0], r[1], r[2]};
}

// distance_and_direction for components of 2^30 and past: the two calls.
bool distance_and_direction_apart(vec3 a, vec3 b, fx *distance, vec3 *unit);

}  // namespace vec3_detail

inline bool distance_and_direction(vec3 a, vec3 b, fx *distance, vec3 *unit) {
  const int64_t x = (int64_t)b.x - a.x, y = (int64_t)b.y - a.y, z = (int64_t)b.z - a.z;
  if (!vec3_detail::shares_root(x, y, z)) return vec3_detail::distance_and_direction_apart(a, b, distance, unit);
  if (x == 0 && y == 0 && z == 0) {
    *distance = 0;
    return false;
  }
  vec3_detail::length_and_unit(x, y, z, distance, unit);  // below 2^30 the difference is exact, as sub gives it
  return true;
}

inline bool distance_exceeds(vec3 a, vec3 b, fx limit) {
  return vec3_detail::exceeds((int64_t)a.x - b.x, (int64_t)a.y - b.y, (int64_t)a.z - b.z, limit);
}
inline bool length_exceeds(vec3 v, fx limit) { return vec3_detail::exceeds(v.x, v.y, v.z, limit); }
inline bool length_below(vec3 v, fx limit) { return vec3_detail::below(v.x, v.y, v.z, limit); }

}  // namespace mfp::core

// Vector and quaternion helpers of the oracle: the floating-point meaning of
// the library's core/math/vec3.h and core/math/quat.h operations, with the same
// fallbacks where a direction does not exist.
#pragma once

#include <cmath>
#include <limits>

#include "types.h"

namespace oracle {

/// v / |v| into *out, or false (and *out untouched) for the zero vector.
template <class T>
bool normalize_to(const Vec3<T> &v, Vec3<T> *out) {
  const T len = glm::length(v);
  if (!(len > T(0))) return false;
  *out = v / len;
  return true;
}

/// The part of v normal to the unit vector n.
template <class T>
Vec3<T> reject(const Vec3<T> &v, const Vec3<T> &n) {
  return v - n * glm::dot(v, n);
}

/// A unit vector normal to the unit u: u crossed with the world axis least
/// aligned with it (the library's choice, ties included).
template <class T>
Vec3<T> any_perpendicular(const Vec3<T> &u) {
  const T ax = std::abs(u.x), ay = std::abs(u.y), az = std::abs(u.z);
  const Vec3<T> axis = ax <= ay && ax <= az ? Vec3<T>(1, 0, 0) : ay <= az ? Vec3<T>(0, 1, 0) : Vec3<T>(0, 0, 1);
  Vec3<T> out(0, 1, 0);
  normalize_to(glm::cross(axis, u), &out);
  return out;
}

/// The rotation taking the frame with columns (fx, fy, fz) onto (tx, ty, tz): the matrix
/// T F^T as one quaternion (core/math/quat.h rotation_between).
template <class T>
Quat<T> rotation_between(const Vec3<T> &fx, const Vec3<T> &fy, const Vec3<T> &fz, const Vec3<T> &tx,
                         const Vec3<T> &ty, const Vec3<T> &tz) {
  const glm::mat<3, 3, T> from(fx, fy, fz), to(tx, ty, tz);
  return glm::normalize(glm::quat_cast(to * glm::transpose(from)));
}

/// a * b (b applied first), renormalised as the library's product is.
template <class T>
Quat<T> mul(const Quat<T> &a, const Quat<T> &b) {
  return glm::normalize(a * b);
}

/// Normalised linear interpolation along the shorter arc, t in 0..1.
template <class T>
Quat<T> nlerp(const Quat<T> &a, Quat<T> b, T t) {
  if (glm::dot(a, b) < T(0)) b = -b;
  return glm::normalize(a + (b - a) * t);
}

/// a + (b - a) * t.
template <class T>
Vec3<T> lerp(const Vec3<T> &a, const Vec3<T> &b, T t) {
  return a + (b - a) * t;
}

/// v moved toward target by at most step (>= 0), landing on it exactly. For
/// the weights it moves (0..1). In exact arithmetic k steps up and k steps
/// down come back to 0, as they do in the library's integer ulps; in floating
/// point the sum can be a few ulps off, and a weight of 1e-17 instead of 0
/// would keep a faded-out limb in the pelvis and the leg solve one step longer
/// than the library (whose decision is the exact one). So landing allows
/// 8 epsilon of slack.
template <class T>
T move_toward(T v, T target, T step) {
  const T slack = T(8) * std::numeric_limits<T>::epsilon();
  if (v < target) return target - v <= step + slack ? target : v + step;
  if (v > target) return v - target <= step + slack ? target : v - step;
  return v;
}

/// Degrees to radians.
template <class T>
T radians(T degrees) {
  return degrees * T(3.14159265358979323846) / T(180);
}

}  // namespace oracle

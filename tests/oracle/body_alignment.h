// docs/DESIGN.md, "Body alignment" (mfp_pelvis_def.align_body; core/body_align.cpp): the rotation
// that turns the body to the ground under its grounded limbs, limited to align_limit, and its turn
// toward it at align_speed. In floating point with trigonometry, where the library has none on the
// step path.
#pragma once

#include <cmath>

#include "config.h"

namespace oracle {

/// What the alignment reads of one limb after its placement and plant.
template <class T>
struct BodyContact {
  bool grounded;    ///< kFlagGrounded this step
  Vec3<T> contact;  ///< the foot ray's contact point
  Vec3<T> up;       ///< the limb's unit up vector
};

/// The identity rotation.
template <class T>
Quat<T> identity_rotation() {
  return Quat<T>(T(1), T(0), T(0), T(0));
}

/// q or -q, whichever has w >= 0 (the same rotation).
template <class T>
Quat<T> positive_w(const Quat<T> &q) {
  return q.w < T(0) ? -q : q;
}

/// The rotation q, or the one about q's axis by limit_degrees when q turns further than that.
template <class T>
Quat<T> limit_rotation(const Quat<T> &rotation, T limit_degrees) {
  const Quat<T> q = positive_w(rotation);
  const T half = radians(limit_degrees) / T(2);
  Vec3<T> axis;
  if (q.w >= std::cos(half) || !normalize_to(Vec3<T>(q.x, q.y, q.z), &axis)) return q;
  const Vec3<T> v = axis * std::sin(half);
  return Quat<T>(std::cos(half), v.x, v.y, v.z);
}

/// The mean contact of the grounded limbs among ids a and b into *out; false when neither is.
template <class T>
bool mean_contact(const BodyContact<T> (&limbs)[kLimbCount], int a, int b, Vec3<T> *out) {
  Vec3<T> sum(0);
  int count = 0;
  for (const int id : {a, b})
    if (limbs[id].grounded) sum += limbs[id].contact, ++count;
  if (count == 0) return false;
  *out = sum / T(count);
  return true;
}

/// The shortest rotation taking U (the mean of the grounded limbs' ups) onto N = (H - F) x (L - R)
/// on U's side (hands, feet, left limbs 0 and 2, right limbs 1 and 3), limited to align_limit. The
/// identity with fewer than three grounded limbs, an empty group, or the four points in a line.
template <class T>
Quat<T> body_target(const PelvisConfig<T> &p, const BodyContact<T> (&limbs)[kLimbCount]) {
  Vec3<T> up_sum(0);
  int grounded = 0;
  for (const BodyContact<T> &l : limbs)
    if (l.grounded) up_sum += l.up, ++grounded;
  Vec3<T> u, hands, feet, left, right, n;
  if (grounded < 3 || !normalize_to(up_sum, &u)) return identity_rotation<T>();
  if (!mean_contact(limbs, 2, 3, &hands) || !mean_contact(limbs, 0, 1, &feet) || !mean_contact(limbs, 0, 2, &left) ||
      !mean_contact(limbs, 1, 3, &right))
    return identity_rotation<T>();
  if (!normalize_to(glm::cross(hands - feet, left - right), &n)) return identity_rotation<T>();
  if (glm::dot(n, u) < T(0)) n = -n;
  // The half-way quaternion (1 + U.N, U x N) turns U onto N by the angle between them.
  const Vec3<T> axis = glm::cross(u, n);
  return limit_rotation(glm::normalize(Quat<T>(T(1) + glm::dot(u, n), axis.x, axis.y, axis.z)), p.align_limit);
}

/// body turned toward target along the shortest arc by 4 atan(a / 4), a = align_speed * dt in
/// radians (a half angle of 2 atan(a / 4)), or target itself when it is closer than that; then
/// limited to align_limit. *rate_limited says whether align_speed held it short of the target.
template <class T>
Quat<T> turn_body(const PelvisConfig<T> &p, const Quat<T> &body, const Quat<T> &target, T dt, bool *rate_limited) {
  const T half_step = T(2) * std::atan(radians(p.align_speed * dt) / T(4));
  const Quat<T> d = positive_w(target * glm::conjugate(body));
  Vec3<T> axis;
  *rate_limited = d.w < std::cos(half_step) && normalize_to(Vec3<T>(d.x, d.y, d.z), &axis);
  if (!*rate_limited) return limit_rotation(target, p.align_limit);
  const Vec3<T> v = axis * std::sin(half_step);
  return limit_rotation(glm::normalize(Quat<T>(std::cos(half_step), v.x, v.y, v.z) * body), p.align_limit);
}

/// p turned by body about pivot; p itself, exactly, while body is the identity.
template <class T>
Vec3<T> turn_about(const Quat<T> &body, const Vec3<T> &pivot, const Vec3<T> &p) {
  return body == identity_rotation<T>() ? p : pivot + body * (p - pivot);
}

}  // namespace oracle

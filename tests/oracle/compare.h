// How far apart two results are, in the units the accuracy bounds use:
// metres between points, degrees between rotations.
#pragma once

#include <cmath>

#include "convert.h"

namespace oracle {

/// The angle in degrees of the rotation taking a to b (either sign of either quaternion).
template <class T>
double angle_degrees(const Quat<T> &a, const Quat<T> &b) {
  const glm::dquat p = glm::normalize(glm::dquat(a)), q = glm::normalize(glm::dquat(b));
  const glm::dquat s = glm::dot(p, q) < 0 ? -q : q;
  // 2 atan2(|p - s|, |p + s|) stays accurate for tiny angles, where acos does not.
  const double diff = glm::length(glm::dvec4(p.x - s.x, p.y - s.y, p.z - s.z, p.w - s.w));
  const double sum = glm::length(glm::dvec4(p.x + s.x, p.y + s.y, p.z + s.z, p.w + s.w));
  return 4.0 * std::atan2(diff, sum) * 180.0 / 3.14159265358979323846;
}

/// The angle in degrees between two directions (0 when either is zero: no contact yet).
template <class T>
double angle_between_degrees(const Vec3<T> &a, const Vec3<T> &b) {
  const glm::dvec3 p(a), q(b);
  // atan2 of the sine and cosine parts stays accurate for tiny angles, where acos does not.
  return std::atan2(glm::length(glm::cross(p, q)), glm::dot(p, q)) * 180.0 / 3.14159265358979323846;
}

/// The distance between two points, in metres, in double.
template <class T>
double distance(const Vec3<T> &a, const Vec3<T> &b) {
  return glm::distance(glm::dvec3(a), glm::dvec3(b));
}

/// The solved ankle of a limb's output: its solved knee plus the FK calf
/// turned by calf_rotation (the FK foot when nothing was solved).
template <class T>
Vec3<T> solved_ankle(const LimbOutput<T> &o, const LimbPose<T> &pose) {
  return o.knee_solved + o.calf_rotation * (pose.foot - pose.knee);
}

/// A library limb output as a LimbOutput<T> (exact for double).
template <class T>
LimbOutput<T> from_c(const mfp_limb_output &o) {
  return LimbOutput<T>{to_vec<T>(o.ik_position),    to_quat<T>(o.ik_rotation),    to_vec<T>(o.hint_position),
                       to_scalar<T>(o.ik_weight),   to_scalar<T>(o.plant_weight), o.flags,
                       to_vec<T>(o.contact_point),  to_vec<T>(o.contact_normal),  to_quat<T>(o.thigh_rotation),
                       to_quat<T>(o.calf_rotation), to_vec<T>(o.knee_solved)};
}

}  // namespace oracle

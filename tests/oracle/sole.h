// docs/DESIGN.md, "Soles on slopes" (sole_on_slope): whether the ground under a foot is one
// plane, and the ankle moved along U until the sole's lowest corner rests on it (core/sole.cpp).
#pragma once

#include <algorithm>
#include <limits>

#include "config.h"

namespace oracle {

/// A plane: a point on it and its unit normal.
template <class T>
struct GroundPlane {
  Vec3<T> point;   ///< on the plane
  Vec3<T> normal;  ///< unit, on the ray's side
};

/// The point nearest a plane of unit normal n of a sphere of the limb's radius whose lowest
/// point along U is rest: its centre (rest + U radius) moved radius along -n. For a ray, rest.
template <class T>
Vec3<T> nearest_to_plane(const LimbConfig<T> &c, const Vec3<T> &rest, const Vec3<T> &n) {
  return rest + c.up * c.foot_radius - n * c.foot_radius;
}

/// Whether a point lies within 1 cm of the plane, along its normal.
template <class T>
bool on_plane(const GroundPlane<T> &plane, const Vec3<T> &p) {
  return std::abs(glm::dot(p - plane.point, plane.normal)) <= T(0.01);
}

/// The ground under the foot as one plane into *out: the plane through the foot's resting sphere
/// nearest point with the foot hit's unit normal, when the toe and side both hit and their
/// spheres' nearest points lie on it. False over a stair lip or a ledge. The hits are checked,
/// each point its resting point.
template <class T>
bool one_plane_under(const LimbConfig<T> &c, const Hit<T> &foot, const Hit<T> &toe, const Hit<T> &side,
                     GroundPlane<T> *out) {
  const GroundPlane<T> plane = {nearest_to_plane(c, foot.point, foot.normal), foot.normal};
  if (!toe.hit || !side.hit) return false;
  if (!on_plane(plane, nearest_to_plane(c, toe.point, plane.normal))) return false;
  if (!on_plane(plane, nearest_to_plane(c, side.point, plane.normal))) return false;
  *out = plane;
  return true;
}

/// The ankle moved along U until the lowest corner of the sole touches the plane. The sole is the
/// rectangle foot_height under the ankle along the foot's up, from there to foot_length along
/// its forward and foot_half_width to either side along its right (the placed foot's frame).
/// Unchanged while U lies within a degree of the plane, where the move along U would be unbounded.
template <class T>
Vec3<T> sole_resting_ankle(const LimbConfig<T> &c, const Vec3<T> &foot_right, const Vec3<T> &foot_up,
                           const Vec3<T> &foot_forward, const GroundPlane<T> &plane, const Vec3<T> &ankle) {
  const T up_along_normal = glm::dot(c.up, plane.normal);
  if (up_along_normal < std::cos(radians(T(89)))) return ankle;
  const Vec3<T> heel = ankle - foot_up * c.foot_height;
  T lowest = std::numeric_limits<T>::infinity();
  for (const T along : {T(0), c.foot_length})
    for (const T across : {-c.foot_half_width, c.foot_half_width}) {
      const Vec3<T> corner = heel + foot_forward * along + foot_right * across;
      lowest = std::min(lowest, glm::dot(corner - plane.point, plane.normal));
    }
  // A point moved along U rises over the plane by U.N per metre.
  return ankle - c.up * (lowest / up_along_normal);
}

}  // namespace oracle

// docs/DESIGN.md, "Heading": the limb's heading frame from the animation
// (core/heading.cpp).
#pragma once

#include "math.h"

namespace oracle {

/// (right, up, forward) are a rotation's columns: right = up x forward.
template <class T>
struct HeadingFrame {
  Vec3<T> up;       ///< U
  Vec3<T> forward;  ///< fy: the animated forward in the plane normal to U
  Vec3<T> right;    ///< U x fy
};

/// direction projected on the plane normal to up, normalised; false when the
/// projection is shorter than 1/256 (the library's "no reliable heading").
template <class T>
bool project_heading(const Vec3<T> &up, const Vec3<T> &direction, Vec3<T> *out) {
  const Vec3<T> flat = reject(direction, up);
  if (glm::length(flat) < T(1) / T(256)) return false;
  return normalize_to(flat, out);
}

/// fy from the foot rotation, else from the root's, else any perpendicular of U.
template <class T>
HeadingFrame<T> heading_frame(const Vec3<T> &up, const Vec3<T> &forward, const Quat<T> &foot_rotation,
                              const Quat<T> &root_rotation) {
  HeadingFrame<T> h;
  h.up = up;
  if (!project_heading(up, foot_rotation * forward, &h.forward) &&
      !project_heading(up, root_rotation * forward, &h.forward))
    h.forward = any_perpendicular(up);
  h.right = glm::normalize(glm::cross(up, h.forward));
  return h;
}

}  // namespace oracle

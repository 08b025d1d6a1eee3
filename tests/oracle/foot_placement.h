// docs/DESIGN.md, "Contact", "Pitch and roll" and "Soles on slopes": where the foot goes on the
// ground and how it tilts (core/foot_placement.cpp), and the target form every placement and
// blend takes (core/foot_target.h).
#pragma once

#include "foot_rays.h"
#include "sole.h"

namespace oracle {

/// Where a foot goes and how it is turned.
template <class T>
struct FootTarget {
  Vec3<T> position;   ///< the ankle
  Quat<T> rotation;   ///< the foot, world space
  Vec3<T> toe_point;  ///< where the knee hint starts
};

/// a at t <= 0, b at t >= 1 (both exactly), lerp / nlerp between.
template <class T>
FootTarget<T> blend(const FootTarget<T> &a, const FootTarget<T> &b, T t) {
  if (t <= T(0)) return a;
  if (t >= T(1)) return b;
  return FootTarget<T>{lerp(a.position, b.position, t), nlerp(a.rotation, b.rotation, t),
                       lerp(a.toe_point, b.toe_point, t)};
}

/// A placement: the target, and the foot hit's unit normal.
template <class T>
struct Placement {
  FootTarget<T> target;  ///< position C + U h (sole_on_slope: moved along U), rotation delta * R, toe_point C + toe
  Vec3<T> normal;        ///< the foot hit's normal
};

/// v with its elevation out of the plane normal to up limited to +-theta (given as tan theta).
template <class T>
Vec3<T> clamp_elevation(const Vec3<T> &v, const Vec3<T> &up, T tan_limit) {
  const T rise = glm::dot(v, up);
  const Vec3<T> flat = v - up * rise;
  const T limit = glm::length(flat) * tan_limit;
  if (rise > limit) return flat + up * limit;
  if (rise < -limit) return flat - up * limit;
  return v;
}

/// Needs a checked foot hit; a missed toe or side leaves that axis level with the heading. Each
/// hit's point is where its ray or sphere came to rest (resting_point).
/// frame is the one the rays were cast under; `of` the frame the given rotation is tilted from
/// (the FK frame, for the planted placement too).
template <class T>
Placement<T> place_foot(const LimbConfig<T> &c, const HeadingFrame<T> &frame, const HeadingFrame<T> &of,
                        const Quat<T> &rotation, const Hit<T> &foot, const Hit<T> &toe, const Hit<T> &side) {
  const Vec3<T> contact = foot.point;
  Vec3<T> to_toe = toe.hit ? toe.point - contact : frame.forward * c.foot_length;
  to_toe = clamp_elevation(to_toe, frame.up, c.tan_rotation_limit);
  Vec3<T> to_side = side.hit ? side.point - contact : frame.right * c.foot_half_width;
  to_side = clamp_elevation(to_side, frame.up, c.tan_rotation_limit);

  // Ground frame: forward along the toe, up normal to the toe-side plane on
  // U's side, made orthogonal to forward.
  Vec3<T> ground_forward = frame.forward, ground_up = frame.up, n;
  normalize_to(to_toe, &ground_forward);
  if (normalize_to(glm::cross(to_toe, to_side), &n)) {
    if (glm::dot(n, frame.up) < T(0)) n = -n;
    normalize_to(reject(n, ground_forward), &ground_up);
  }
  Vec3<T> ground_right = frame.right;
  normalize_to(glm::cross(ground_up, ground_forward), &ground_right);

  // The rotation from the heading frame `of` onto the ground frame, applied to the given one.
  const Quat<T> tilt_rotation =
      rotation_between(of.right, of.up, of.forward, ground_right, ground_up, ground_forward);
  Vec3<T> ankle = contact + frame.up * c.foot_height;
  GroundPlane<T> plane;
  if (c.sole_on_slope && one_plane_under(c, foot, toe, side, &plane))
    ankle = sole_resting_ankle(c, ground_right, ground_up, ground_forward, plane, ankle);
  return Placement<T>{{ankle, mul(tilt_rotation, rotation), contact + to_toe}, foot.normal};
}

}  // namespace oracle

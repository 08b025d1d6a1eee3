#include "foot_placement.h"

#include "sole.h"

namespace mfp::core {

namespace {

// A lower bound of length(v) without a root: the largest component, or the components' sum over
// sqrt(3) (the constant rounded down), whichever is more.
fx length_lower_bound(vec3 v) {
  const uint64_t x = magnitude(v.x), y = magnitude(v.y), z = magnitude(v.z);
  uint64_t bound = (x + y + z) * 37837 >> 16;  // 37837 / 65536 < 1 / sqrt(3)
  bound = x > bound ? x : bound;
  bound = y > bound ? y : bound;
  bound = z > bound ? z : bound;
  return bound > (uint64_t)kMax ? kMax : (fx)bound;
}

}  // namespace

vec3 clamp_elevation(vec3 v, vec3 up, fx tan_limit) {
  fx rise = dot(v, up);
  if (rise == 0 && tan_limit >= 0) return v;  // level (flat ground): within any limit
  vec3 flat = sub(v, scale(up, rise));
  // The limit grows with the length, so a rise within the limit of a lower bound of it needs no
  // root: the usual case, a slope well inside the rotation limit.
  if (tan_limit >= 0) {
    const fx within = mul_sat(length_lower_bound(flat), tan_limit);
    if (rise <= within && rise >= -within) return v;
  }
  fx limit = mul_sat(length(flat), tan_limit);
  if (rise > limit) return add(flat, scale(up, limit));
  if (rise < -limit) return sub(flat, scale(up, limit));
  return v;
}

namespace {

// The ground frame: forward along the toe vector, up normal to the toe-side plane on
// U's side (the cross product's U component is positive for any elevations below 90 degrees),
// then made orthogonal to forward. The plane's normal stays wide (30 bits) until its one
// normalisation, and ground_right, the cross of two orthonormal vectors, is unit without one
// (rotation_between normalises the result). Without a plane (toe and side vectors parallel), U is
// kept, which need not be normal to the toe vector: then the cross is normalised.
Frame ground_frame(const HeadingFrame &frame, vec3 to_toe, vec3 to_side) {
  vec3 ground_forward = frame.forward, ground_up = frame.up;
  normalize(to_toe, &ground_forward);
  wide3 n;
  bool orthonormal = false;
  if (scale_to_30_bits(cross_raw(to_toe, to_side), &n)) {
    if (dot_scaled(n, frame.up) < 0) n = wide3{-n.x, -n.y, -n.z};
    orthonormal = normalize(reject_scaled(n, ground_forward), &ground_up);
  }
  vec3 ground_right = cross(ground_up, ground_forward);
  if (!orthonormal) normalize(cross_raw(ground_up, ground_forward), &ground_right);
  return Frame{ground_right, ground_up, ground_forward};
}

}  // namespace

Placement place_foot(const LimbConfig &config, const HeadingFrame &frame, const HeadingFrame &of, quat rotation,
                     const Hit &foot, const Hit &toe, const Hit &side) {
  const LimbSettings &s = config.settings;
  const vec3 c = foot.point;
  // A missed toe or side ray: that axis stays level with the heading.
  vec3 to_toe = toe.hit ? sub(toe.point, c) : scale(frame.forward, s.foot_length);
  to_toe = clamp_elevation(to_toe, frame.up, config.tan_rotation_limit);

  vec3 to_side = side.hit ? sub(side.point, c) : scale(frame.right, s.foot_half_width);
  to_side = clamp_elevation(to_side, frame.up, config.tan_rotation_limit);

  Placement p;
  p.target.position = add(c, scale(frame.up, s.foot_height));
  // The rotation taking the heading frame onto the ground frame, applied to the given one with
  // one rounding.
  const Frame ground = ground_frame(frame, to_toe, to_side);
  p.target.rotation = rotation_between(axes(of), ground, rotation);
  GroundPlane plane;
  if (s.sole_on_slope && ground_plane_under(config, c, foot, &plane) && rests_on_plane(config, plane, toe, side))
    p.target.position = sole_resting_ankle(config, ground, plane, p.target.position);
  p.target.toe_point = add(c, to_toe);
  p.normal = foot.normal;
  return p;
}

}  // namespace mfp::core

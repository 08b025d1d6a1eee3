// The oracle's one fixed-point boundary: C-ABI values (Q16.16) to the
// oracle's scalar, exactly for double (mfp_fixed_to_double), and rounded to
// nearest for float.
#pragma once

#include "mfp.h"
#include "types.h"

namespace oracle {

/// A Q16.16 value as T.
template <class T>
T to_scalar(mfp_fixed v) {
  return T(mfp_fixed_to_double(v));
}

/// An mfp_vec3 as a Vec3<T>.
template <class T>
Vec3<T> to_vec(const mfp_vec3 &v) {
  return Vec3<T>(to_scalar<T>(v.x), to_scalar<T>(v.y), to_scalar<T>(v.z));
}

/// An mfp_quat as a Quat<T>, unnormalised (GLM's constructor takes w first).
template <class T>
Quat<T> to_quat(const mfp_quat &q) {
  return Quat<T>(to_scalar<T>(q.w), to_scalar<T>(q.x), to_scalar<T>(q.y), to_scalar<T>(q.z));
}

/// An mfp_hit as a Hit<T>: hit is true only for hit == 1, as the library reads it.
template <class T>
Hit<T> to_hit(const mfp_hit &h) {
  return Hit<T>{h.hit == 1, to_scalar<T>(h.distance), to_vec<T>(h.point), to_vec<T>(h.normal),
                to_vec<T>(h.surface_velocity)};
}

/// The frame input, every field converted as it is (rotations unnormalised,
/// as the library takes them).
template <class T>
Input<T> to_input(const mfp_frame_input &in) {
  Input<T> out;
  out.dt = to_scalar<T>(in.dt);
  out.root_position = to_vec<T>(in.root_position);
  out.root_rotation = to_quat<T>(in.root_rotation);
  for (int id = 0; id < kLimbCount; ++id) {
    const mfp_limb_pose &p = in.limbs[id];
    out.limbs[id] = LimbPose<T>{to_vec<T>(p.foot_position), to_vec<T>(p.knee_position), to_vec<T>(p.hip_position),
                                to_quat<T>(p.foot_rotation)};
  }
  return out;
}

}  // namespace oracle

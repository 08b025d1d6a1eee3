// docs/DESIGN.md, "Leg solve": closed-form two-bone IK by the law of cosines, with
// soft reach and hint blending near the hip-target line (core/two_bone.cpp;
// mfp.h's mfp_solve_two_bone documents the rules).
#pragma once

#include <algorithm>

#include "math.h"

namespace oracle {

/// The chain as it is, where the ankle should go, and where the knee bends.
template <class T>
struct TwoBoneInput {
  Vec3<T> hip, knee, ankle;  ///< current joints
  Vec3<T> target;            ///< where the ankle should go
  Vec3<T> hint;              ///< the knee bends toward it
  T soften;                  ///< 0 off .. 1
};

/// The solve, as mfp_two_bone_output.
template <class T>
struct TwoBoneOutput {
  Quat<T> upper_rotation;  ///< world delta of the thigh (left-multiplied)
  Quat<T> lower_rotation;  ///< world delta of the calf (left-multiplied)
  Vec3<T> knee, ankle;     ///< solved joints
  bool reached;            ///< the ankle is within 1/1024 m of the target
};

/// Closer to the hip-target line than this (m), the hint's side is blended with the current knee's.
template <class T>
constexpr T kHintBlendDistance = T(0.01);

/// The unit direction, normal to u, in which the knee bends.
template <class T>
Vec3<T> bend_direction(const TwoBoneInput<T> &in, const Vec3<T> &u, T thigh) {
  // The library's "no side" radius (its rounding, thigh / 8192 + 8 ulps), kept so
  // both decide alike for a knee on the hip-target line.
  const T no_side = thigh / T(8192) + T(8) / T(65536);
  const Vec3<T> knee_off_line = reject(in.knee - in.hip, u);
  Vec3<T> knee_side;
  if (glm::length(knee_off_line) <= no_side || !normalize_to(knee_off_line, &knee_side))
    knee_side = any_perpendicular(u);
  const Vec3<T> toward_hint = reject(in.hint - in.hip, u);
  const T off_line = glm::length(toward_hint);
  Vec3<T> v = knee_side;
  if (off_line >= kHintBlendDistance<T>)
    normalize_to(toward_hint, &v);
  else
    normalize_to(toward_hint + knee_side * (kHintBlendDistance<T> - off_line), &v);
  // Exactly normal to u (the library only corrects what its rounding left).
  Vec3<T> w;
  return normalize_to(reject(v, u), &w) ? w : any_perpendicular(u);
}

/// The reach used: d, softened past L - s (s = soften * L / 10), within |t - c|..t + c.
template <class T>
T solve_reach(T d, T thigh, T calf, T soften) {
  const T full = thigh + calf;
  const T s = soften * T(0.1) * full;
  T reach = d;
  if (s > T(0) && d > full - s) reach = full - s * s / (s + d - (full - s));
  return std::clamp(reach, std::abs(thigh - calf), full);
}

/// The knee's height over the reach side of the triangle (thigh, calf, reach), by Heron's formula.
template <class T>
T knee_offset(T t, T c, T r) {
  if (r == T(0)) return t;
  const T thin = std::max((c - t + r) * (c + t - r), T(0));
  const T wide = std::max((t + r - c) * (t + r + c), T(0));
  return std::sqrt(thin) * std::sqrt(wide) / (T(2) * r);
}

/// The rotation taking a bone's old frame onto its new one, each frame the bone direction, the
/// bend normal (normal to it) and their cross.
template <class T>
Quat<T> bone_delta(const Vec3<T> &old_bone, const Vec3<T> &old_bend, const Vec3<T> &new_bone,
                   const Vec3<T> &new_bend) {
  return rotation_between(old_bone, old_bend, glm::cross(old_bone, old_bend), new_bone, new_bend,
                          glm::cross(new_bone, new_bend));
}

/// The half-angle quaternion of a turn about the unit n by the angle whose cosine and sine are
/// (c, s) / norm: (norm + c, s n), or for a negative cosine the same rotation as (s, (norm - c) n).
template <class T>
Quat<T> half_angle_turn(const Vec3<T> &n, T norm, T c, T s) {
  const T w = c >= T(0) ? norm + c : s, t = c >= T(0) ? s : norm - c;
  return Quat<T>(w, n.x * t, n.y * t, n.z * t);
}

/// The same deltas as solve_two_bone's, the way the library works them out (core/two_bone.cpp):
/// one base rotation G, the old thigh frame (t, b) onto (u, n = v x u), then a turn about n for
/// each bone, the thigh's (along, -h) / thigh and the calf's ((r - along), h) / calf less the old
/// knee bend (T.C, |T x C|) / (thigh calf). In exact arithmetic both are the same rotations
/// (test_accuracy checks it in double); the benchmarks time this one in float as well.
template <class T>
void deltas_by_turns(const Vec3<T> &thigh_old, const Vec3<T> &calf_old, const Vec3<T> &bend_old, const Vec3<T> &u,
                     const Vec3<T> &v, T along, T off, T reach, Quat<T> *upper, Quat<T> *lower) {
  const T t = glm::length(thigh_old), c = glm::length(calf_old);
  const Vec3<T> n = glm::cross(v, u);
  const Vec3<T> t_old = thigh_old / t;
  const Quat<T> g = rotation_between(t_old, bend_old, glm::cross(t_old, bend_old), u, n, v);
  *upper = glm::normalize(half_angle_turn(n, t, along, -off) * g);
  const T bend_cos = glm::dot(thigh_old, calf_old), bend_sin = glm::dot(glm::cross(thigh_old, calf_old), bend_old);
  const T rest = reach - along;
  *lower = glm::normalize(
      half_angle_turn(n, c * t * c, rest * bend_cos + off * bend_sin, off * bend_cos - rest * bend_sin) * g);
}

/// False when a bone has zero length; else the solve (see mfp_solve_two_bone). kByTurns: the
/// deltas as the library works them out (deltas_by_turns), else frame to frame.
template <class T, bool kByTurns = false>
bool solve_two_bone(const TwoBoneInput<T> &in, TwoBoneOutput<T> *out) {
  const T thigh = glm::distance(in.hip, in.knee), calf = glm::distance(in.knee, in.ankle);
  if (thigh == T(0) || calf == T(0)) return false;
  const Vec3<T> to_target = in.target - in.hip;
  Vec3<T> u(T(0), T(1), T(0));  // always replaced: a thigh of non-zero length has knee != hip
  if (!normalize_to(to_target, &u) && !normalize_to(in.ankle - in.hip, &u)) normalize_to(in.knee - in.hip, &u);
  const T reach = solve_reach(glm::length(to_target), thigh, calf, in.soften);

  T along = reach > T(0) ? (thigh * thigh - calf * calf + reach * reach) / (T(2) * reach) : T(0);
  along = std::clamp(along, -thigh, thigh);
  const T off = knee_offset(thigh, calf, reach);
  const Vec3<T> v = bend_direction(in, u, thigh);
  out->knee = in.hip + u * along + v * off;
  out->ankle = in.hip + u * reach;
  out->reached = glm::distance(out->ankle, in.target) <= T(1) / T(1024);

  // Hinge-preserving deltas: (old bone, old bend normal) -> (new, new).
  Vec3<T> bend_new = any_perpendicular(u);
  normalize_to(glm::cross(v, u), &bend_new);
  const Vec3<T> thigh_old = in.knee - in.hip, calf_old = in.ankle - in.knee;
  const Vec3<T> t_old = glm::normalize(thigh_old), c_old = glm::normalize(calf_old);
  // A straight leg has no old plane: the new one, made normal to the old bones.
  Vec3<T> bend_old = any_perpendicular(t_old);
  if (!normalize_to(glm::cross(thigh_old, calf_old), &bend_old)) normalize_to(reject(bend_new, t_old), &bend_old);
  if constexpr (kByTurns) {
    deltas_by_turns(thigh_old, calf_old, bend_old, u, v, along, off, reach, &out->upper_rotation,
                    &out->lower_rotation);
  } else {
    Vec3<T> t_new = u, c_new = u;
    normalize_to(out->knee - in.hip, &t_new);
    normalize_to(out->ankle - out->knee, &c_new);
    out->upper_rotation = bone_delta(t_old, bend_old, t_new, bend_new);
    out->lower_rotation = bone_delta(c_old, bend_old, c_new, bend_new);
  }
  return true;
}

}  // namespace oracle

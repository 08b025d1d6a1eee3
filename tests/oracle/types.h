// The oracle's public types: what goes in and out of oracle::Character, the
// floating-point counterparts of mfp_ray, mfp_hit, mfp_frame_input and
// mfp_frame_output (capi/include/mfp.h documents every field).
#pragma once

#include <stdint.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace oracle {

/// A 3-vector of the oracle's scalar.
template <class T>
using Vec3 = glm::vec<3, T>;
/// A unit quaternion of the oracle's scalar (GLM's Hamilton convention, q * v rotates v).
template <class T>
using Quat = glm::qua<T>;

/// Four limbs, indexed by MFP_LIMB_* id, as in the library.
constexpr int kLimbCount = 4;
/// Three rays per limb (foot, toe, side), three more from the plant while planted.
constexpr int kRaysPerLimb = 3;
/// The most rays one character casts in a step.
constexpr int kMaxRays = kLimbCount * 2 * kRaysPerLimb;

/// A ground query, as mfp_ray.
template <class T>
struct Ray {
  Vec3<T> origin;     ///< world space
  Vec3<T> direction;  ///< unit: minus the limb's up
  T max_distance;     ///< along direction
  T radius;           ///< 0: a ray; > 0: a sphere of this radius swept along direction (foot_radius)
  int32_t character;  ///< always 0: the oracle steps one character at a time
  int32_t limb;       ///< MFP_LIMB_*
  int32_t kind;       ///< MFP_RAY_*
  int32_t from_plant; ///< 1: cast from the planted position
  uint32_t layer_mask;///< the character's layer mask
};

/// The engine's answer to a Ray, as mfp_hit (checked by the oracle as the library checks it).
template <class T>
struct Hit {
  bool hit;                  ///< false: a miss, every other field ignored
  T distance;                ///< along the ray (a sphere's centre)
  Vec3<T> point;             ///< the contact on the surface
  Vec3<T> normal;            ///< facing the ray origin, any non-zero length
  Vec3<T> surface_velocity;  ///< m/s of the surface at point (0: static ground)
};

/// A miss: every field zero.
template <class T>
Hit<T> miss() {
  return Hit<T>{false, T(0), Vec3<T>(0), Vec3<T>(0), Vec3<T>(0)};
}

/// One limb's FK pose, as mfp_limb_pose.
template <class T>
struct LimbPose {
  Vec3<T> foot;             ///< ankle
  Vec3<T> knee;             ///< knee (or elbow)
  Vec3<T> hip;              ///< hip (or shoulder)
  Quat<T> foot_rotation;    ///< as given (normalised inside the step)
};

/// One step's input, as mfp_frame_input.
template <class T>
struct Input {
  T dt;                          ///< seconds, > 0
  Vec3<T> root_position;         ///< the character's root
  Quat<T> root_rotation;         ///< as given (normalised inside the step)
  LimbPose<T> limbs[kLimbCount]; ///< by limb id; absent limbs ignored
};

/// Bits of LimbOutput::flags: the same values as MFP_FLAG_*.
enum Flags : int32_t {
  kFlagActive = 1,
  kFlagGrounded = 2,
  kFlagPlanted = 4,
  kFlagToeHit = 8,
  kFlagSideHit = 16,
  kFlagReached = 32,
};

/// One limb's result, every field of mfp_limb_output.
template <class T>
struct LimbOutput {
  Vec3<T> ik_position;     ///< final ankle, blended FK <-> placed by ik_weight
  Quat<T> ik_rotation;     ///< final foot rotation, blended likewise
  Vec3<T> hint_position;   ///< knee hint
  T ik_weight;             ///< 0 FK .. 1 placed
  T plant_weight;          ///< plant blend weight * plantedness
  int32_t flags;           ///< Flags
  Vec3<T> contact_point;   ///< last foot-ray contact (held while the ray misses)
  Vec3<T> contact_normal;  ///< its unit normal
  Quat<T> thigh_rotation;  ///< solve_leg: world delta for the thigh (left-multiplied)
  Quat<T> calf_rotation;   ///< solve_leg: world delta for the calf (left-multiplied)
  Vec3<T> knee_solved;     ///< solve_leg: solved knee; else the FK knee
};

/// One step's result, as mfp_frame_output.
template <class T>
struct Output {
  Vec3<T> pelvis_offset;           ///< add to the hips
  LimbOutput<T> limbs[kLimbCount]; ///< by limb id; absent limbs zeroed
  Quat<T> body_rotation;           ///< about the root: the identity unless align_body
};

}  // namespace oracle

// One step's input (the animated pose) and output (the placed limbs).
#pragma once

#include "limb_config.h"
#include "math/quat.h"

namespace mfp::core {

struct LimbPose {
  vec3 foot;          // F: ankle
  quat foot_rotation; // R, unit
  vec3 knee;          // K
  vec3 hip;           // H
};

struct FrameInput {
  fx dt;
  vec3 root;           // P
  quat root_rotation;  // Q, unit
  LimbPose limbs[kLimbCount];
};

enum LimbFlags : int32_t {
  kFlagActive = 1,
  kFlagGrounded = 2,
  kFlagPlanted = 4,
  kFlagToeHit = 8,
  kFlagSideHit = 16,
  kFlagReached = 32,
};

struct LimbOutput {
  vec3 ik_position;
  quat ik_rotation;
  vec3 hint_position;
  fx ik_weight;
  fx plant_weight;
  int32_t flags;
  vec3 contact_point;
  vec3 contact_normal;
  quat thigh_rotation;
  quat calf_rotation;
  vec3 knee_solved;
};

struct FrameOutput {
  vec3 pelvis_offset;
  LimbOutput limbs[kLimbCount];
  quat body_rotation;
};

}  // namespace mfp::core

// A ground query and its answer, as the core sees them. The C layer copies
// these to and from mfp_ray / mfp_hit field by field.
#pragma once

#include "math/vec3.h"

namespace mfp::core {

enum RayKind : int32_t { kRayFoot = 0, kRayToe = 1, kRaySide = 2 };

// How many rays a limb casts in a step: one set of three (a RayKind each) from the FK foot and,
// while planted, a second set from the plant, so that a planted foot follows the ground there.
constexpr int kRaysPerLimb = 3;
constexpr int kMaxRaysPerLimb = 2 * kRaysPerLimb;

struct Ray {
  vec3 origin;
  vec3 direction;  // unit
  fx max_distance;
  fx radius;  // 0: a ray; > 0: a swept sphere
  uint32_t layer_mask;
  int32_t character;
  int32_t limb;
  int32_t kind;  // RayKind
  int32_t from_plant;
};

struct Hit {
  int32_t hit;  // 0 or 1
  fx distance;
  vec3 point;
  vec3 normal;  // facing the ray origin; any non-zero length (only the contact normal is normalised)
  vec3 surface_velocity;  // m/s of the surface at point; used as given
};

constexpr Hit kMiss = {0, 0, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};

// Of a ray cast, what its hit is checked against besides what the limb knows (its direction
// is down the limb's U, its kind its place in the limb's three).
struct CastRay {
  vec3 origin;
  fx max_distance;
};

}  // namespace mfp::core

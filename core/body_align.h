// Body alignment (mfp_pelvis_def.align_body): the rotation that turns the body to the ground
// under its limbs, and its turn toward it over time. Between the plants and the pelvis in a
// step: it reads the limbs' outputs (contacts, grounded flags) and their up vectors.
#pragma once

#include "limb_config.h"
#include "math/quat.h"
#include "pelvis_config.h"

namespace mfp::core {

// What a limb gives the alignment.
struct BodyLimb {
  bool grounded;  // its foot ray hit this step
  vec3 contact;   // where
  vec3 up;        // its unit up vector
};

// Derived once from the settings, so the step needs no trigonometry.
struct BodyAlignLimits {
  fx sin_half_limit;  // sin(align_limit / 2)
  fx cos_half_limit;  // cos(align_limit / 2)
  int64_t speed;      // align_speed in rad/s, Q32
};

BodyAlignLimits make_body_align_limits(const PelvisSettings &settings);

// The shortest rotation taking U (the normalised mean of the grounded limbs' ups) onto the
// ground's normal N = (H - F) x (L - R) on U's side, H, F, L, R the mean contacts of the
// grounded hands, feet, left limbs and right limbs. The identity with fewer than three grounded
// limbs, when one of the four groups has none, or when N is zero. Indexed by limb id; absent
// limbs have grounded false.
quat body_target(const BodyLimb limbs[kLimbCount]);

// q, or the rotation about q's axis at the limit when q turns further than it.
quat limit_body_rotation(const BodyAlignLimits &limits, quat q);

// current turned toward target along the shortest arc by 4 atan(a / 4) (a = speed * dt, in
// radians), or target when closer than that. Measured between current and the result as
// stored, never more than a; at 90 deg/s and 60 Hz at most 0.2% less (0.06% on average).
quat turn_body(const BodyAlignLimits &limits, quat current, quat target, fx dt);

// p turned by body about pivot; p itself, exactly, while body is the identity.
vec3 turn_about(quat body, vec3 pivot, vec3 p);

}  // namespace mfp::core

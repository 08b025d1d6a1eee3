// Sine, cosine and tangent of angles in degrees, in integer arithmetic.
//
// libfixmath's fix16_sin/cos keep global caches and err near ±pi (docs/DESIGN.md,
// "What libfixmath provides"), so the core uses these instead. They run only when a definition is set
// (rotation limit, release angle), never per ray.
#pragma once

#include "math/fixed.h"

namespace mfp::core {

// Accurate to within 1 ulp of Q16.16 for every input.
fx sin_deg(fx degrees);
fx cos_deg(fx degrees);

// s / c of the Q30 sine and cosine: within 1 ulp of Q16.16 (0.73 measured) while the angle is
// within 89 degrees of a multiple of 180, which covers its one use (foot_rotation_limit, 0..89).
// Closer to +-90 the cosine's Q30 rounding is divided by a vanishing cosine: the relative error
// stays below 2e-5 (1.4e-5 measured), and it saturates to kMax/kMin at the pole.
fx tan_deg(fx degrees);

}  // namespace mfp::core

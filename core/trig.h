// Sine, cosine and tangent of angles in degrees, in integer arithmetic.
//
// libfixmath's fix16_sin/cos keep global caches and err near ±pi (DESIGN §4),
// so the core uses these instead. They run only when a definition is set
// (rotation limit, release angle), never per ray.
#pragma once

#include "fixed.h"

namespace mfp::core {

// Accurate to within 1 ulp of Q16.16 for every input.
fx sin_deg(fx degrees);
fx cos_deg(fx degrees);

// Saturates to kMax/kMin near +-90 degrees (mod 180).
fx tan_deg(fx degrees);

}  // namespace mfp::core

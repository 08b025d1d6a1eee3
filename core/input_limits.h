// The ranges mfp accepts (DESIGN §4: inputs are range-checked so that no
// internal product overflows). The C header publishes the same numbers.
#pragma once

#include "fixed.h"

namespace mfp {

constexpr fx kMaxCoordinate = from_int(16384);  // |position component|
constexpr fx kMaxLimbReach = from_int(64);      // limb joint from the root, per axis
constexpr fx kMaxLength = from_int(64);         // lengths and distances in definitions

}  // namespace mfp

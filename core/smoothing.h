// docs/DESIGN.md, "Smoothing" (height_smoothing_time, rotation_smoothing_time): the placed
// target eases toward each step's placement instead of jumping, so a step onto a stair lip does
// not pop. It needs no state of its own: the last target is saved anyway.
#pragma once

#include "foot_target.h"
#include "limb_config.h"

namespace mfp::core {

// This step's placement `placed`, eased from `last`, the target of the step before: the last
// target's offset along U from the placement closes by min(1, dt / height_smoothing_time) (the
// toe point, where the knee hint starts, moves with it), and the rotation is the normalised lerp
// from the last by min(1, dt / rotation_smoothing_time). A time of 0 takes the placement as it
// is. Only the offset along U is eased: in the plane normal to U the foot goes where it is placed.
FootTarget smoothed_target(const LimbConfig &config, const FootTarget &last, const FootTarget &placed, fx dt);

}  // namespace mfp::core

// The raycast callback is the caller's code: a hit that contradicts its ray
// is treated as a miss, so nonsense from the engine cannot move a foot.
#pragma once

#include "ray.h"

namespace mfp::core {

// How far a reported point may be from origin + direction * distance.
constexpr fx kHitPointTolerance = kOne / 256;

// The hit as mfp uses it: a miss when hit is not 0 or 1, the distance is
// outside 0..max_distance, the point is off the ray, or the normal is zero or
// faces away from the ray; otherwise the same hit, its normal as reported (any non-zero length).
Hit checked_hit(const Ray &ray, const Hit &reported);

}  // namespace mfp::core

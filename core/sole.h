// docs/DESIGN.md, "Soles on slopes" (sole_on_slope): the ankle raised along U until the sole's
// lowest corner rests on the plane under the foot.
#pragma once

#include "limb_config.h"
#include "math/quat.h"
#include "ray.h"

namespace mfp::core {

// The plane the foot hit found: a point on it and its unit normal (facing up the ray).
struct GroundPlane {
  vec3 point;
  vec3 normal;
};

// The plane under the foot ray's hit: for a sphere of the limb's radius, through the point of the
// resting sphere nearest the surface. rest is where the ray (the sphere's lowest point along U)
// came to rest; foot the hit as reported (its normal non-zero). False only for a zero normal.
bool ground_plane_under(const LimbConfig &config, vec3 rest, const Hit &foot, GroundPlane *out);

// Whether the toe and side rays came to rest on the same plane (within 1 cm): the ground under
// the foot is one plane, not a stair lip or a ledge. Both must have hit.
bool rests_on_plane(const LimbConfig &config, const GroundPlane &plane, const Hit &toe, const Hit &side);

// The ankle moved along U so that the lowest corner of the sole touches the plane. The sole is
// the rectangle foot_height under the ankle along the foot's up, reaching foot_length along its
// forward and foot_half_width to each side of its right (foot = the placed foot's frame). Unchanged
// when U is within about a degree of lying in the plane.
vec3 sole_resting_ankle(const LimbConfig &config, const Frame &foot, const GroundPlane &plane, vec3 ankle);

}  // namespace mfp::core

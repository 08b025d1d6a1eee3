// docs/DESIGN.md, "Contact" and "Pitch and roll": where the foot goes on the ground and how it tilts.
#pragma once

#include "foot_target.h"
#include "heading.h"
#include "limb_config.h"
#include "ray.h"

namespace mfp::core {

struct Placement {
  // position C + U * h (with sole_on_slope, raised until the sole rests on the plane); rotation
  // delta * R, the ground's tilt applied to the given rotation; toe_point C + toe (clamped).
  FootTarget target;
  vec3 normal;   // the foot ray's surface normal, as reported (not unit)
};

// Needs a foot hit; toe and side may be misses (then the foot is taken flat along that axis).
// Hits must have passed hit_is_valid (a failed one is kMiss), with each point where its ray came
// to rest (rest_hit: a sphere's lowest point along -U); frame is the one the rays were
// cast under. The rotation is tilted from the heading frame `of` onto the ground's: the FK frame
// for both placements, since a plant's yaw (the plant frame times the FK one's inverse) followed
// by the tilt from the plant frame is the tilt from the FK frame.
Placement place_foot(const LimbConfig &config, const HeadingFrame &frame, const HeadingFrame &of, quat rotation,
                     const Hit &foot, const Hit &toe, const Hit &side);

// v with its elevation out of the plane normal to U limited to +-theta
// (given as tan theta). Exposed for tests.
vec3 clamp_elevation(vec3 v, vec3 up, fx tan_limit);

}  // namespace mfp::core

// docs/DESIGN.md, "Extra ray distance" and "Rays": the extra ray distance and the limb's three rays.
// They depend only on the FK pose, so every ray of a step goes out in one
// batch.
#pragma once

#include "heading.h"
#include "limb_config.h"
#include "ray.h"

namespace mfp::core {

// e: the fixed setting, or with auto_extra_ray_distance, max when the foot is
// within foot_ground_threshold of the root along U and min otherwise.
fx extra_ray_distance(const LimbConfig &config, vec3 foot, vec3 root);

// How far the foot, toe and side rays reach with extra ray distance e: the same for the FK and
// the plant's rays of a step.
struct RayLengths {
  fx length[kRaysPerLimb];  // by RayKind
};
RayLengths ray_lengths(const LimbConfig &config, fx extra);

// The foot, toe and side rays (in that order, RayKind values) cast along -U
// from origin above foot.
void foot_rays(const LimbConfig &config, const HeadingFrame &frame, vec3 foot, const RayLengths &lengths,
               uint32_t layer_mask, int32_t character, int32_t from_plant, Ray out[kRaysPerLimb]);

}  // namespace mfp::core

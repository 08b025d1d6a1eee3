// The ground straight under a point, as the reference ground gives it: what
// the measures (measures.cpp, body_tilt.cpp) hold mfp's output against.
#pragma once

#include "mfp.h"
#include "svg/geometry.h"

namespace sim {

constexpr double kProbeLift = 0.5;   // m: probes start this far above the point along up
constexpr double kProbeReach = 1.0;  // m: and find ground this far below it

inline mfp_vec3 fixed_vec(const svg_detail::V3 &v) {
  return {mfp_fixed_from_double(v.x), mfp_fixed_from_double(v.y), mfp_fixed_from_double(v.z)};
}

// One ray straight down along the unit up from kProbeLift above point.
inline bool probe_down(mfp_ground *ground, const svg_detail::V3 &point, const svg_detail::V3 &up, mfp_hit *hit) {
  mfp_ray ray = {};
  ray.origin = fixed_vec(svg_detail::add(point, svg_detail::mul(up, kProbeLift)));
  ray.direction = fixed_vec(svg_detail::mul(up, -1));
  ray.max_distance = mfp_fixed_from_double(kProbeLift + kProbeReach);
  ray.layer_mask = 0xFFFFFFFFu;
  *hit = mfp_hit{};
  return mfp_ground_raycast(&ray, hit, 1, ground) == 0 && hit->hit == 1;
}

}  // namespace sim

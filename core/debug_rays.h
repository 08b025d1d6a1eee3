// docs/DESIGN.md, "Debug rays": every ray a limb cast, kept for the engine to draw.
#pragma once

#include "ray.h"

namespace mfp::core {

constexpr uint32_t kDebugRgbaFoot = 0xFF0000FFu;  // red
constexpr uint32_t kDebugRgbaToe = 0x0000FFFFu;   // blue
constexpr uint32_t kDebugRgbaSide = 0x00FF00FFu;  // green

struct DebugRay {
  vec3 from, to, hit_point;
  int32_t hit, limb, kind;
  uint32_t rgba;
};

// hit: the reported hit if hit_is_valid passed it, kMiss otherwise.
DebugRay debug_ray(const Ray &ray, const Hit &hit);

}  // namespace mfp::core

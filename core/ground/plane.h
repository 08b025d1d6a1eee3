// An infinite, two-sided plane.
#pragma once

#include "nearest.h"
#include "ray_query.h"
#include "math/vec3.h"

namespace mfp::core {

struct Plane {
  vec3 point;    // within +-2^30 raw
  wide3 normal;  // the normal as given, scaled down to 28 bits if larger
  vec3 unit;     // normal normalised once (normalize(-n) is exactly -normalize(n))
};

// False for a zero normal. point within +-2^30 raw.
bool make_plane(vec3 point, vec3 normal, Plane *out);

// A ray parallel to the plane misses it, even one lying in it.
void intersect(const Plane &p, const RayQuery &q, Nearest *best);

}  // namespace mfp::core

// One two-sided triangle: the test that meshes and heightfields share.
#pragma once

#include "nearest.h"
#include "ray_query.h"
#include "math/vec3.h"

namespace mfp::core {

// (b - a) x (c - a) for vertices within +-2^30 raw, computed exactly and then
// scaled down to kNormalBits (wide_math.h); zero for a degenerate triangle.
wide3 triangle_normal(const int64_t va[3], const int64_t vb[3], const int64_t vc[3]);

// Offers the hit of the ray with the closed triangle abc (vertices within
// +-2^30 raw), if any, when the triangle's box overlaps `near`, a box around
// the part of the ray still worth testing.
//
// Watertight: whether the ray's line passes through the triangle is decided
// exactly, from the signs of the volumes d . (A x B) over the three edges
// (A, B relative to the ray origin), in 128-bit integers. A shared edge gives
// exactly opposite volumes in its two triangles, so a ray through an edge or
// a vertex hits at least one of them; a ray in the triangle's plane and a
// degenerate triangle never hit. The distance then comes from the plane
// equation with the normal rounded to 28 bits.
void intersect_triangle(vec3 a, vec3 b, vec3 c, const RayQuery &q, const Bounds &near, Nearest *best);

}  // namespace mfp::core

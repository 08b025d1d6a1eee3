// A solid oriented box. A ray that starts inside it (or on its surface,
// heading out) does not hit it; a ray that touches an edge or a corner does.
#pragma once

#include "nearest.h"
#include "math/quat.h"
#include "ray_query.h"
#include "math/vec3.h"

namespace mfp::core {

struct Box {
  vec3 center;      // within +-2^30 raw
  int64_t half[3];  // half extents, Q16.16 times 2^27 (the axes' scale)
  wide3 axis[3];    // the rotated x, y, z axes, unit with 27 fraction bits
};

// center within +-2^30 raw; half extents in (0, 2^30] raw; rotation any
// non-zero quaternion: the box is rotated by q / |q|, computed exactly (not
// from a rounded unit quaternion) so faces far from the centre stay put.
// False otherwise.
bool make_box(vec3 center, vec3 half_extents, quat rotation, Box *out);

// Slab test with exact rational parameters. At an edge or corner, where the
// ray enters several faces at once, the normal is the first axis's face (x,
// then y, then z).
void intersect(const Box &b, const RayQuery &q, Nearest *best);

}  // namespace mfp::core

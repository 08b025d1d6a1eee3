// A regular grid of heights, y up. Vertex (c, r) is at
// origin + (c * cell, heights[r * columns + c], r * cell); each cell is two
// triangles, (c,r)-(c+1,r)-(c+1,r+1) and (c,r)-(c+1,r+1)-(c,r+1), split along
// the (c,r)-(c+1,r+1) diagonal. Two-sided, like a mesh.
#pragma once

#include <stdint.h>

#include "allocator.h"
#include "nearest.h"
#include "ray_query.h"
#include "math/vec3.h"

namespace mfp::core {

struct Heightfield {
  vec3 origin;
  fx cell;  // > 0
  int32_t columns, rows;  // >= 2
  fx *heights;            // columns * rows, copied
  Bounds bounds;
};

// Copies the heights. The caller guarantees every vertex lies within +-2^30
// raw and that columns * rows elements fit in memory. False when the
// allocator fails.
bool heightfield_create(const Allocator &a, vec3 origin, fx cell, int32_t columns, int32_t rows, const fx *heights,
                        Heightfield *out);
void heightfield_release(const Allocator &a, Heightfield *h);

// Visits only the cells the ray's footprint on the grid crosses (row by row,
// the column span of the ray within each row, widened by a few raw units so
// a ray along a cell boundary visits both sides), in
// row-major order; at equal distance the lower row, then the lower column,
// then the cell's first triangle wins.
void intersect(const Heightfield &h, const RayQuery &q, Nearest *best);

}  // namespace mfp::core

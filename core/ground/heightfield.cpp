#include "heightfield.h"

#include "heightfield_cells.h"
#include "triangle.h"

namespace mfp::core {

bool heightfield_create(const Allocator &a, vec3 origin, fx cell, int32_t columns, int32_t rows, const fx *heights,
                        Heightfield *out) {
  size_t count = (size_t)columns * (size_t)rows;  // the caller checked it fits
  fx *copy = a.allocate_array<fx>(count);
  if (!copy) return false;
  fx lo = heights[0], hi = heights[0];
  for (size_t k = 0; k < count; ++k) {
    copy[k] = heights[k];
    if (heights[k] < lo) lo = heights[k];
    if (heights[k] > hi) hi = heights[k];
  }
  Bounds b;
  b.lo[0] = origin.x;
  b.hi[0] = origin.x + (int64_t)(columns - 1) * cell;
  b.lo[1] = (int64_t)origin.y + lo;
  b.hi[1] = (int64_t)origin.y + hi;
  b.lo[2] = origin.z;
  b.hi[2] = origin.z + (int64_t)(rows - 1) * cell;
  *out = Heightfield{origin, cell, columns, rows, copy, b};
  return true;
}

void heightfield_release(const Allocator &a, Heightfield *h) {
  a.free_array(h->heights, (size_t)h->columns * (size_t)h->rows);
  h->heights = nullptr;
}

void intersect(const Heightfield &h, const RayQuery &q, Nearest *best) {
  int64_t t0, t1;
  if (!clip_to_bounds(q, h.bounds, search_limit(*best, q), &t0, &t1)) return;
  visit_cells(h, q, t0, t1, 0, [&](vec3 v00, vec3 v10, vec3 v11, vec3 v01, const Bounds &near) {
    intersect_triangle(v00, v10, v11, q, near, best);
    intersect_triangle(v00, v11, v01, q, near, best);
    return true;
  });
}

}  // namespace mfp::core

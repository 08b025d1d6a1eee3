#include "heightfield.h"

#include "triangle.h"
#include "wide_math.h"

namespace mfp::core {
namespace {

// Raw units added around every footprint estimate; the estimates are off by
// at most 2 (floored coordinates of floored parameters).
constexpr int64_t kSlack = 4;

vec3 vertex(const Heightfield &h, int64_t c, int64_t r) {
  return {(fx)(h.origin.x + c * h.cell), (fx)((int64_t)h.origin.y + h.heights[r * h.columns + c]),
          (fx)(h.origin.z + r * h.cell)};
}

int64_t clamp64(int64_t v, int64_t lo, int64_t hi) { return v < lo ? lo : (v > hi ? hi : v); }

// The cells [*first, *last] along one grid axis that the coordinates
// [lo, hi] (raw, already widened) touch, among `cells` cells from `start`.
void cell_span(int64_t lo, int64_t hi, int64_t start, int64_t cell, int64_t cells, int64_t *first, int64_t *last) {
  *first = clamp64(floor_div(lo - start, cell), 0, cells - 1);
  *last = clamp64(floor_div(hi - start, cell), 0, cells - 1);
}

}  // namespace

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
  const int64_t cell = h.cell;
  const int64_t z0 = h.origin.z, x0 = h.origin.x;

  int64_t za = coordinate_at(q, 2, t0), zb = coordinate_at(q, 2, t1);
  int64_t r_first, r_last;
  cell_span((za < zb ? za : zb) - kSlack, (za < zb ? zb : za) + 1 + kSlack, z0, cell, h.rows - 1, &r_first,
            &r_last);
  for (int64_t r = r_first; r <= r_last; ++r) {
    // The part of the ray over this row's band of z, widened.
    int64_t ta = t0, tb = t1;
    if (q.d[2] != 0 && !narrow_to_slab(q, 2, z0 + r * cell - kSlack, z0 + (r + 1) * cell + kSlack, &ta, &tb))
      continue;
    int64_t xa = coordinate_at(q, 0, ta), xb = coordinate_at(q, 0, tb);
    int64_t c_first, c_last;
    cell_span((xa < xb ? xa : xb) - kSlack, (xa < xb ? xb : xa) + 1 + kSlack, x0, cell, h.columns - 1, &c_first,
              &c_last);
    Bounds near = segment_bounds(q, ta, tb);
    for (int64_t c = c_first; c <= c_last; ++c) {
      vec3 v00 = vertex(h, c, r), v10 = vertex(h, c + 1, r);
      vec3 v01 = vertex(h, c, r + 1), v11 = vertex(h, c + 1, r + 1);
      intersect_triangle(v00, v10, v11, q, near, best);
      intersect_triangle(v00, v11, v01, q, near, best);
    }
  }
}

}  // namespace mfp::core

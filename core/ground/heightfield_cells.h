// The cells of a heightfield that a ray's path, or a swept sphere's, can
// touch: shared by the ray test (heightfield.cpp) and the sphere sweep
// (sphere_mesh.cpp).
#pragma once

#include "heightfield.h"
#include "wide_math.h"

namespace mfp::core {

namespace heightfield_detail {

// Raw units added around every footprint estimate; the estimates are off by
// at most 2 (floored coordinates of floored parameters).
constexpr int64_t kSlack = 4;

inline vec3 vertex(const Heightfield &h, int64_t c, int64_t r) {
  return {(fx)(h.origin.x + c * h.cell), (fx)((int64_t)h.origin.y + h.heights[r * h.columns + c]),
          (fx)(h.origin.z + r * h.cell)};
}

inline int64_t clamp64(int64_t v, int64_t lo, int64_t hi) { return v < lo ? lo : (v > hi ? hi : v); }

// The cells [*first, *last] along one grid axis that the coordinates
// [lo, hi] (raw, already widened) touch, among `cells` cells from `start`.
inline void cell_span(int64_t lo, int64_t hi, int64_t start, int64_t cell, int64_t cells, int64_t *first,
                      int64_t *last) {
  *first = clamp64(floor_div(lo - start, cell), 0, cells - 1);
  *last = clamp64(floor_div(hi - start, cell), 0, cells - 1);
}

}  // namespace heightfield_detail

// Calls visit(v00, v10, v11, v01, near) for every cell whose footprint the
// path of the ray over [t0, t1], widened by `grow` raw (0 for a ray, the
// radius for a sphere), can touch: row by row, the column span of the path
// within each row, in row-major order; `near` bounds that part of the path,
// grown likewise. Stops when visit returns false.
template <typename Visit>
void visit_cells(const Heightfield &h, const RayQuery &q, int64_t t0, int64_t t1, int64_t grow, Visit visit) {
  using namespace heightfield_detail;
  const int64_t cell = h.cell;
  const int64_t z0 = h.origin.z, x0 = h.origin.x;
  const int64_t slack = kSlack + grow;

  int64_t za = coordinate_at(q, 2, t0), zb = coordinate_at(q, 2, t1);
  int64_t r_first, r_last;
  cell_span((za < zb ? za : zb) - slack, (za < zb ? zb : za) + 1 + slack, z0, cell, h.rows - 1, &r_first, &r_last);
  for (int64_t r = r_first; r <= r_last; ++r) {
    // The part of the path over this row's band of z, widened.
    int64_t ta = t0, tb = t1;
    if (q.d[2] != 0 && !narrow_to_slab(q, 2, z0 + r * cell - slack, z0 + (r + 1) * cell + slack, &ta, &tb))
      continue;
    int64_t xa = coordinate_at(q, 0, ta), xb = coordinate_at(q, 0, tb);
    int64_t c_first, c_last;
    cell_span((xa < xb ? xa : xb) - slack, (xa < xb ? xb : xa) + 1 + slack, x0, cell, h.columns - 1, &c_first,
              &c_last);
    Bounds near = segment_bounds(q, ta, tb);
    for (int i = 0; i < 3; ++i) {
      near.lo[i] -= grow;
      near.hi[i] += grow;
    }
    for (int64_t c = c_first; c <= c_last; ++c)
      if (!visit(vertex(h, c, r), vertex(h, c + 1, r), vertex(h, c + 1, r + 1), vertex(h, c, r + 1), near)) return;
  }
}

}  // namespace mfp::core

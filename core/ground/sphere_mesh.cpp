// A sphere against triangle meshes and heightfields, triangle by triangle.
// Each shape is swept into a copy of the best hit so far, kept only when the
// sphere touches none of the shape's triangles at the start.
#include "sphere_sweep.h"

#include "heightfield_cells.h"

namespace mfp::core {
namespace {

void to_array(vec3 v, int64_t out[3]) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

// Raw units of margin on the bounds tests, for the floored path estimates.
constexpr int64_t kMargin = 2;

}  // namespace

void sweep(const Mesh &m, const SphereQuery &s, Nearest *best) {
  const RayQuery &q = s.q;
  int64_t t0, t1;
  if (!clip_to_bounds(q, grown(m.bounds, s.r + kMargin), search_limit(*best, q), &t0, &t1)) return;
  const Bounds near = grown(segment_bounds(q, t0, t1), s.r + kMargin);
  Nearest local = *best;
  for (int32_t k = 0; k + 2 < m.index_count; k += 3) {
    int64_t a[3], b[3], c[3];
    to_array(m.vertices[m.indices[k]], a);
    to_array(m.vertices[m.indices[k + 1]], b);
    to_array(m.vertices[m.indices[k + 2]], c);
    if (!sweep_triangle(a, b, c, s, near, &local)) return;
  }
  *best = local;
}

void sweep(const Heightfield &h, const SphereQuery &s, Nearest *best) {
  const RayQuery &q = s.q;
  int64_t t0, t1;
  if (!clip_to_bounds(q, grown(h.bounds, s.r + kMargin), search_limit(*best, q), &t0, &t1)) return;
  Nearest local = *best;
  bool touching = false;
  visit_cells(h, q, t0, t1, s.r + kMargin, [&](vec3 v00, vec3 v10, vec3 v11, vec3 v01, const Bounds &near) {
    int64_t a[3], b[3], c[3], d[3];
    to_array(v00, a);
    to_array(v10, b);
    to_array(v11, c);
    to_array(v01, d);
    touching = !sweep_triangle(a, b, c, s, near, &local) || !sweep_triangle(a, c, d, s, near, &local);
    return !touching;
  });
  if (!touching) *best = local;
}

}  // namespace mfp::core

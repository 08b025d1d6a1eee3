#include "mesh.h"

#include "triangle.h"

namespace mfp::core {

bool mesh_allocate(const Allocator &a, int32_t vertex_count, int32_t index_count, Mesh *out) {
  if (vertex_count <= 0 || index_count <= 0) return false;
  if ((uint64_t)vertex_count > SIZE_MAX / sizeof(vec3) || (uint64_t)index_count > SIZE_MAX / sizeof(int32_t))
    return false;
  vec3 *v = a.allocate_array<vec3>((size_t)vertex_count);
  if (!v) return false;
  int32_t *i = a.allocate_array<int32_t>((size_t)index_count);
  if (!i) {
    a.free_array(v, (size_t)vertex_count);
    return false;
  }
  *out = Mesh{v, vertex_count, i, index_count, Bounds{}};
  return true;
}

void mesh_finish(Mesh *m) {
  Bounds &b = m->bounds;
  for (int32_t k = 0; k < m->vertex_count; ++k) {
    const int64_t p[3] = {m->vertices[k].x, m->vertices[k].y, m->vertices[k].z};
    for (int i = 0; i < 3; ++i) {
      if (k == 0 || p[i] < b.lo[i]) b.lo[i] = p[i];
      if (k == 0 || p[i] > b.hi[i]) b.hi[i] = p[i];
    }
  }
}

void mesh_release(const Allocator &a, Mesh *m) {
  a.free_array(m->vertices, (size_t)m->vertex_count);
  a.free_array(m->indices, (size_t)m->index_count);
  m->vertices = nullptr;
  m->indices = nullptr;
  m->vertex_count = m->index_count = 0;
}

void intersect(const Mesh &m, const RayQuery &q, Nearest *best) {
  int64_t t0, t1;
  if (!clip_to_bounds(q, m.bounds, search_limit(*best, q), &t0, &t1)) return;
  Bounds near = segment_bounds(q, t0, t1);
  for (int32_t k = 0; k + 2 < m.index_count; k += 3) {
    intersect_triangle(m.vertices[m.indices[k]], m.vertices[m.indices[k + 1]], m.vertices[m.indices[k + 2]], q,
                       near, best);
  }
}

}  // namespace mfp::core

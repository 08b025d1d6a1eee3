// A triangle mesh: vertices and index triples, copied. Rejected as a whole
// by its bounding box, then every triangle is tested in index order.
#pragma once

#include <stdint.h>

#include "allocator.h"
#include "nearest.h"
#include "ray_query.h"
#include "math/vec3.h"

namespace mfp::core {

struct Mesh {
  vec3 *vertices;  // within +-2^30 raw
  int32_t vertex_count;
  int32_t *indices;  // 3 per triangle, each in [0, vertex_count)
  int32_t index_count;
  Bounds bounds;  // of all vertices
};

// Allocates storage for the given counts (both > 0) for the caller to fill,
// then mesh_finish(). False when the allocator fails (nothing allocated).
bool mesh_allocate(const Allocator &a, int32_t vertex_count, int32_t index_count, Mesh *out);
// Computes the bounds once vertices and indices are filled in.
void mesh_finish(Mesh *m);
void mesh_release(const Allocator &a, Mesh *m);

// At equal distance the earlier triangle wins.
void intersect(const Mesh &m, const RayQuery &q, Nearest *best);

}  // namespace mfp::core

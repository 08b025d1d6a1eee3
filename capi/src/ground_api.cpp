// The reference ground's C functions: validate, convert, call the core.
// Every check happens before anything is allocated or changed, so a failed
// call leaves the ground as it was.
#include <new>

#include "boundary.h"
#include "ground/box.h"
#include "ground/ground.h"
#include "ground/ground_raycast.h"
#include "ground/heightfield.h"
#include "ground/mesh.h"
#include "ground/plane.h"
#include "mfp.h"

#include "export.h"

struct mfp_ground {
  mfp::core::Ground core;
};

namespace {

using mfp::core::fx;
using mfp::core::kMaxCoordinate;

bool is_layer(int32_t layer) { return layer >= 0 && layer <= 31; }
bool is_coordinate(int64_t v) { return v >= -kMaxCoordinate && v <= kMaxCoordinate; }

}  // namespace

MFP_EXPORT mfp_status mfp_ground_create(const mfp_allocator *allocator, mfp_ground **out) {
  if (!out) return MFP_ERR_NULL;
  mfp::core::Allocator a;
  if (!mfp::core::to_core(allocator, &a)) return MFP_ERR_NULL;  // alloc and free are required
  void *memory = a.alloc(sizeof(mfp_ground), alignof(mfp_ground), a.user);
  if (!memory) return MFP_ERR_NO_MEMORY;
  mfp_ground *g = new (memory) mfp_ground;
  mfp::core::ground_init(&g->core, a);
  *out = g;
  return MFP_OK;
}

MFP_EXPORT void mfp_ground_destroy(mfp_ground *g) {
  if (!g) return;
  mfp::core::Allocator a = g->core.allocator;
  mfp::core::ground_release(&g->core);
  g->~mfp_ground();
  a.free(g, sizeof(mfp_ground), a.user);
}

MFP_EXPORT mfp_status mfp_ground_add_plane(mfp_ground *g, mfp_vec3 point, mfp_vec3 normal, int32_t layer) {
  if (!g) return MFP_ERR_NULL;
  if (!is_layer(layer)) return MFP_ERR_INVALID_ARG;
  if (!mfp::core::is_position(mfp::core::to_core(point))) return MFP_ERR_RANGE;
  mfp::core::Plane p;
  if (!mfp::core::make_plane(mfp::core::to_core(point), mfp::core::to_core(normal), &p)) return MFP_ERR_INVALID_ARG;
  return mfp::core::ground_add(&g->core, p, layer) ? MFP_OK : MFP_ERR_NO_MEMORY;
}

MFP_EXPORT mfp_status mfp_ground_add_box(mfp_ground *g, mfp_vec3 center, mfp_vec3 half_extents, mfp_quat rotation,
                                         int32_t layer) {
  if (!g) return MFP_ERR_NULL;
  if (!is_layer(layer)) return MFP_ERR_INVALID_ARG;
  if (!mfp::core::is_position(mfp::core::to_core(center))) return MFP_ERR_RANGE;
  const fx h[3] = {half_extents.x, half_extents.y, half_extents.z};
  for (fx v : h)
    if (v <= 0 || v > kMaxCoordinate) return MFP_ERR_RANGE;
  if (!mfp::core::is_rotation(mfp::core::to_core(rotation))) return MFP_ERR_INVALID_ARG;
  mfp::core::Box b;
  if (!mfp::core::make_box(mfp::core::to_core(center), mfp::core::to_core(half_extents), mfp::core::to_core(rotation), &b))
    return MFP_ERR_INVALID_ARG;
  if (!mfp::core::box_inside_world(b)) return MFP_ERR_RANGE;
  return mfp::core::ground_add(&g->core, b, layer) ? MFP_OK : MFP_ERR_NO_MEMORY;
}

MFP_EXPORT mfp_status mfp_ground_add_heightfield(mfp_ground *g, mfp_vec3 origin, mfp_fixed cell_size,
                                                 int32_t columns, int32_t rows, const mfp_fixed *heights,
                                                 int32_t layer) {
  if (!g || !heights) return MFP_ERR_NULL;
  if (!is_layer(layer)) return MFP_ERR_INVALID_ARG;
  if (columns < 2 || rows < 2) return MFP_ERR_INVALID_ARG;
  if (!mfp::core::is_position(mfp::core::to_core(origin))) return MFP_ERR_RANGE;
  if (cell_size <= 0) return MFP_ERR_RANGE;
  // The far corner must be inside the world too.
  if (!is_coordinate(origin.x + (int64_t)(columns - 1) * cell_size) ||
      !is_coordinate(origin.z + (int64_t)(rows - 1) * cell_size))
    return MFP_ERR_RANGE;
  // Checked before the heights are read: a count that cannot be allocated.
  uint64_t count = (uint64_t)columns * (uint64_t)rows;
  if (count > (uint64_t)SIZE_MAX / sizeof(mfp_fixed)) return MFP_ERR_NO_MEMORY;
  for (uint64_t k = 0; k < count; ++k)
    if (!is_coordinate((int64_t)origin.y + heights[k])) return MFP_ERR_RANGE;
  mfp::core::Heightfield h;
  const mfp::core::Allocator &a = g->core.allocator;
  if (!mfp::core::heightfield_create(a, mfp::core::to_core(origin), cell_size, columns, rows, heights, &h))
    return MFP_ERR_NO_MEMORY;
  if (!mfp::core::ground_add(&g->core, h, layer)) {
    mfp::core::heightfield_release(a, &h);
    return MFP_ERR_NO_MEMORY;
  }
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_ground_add_triangles(mfp_ground *g, const mfp_vec3 *vertices, int32_t vertex_count,
                                               const int32_t *indices, int32_t index_count, int32_t layer) {
  if (!g || !vertices || !indices) return MFP_ERR_NULL;
  if (!is_layer(layer)) return MFP_ERR_INVALID_ARG;
  if (vertex_count < 1 || index_count < 3 || index_count % 3 != 0) return MFP_ERR_INVALID_ARG;
  for (int32_t k = 0; k < vertex_count; ++k)
    if (!mfp::core::is_position(mfp::core::to_core(vertices[k]))) return MFP_ERR_RANGE;
  for (int32_t k = 0; k < index_count; ++k)
    if (indices[k] < 0 || indices[k] >= vertex_count) return MFP_ERR_INVALID_ARG;
  mfp::core::Mesh m;
  const mfp::core::Allocator &a = g->core.allocator;
  if (!mfp::core::mesh_allocate(a, vertex_count, index_count, &m)) return MFP_ERR_NO_MEMORY;
  for (int32_t k = 0; k < vertex_count; ++k) m.vertices[k] = mfp::core::to_core(vertices[k]);
  for (int32_t k = 0; k < index_count; ++k) m.indices[k] = indices[k];
  mfp::core::mesh_finish(&m);
  if (!mfp::core::ground_add(&g->core, m, layer)) {
    mfp::core::mesh_release(a, &m);
    return MFP_ERR_NO_MEMORY;
  }
  return MFP_OK;
}

// A shape index the ground has: shapes are numbered across kinds in the order added.
static bool is_shape(const mfp_ground *g, int32_t shape) {
  return shape >= 0 && shape < mfp::core::ground_shape_count(g->core);
}

MFP_EXPORT mfp_status mfp_ground_set_velocity(mfp_ground *g, int32_t shape, mfp_vec3 velocity) {
  if (!g) return MFP_ERR_NULL;
  if (!is_shape(g, shape)) return MFP_ERR_INVALID_ARG;
  const fx v[3] = {velocity.x, velocity.y, velocity.z};
  for (fx c : v)
    if (c < -mfp::core::kMaxLength || c > mfp::core::kMaxLength) return MFP_ERR_RANGE;
  mfp::core::ground_set_velocity(&g->core, shape, mfp::core::to_core(velocity));
  return MFP_OK;
}

MFP_EXPORT mfp_status mfp_ground_move_shape(mfp_ground *g, int32_t shape, mfp_vec3 delta) {
  if (!g) return MFP_ERR_NULL;
  if (!is_shape(g, shape)) return MFP_ERR_INVALID_ARG;
  return mfp::core::ground_move_shape(&g->core, shape, mfp::core::to_core(delta)) ? MFP_OK : MFP_ERR_RANGE;
}

MFP_EXPORT int32_t mfp_ground_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *ground) {
  if (!ground) return MFP_ERR_NULL;
  if (count < 0) return MFP_ERR_INVALID_ARG;
  if (count > 0 && (!rays || !hits)) return MFP_ERR_NULL;
  const mfp::core::Ground &g = static_cast<const mfp_ground *>(ground)->core;
  // Each ray read where it lies and its hit written where it goes, field by field (a copy of
  // either, written whole and read back in other widths, stalls: it cost more than the cast).
  mfp::core::ground_raycast_all(g, rays, hits, count);
  return 0;
}

#include "ground.h"

#include "general_cast.h"
#include "ground_raycast.h"

namespace mfp::core {
namespace {

template <typename T>
bool add_shape(Ground *g, Array<T> *list, const T &shape, uint8_t kind, int32_t layer) {
  if (list->size >= (size_t)INT32_MAX) return false;
  // Reserve both first, so a failure leaves nothing half-added.
  if (!g->shapes.reserve(g->allocator, g->shapes.size + 1)) return false;
  if (!list->reserve(g->allocator, list->size + 1)) return false;
  g->shapes.push(ShapeRef{kind, (uint8_t)layer, (int32_t)list->size, kZero3});
  list->push(shape);
  return true;
}

}  // namespace

void ground_init(Ground *g, const Allocator &a) { *g = Ground{a, {}, {}, {}, {}, {}}; }

void ground_release(Ground *g) {
  const Allocator &a = g->allocator;
  for (size_t k = 0; k < g->heightfields.size; ++k) heightfield_release(a, &g->heightfields.data[k]);
  for (size_t k = 0; k < g->meshes.size; ++k) mesh_release(a, &g->meshes.data[k]);
  g->shapes.release(a);
  g->planes.release(a);
  g->boxes.release(a);
  g->heightfields.release(a);
  g->meshes.release(a);
}

bool ground_add(Ground *g, const Plane &p, int32_t layer) { return add_shape(g, &g->planes, p, kShapePlane, layer); }
bool ground_add(Ground *g, const Box &b, int32_t layer) { return add_shape(g, &g->boxes, b, kShapeBox, layer); }
bool ground_add(Ground *g, const Heightfield &h, int32_t layer) {
  return add_shape(g, &g->heightfields, h, kShapeHeightfield, layer);
}
bool ground_add(Ground *g, const Mesh &m, int32_t layer) { return add_shape(g, &g->meshes, m, kShapeMesh, layer); }

Hit ground_raycast_general(const Ground &g, const Ray &ray) {
  Hit h;
  cast_general(g, ray, &h);
  return h;
}

}  // namespace mfp::core

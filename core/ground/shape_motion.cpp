// Moving a shape and giving it a velocity (ground.h). A move is checked in
// full before anything changes, so a refused one leaves the shape as it was.
#include "ground.h"

#include "input_limits.h"

namespace mfp::core {
namespace {

bool inside_world(int64_t v) { return v >= -(int64_t)kMaxCoordinate && v <= (int64_t)kMaxCoordinate; }

// Whether every point of the bounds, moved by d, stays inside the world.
bool bounds_fit(const Bounds &b, const int64_t d[3]) {
  for (int i = 0; i < 3; ++i)
    if (!inside_world(b.lo[i] + d[i]) || !inside_world(b.hi[i] + d[i])) return false;
  return true;
}

void move_bounds(Bounds *b, const int64_t d[3]) {
  for (int i = 0; i < 3; ++i) {
    b->lo[i] += d[i];
    b->hi[i] += d[i];
  }
}

// p + d; the caller has checked that it fits.
vec3 moved(vec3 p, const int64_t d[3]) {
  return {(fx)((int64_t)p.x + d[0]), (fx)((int64_t)p.y + d[1]), (fx)((int64_t)p.z + d[2])};
}

bool point_fits(vec3 p, const int64_t d[3]) {
  return inside_world((int64_t)p.x + d[0]) && inside_world((int64_t)p.y + d[1]) && inside_world((int64_t)p.z + d[2]);
}

// Whether the box's centre and every corner, moved by d, stay inside the world.
bool box_fits(const Box &b, const int64_t d[3]) {
  if (!point_fits(b.center, d)) return false;
  int64_t corners[8][3];
  box_corners(b, corners);
  for (const int64_t *c : corners)
    for (int i = 0; i < 3; ++i)
      if (!inside_world(c[i] + d[i])) return false;
  return true;
}

bool move_box(Box *b, const int64_t d[3]) {
  if (!box_fits(*b, d)) return false;
  b->center = moved(b->center, d);
  return true;
}

// A heightfield's bounds hold exactly its extreme vertices.
bool move_heightfield(Heightfield *h, const int64_t d[3]) {
  if (!bounds_fit(h->bounds, d)) return false;
  h->origin = moved(h->origin, d);
  move_bounds(&h->bounds, d);
  return true;
}

// So do a mesh's.
bool move_mesh(Mesh *m, const int64_t d[3]) {
  if (!bounds_fit(m->bounds, d)) return false;
  for (int32_t k = 0; k < m->vertex_count; ++k) m->vertices[k] = moved(m->vertices[k], d);
  move_bounds(&m->bounds, d);
  return true;
}

}  // namespace

void ground_set_velocity(Ground *g, int32_t shape, vec3 velocity) { g->shapes.data[shape].velocity = velocity; }

bool box_inside_world(const Box &b) {
  static const int64_t kStill[3] = {0, 0, 0};
  return box_fits(b, kStill);
}

bool ground_move_shape(Ground *g, int32_t shape, vec3 delta) {
  const ShapeRef &s = g->shapes.data[shape];
  const int64_t d[3] = {delta.x, delta.y, delta.z};
  switch (s.kind) {
    case kShapePlane: {
      Plane &p = g->planes.data[s.index];
      if (!point_fits(p.point, d)) return false;
      p.point = moved(p.point, d);
      return true;
    }
    case kShapeBox: return move_box(&g->boxes.data[s.index], d);
    case kShapeHeightfield: return move_heightfield(&g->heightfields.data[s.index], d);
    case kShapeMesh: return move_mesh(&g->meshes.data[s.index], d);
    default: return false;
  }
}

}  // namespace mfp::core

#include "ground.h"

#include "input_limits.h"
#include "nearest.h"
#include "ray_query.h"
#include "sphere_sweep.h"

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

// v * t / 2^16 rounded half away from zero, without saturating.
int64_t scaled(int64_t v, int64_t t) {
  int64_t p = v * t;
  return (p + (p < 0 ? 0x7FFF : 0x8000)) >> 16;
}

// Whether a direction is unit within 1/64: a sphere is swept only along one, since rounding its
// distance to Q16.16 moves the centre by half an ulp times the direction's length, which the hit
// check's 1/256 m allows only for a direction near unit (every ray mfp casts is one).
bool is_unit(vec3 d) {
  const int64_t limit = (int64_t)1 << 17;
  if (magnitude(d.x) > (uint64_t)limit || magnitude(d.y) > (uint64_t)limit || magnitude(d.z) > (uint64_t)limit)
    return false;
  const int64_t squared = (int64_t)d.x * d.x + (int64_t)d.y * d.y + (int64_t)d.z * d.z;
  return squared >= (int64_t)64512 * 64512 && squared <= (int64_t)66560 * 66560;  // (1 -+ 1/64)^2 * 2^32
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

Hit ground_raycast(const Ground &g, const Ray &ray) {
  if (ray.radius < 0 || ray.radius > kMaxLength) return kMiss;
  if (ray.radius > 0 && !is_unit(ray.direction)) return kMiss;
  SphereQuery s;
  if (!prepare_ray(ray, &s.q)) return kMiss;
  const RayQuery &q = s.q;
  s.r = ray.radius;
  const bool sphere = s.r > 0;
  Nearest best = {};
  vec3 velocity = kZero3;
  for (size_t k = 0; k < g.shapes.size; ++k) {
    const ShapeRef &shape = g.shapes.data[k];
    if (!((q.layer_mask >> shape.layer) & 1u)) continue;
    const bool had = best.found;
    const int64_t before = best.t;
    switch (shape.kind) {
      case kShapePlane:
        sphere ? sweep(g.planes.data[shape.index], s, &best) : intersect(g.planes.data[shape.index], q, &best);
        break;
      case kShapeBox:
        sphere ? sweep(g.boxes.data[shape.index], s, &best) : intersect(g.boxes.data[shape.index], q, &best);
        break;
      case kShapeHeightfield:
        sphere ? sweep(g.heightfields.data[shape.index], s, &best)
               : intersect(g.heightfields.data[shape.index], q, &best);
        break;
      case kShapeMesh:
        sphere ? sweep(g.meshes.data[shape.index], s, &best) : intersect(g.meshes.data[shape.index], q, &best);
        break;
      default: break;
    }
    // A shape replaces the best only with a strictly nearer hit: then it is the one hit.
    if (best.found && (!had || best.t < before)) velocity = shape.velocity;
  }
  if (!best.found) return kMiss;

  // Back to units of the ray's own direction; t <= max_distance << shift, so
  // the rounded distance is still within max_distance.
  int64_t t = q.shift ? (best.t + ((int64_t)1 << (q.shift - 1))) >> q.shift : best.t;
  const int64_t dir[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
  int64_t p[3];
  MFP_UNROLL(4) for (int i = 0; i < 3; ++i) {
    // A ray's point is on it; a sphere's is the contact, about r from its centre.
    p[i] = sphere ? best.point[i] : q.o[i] + scaled(dir[i], t);
    if (p[i] < kMin || p[i] > kMax) return kMiss;
  }
  Hit h;
  h.hit = 1;
  h.distance = (fx)t;
  h.point = {(fx)p[0], (fx)p[1], (fx)p[2]};
  h.normal = best.normal;
  h.surface_velocity = velocity;
  return h;
}

}  // namespace mfp::core

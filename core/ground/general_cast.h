// The reference ground's query in general: every shape kind, rays and swept spheres. Each shape
// is tested in the order added and replaces the nearest hit only when strictly nearer.
//
// A template over the ray's and the hit's types, so that mfp_ground_raycast hands it the caller's
// mfp_ray and mfp_hit themselves: a copy of either, written whole and read back in other widths,
// stalls (it cost a plane ground more than its test). The shape tests stay out of line.
#pragma once

#include "ground.h"
#include "hit_fields.h"
#include "input_limits.h"
#include "nearest.h"
#include "ray_query.h"
#include "sphere_sweep.h"

namespace mfp::core {

// Whether a direction is unit within 1/64: a sphere is swept only along one, since rounding its
// distance to Q16.16 moves the centre by half an ulp times the direction's length, which the hit
// check's 1/256 m allows only for a direction near unit (every ray mfp casts is one).
inline bool is_unit(vec3 d) {
  const int64_t limit = (int64_t)1 << 17;
  if (magnitude(d.x) > (uint64_t)limit || magnitude(d.y) > (uint64_t)limit || magnitude(d.z) > (uint64_t)limit)
    return false;
  const int64_t squared = (int64_t)d.x * d.x + (int64_t)d.y * d.y + (int64_t)d.z * d.z;
  return squared >= (int64_t)64512 * 64512 && squared <= (int64_t)66560 * 66560;  // (1 -+ 1/64)^2 * 2^32
}

// The answer (ground_raycast.h) into *out (hit_fields.h), for a Ray or any struct with its
// fields.
template <typename RayFields, typename HitFields>
inline void cast_general(const Ground &g, const RayFields &ray, HitFields *out) {
  const fx radius = ray.radius;
  if (radius < 0 || radius > kMaxLength) return write_miss(out);
  if (radius > 0 && !is_unit({ray.direction.x, ray.direction.y, ray.direction.z})) return write_miss(out);
  SphereQuery s;
  if (!prepare_ray(ray, &s.q)) return write_miss(out);
  const RayQuery &q = s.q;
  s.r = radius;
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
  if (!best.found) return write_miss(out);
  write_hit_at(q, best.t, sphere ? best.point : nullptr, best.normal, velocity, out);
}

}  // namespace mfp::core

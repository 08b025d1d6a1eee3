// A ray (radius 0) against a ground of planes only: level or sloping floors, the commonest ground
// there is. It is the general query's loop (general_cast.h) with nothing in it but the plane
// test, and gives the same bits: the same shapes in the same order, the same test, and a plane
// replaces the nearest hit only when strictly nearer. Kept in registers, it takes half the
// general loop's time (7.4 against 16 ns a ray on one plane; tests/test_ground_fast_path.cpp
// holds the two equal). A ray straight down (or up) onto a ground of one level plane takes a
// shortcut with no product or division, the same answer again, in mfp_ground_raycast's loop
// (ground_raycast.h: ground_raycast_all, which reads the floor once for a batch): 2.1 ns a ray.
#pragma once

#include "ground.h"
#include "hit_fields.h"
#include "plane.h"

namespace mfp::core {

// Whether cast_at_planes answers this ray on this ground: a ray, not a sphere, along a direction
// that needs no scaling (any unit one), on a ground of planes only. The ray is a Ray, or any
// struct with its fields (ray_query.h, prepare_unit_ray).
template <typename RayFields>
inline bool casts_at_planes(const Ground &g, const RayFields &ray) {
  return ray.radius == 0 && is_unscaled({ray.direction.x, ray.direction.y, ray.direction.z}) &&
         g.planes.size == g.shapes.size;
}

// The nearest of the planes' hits within the ray's layers, into *t and *unit_faces (plane_hit):
// its index, or `count` if none. At equal distance the first plane wins.
inline size_t nearest_plane(const Plane *planes, const ShapeRef *shapes, size_t count, const RayQuery &q, int64_t *t,
                            bool *unit_faces) {
  size_t nearest = count;  // none yet
  int64_t limit = q.tmax;  // the farthest parameter still worth a hit, inclusive
  for (size_t k = 0; k < count; ++k) {
    if (!((q.layer_mask >> shapes[k].layer) & 1u)) continue;
    int64_t at;
    bool faces;
    if (!plane_hit(planes[k], q, limit, &at, &faces)) continue;
    nearest = k;
    *t = at;
    *unit_faces = faces;
    limit = at - 1;  // only a strictly nearer plane replaces it
  }
  return nearest;
}

// Whether the ray points straight along y, a unit long either way (as mfp casts on a character
// whose up is the world's): level_plane_hit answers it on a level plane.
template <typename RayFields>
inline bool is_vertical_unit(const RayFields &ray) {
  return ray.direction.x == 0 && ray.direction.z == 0 && (ray.direction.y == kOne || ray.direction.y == -kOne);
}

// A ground of one level plane, as the rays straight along y need it, read from the ground once
// for a batch of rays: the plane's height, and the normal plane_hit reports to a ray going down
// (or up): the unit one when the plane's own normal points up (down), else its negation.
struct LevelFloor {
  fx height;  // every point of a level plane has its point's y
  vec3 normal_for_down, normal_for_up;
  vec3 velocity;
  uint32_t layer;
};

inline bool is_level_floor(const Ground &g) {
  return g.shapes.size == 1 && g.planes.size == 1 && is_level(g.planes.data[0]);
}

// For a ground is_level_floor.
inline LevelFloor level_floor(const Ground &g) {
  const Plane &p = g.planes.data[0];
  return LevelFloor{p.point.y, facing_normal(p, p.normal.y > 0), facing_normal(p, p.normal.y < 0),
                    g.shapes.data[0].velocity, g.shapes.data[0].layer};
}

// The answer on a level floor for a ray is_vertical_unit: plane_hit's, by level_plane_hit, and
// its point (o.x, the plane's height, o.z), which is o + d t exactly.
template <typename RayFields, typename HitFields>
inline void cast_at_level_floor(const LevelFloor &f, const RayFields &ray, HitFields *out) {
  int64_t t;
  // A negative max_distance, which the ray set-up refuses, is below every t.
  const bool seen = (ray.layer_mask >> f.layer) & 1u;
  if (!seen || !level_plane_hit(f.height, ray.origin.y, ray.direction.y, ray.max_distance, &t)) return write_miss(out);
  const int64_t point[3] = {ray.origin.x, f.height, ray.origin.z};
  write_hit(1, t, point, ray.direction.y < 0 ? f.normal_for_down : f.normal_for_up, f.velocity, out);
}

// The answer, into *out (hit_fields.h).
template <typename RayFields, typename HitFields>
inline void cast_at_planes(const Ground &g, const RayFields &ray, HitFields *out) {
  RayQuery q;
  if (!prepare_unit_ray(ray, &q)) return write_miss(out);
  // On a ground of planes only, shape k is plane k (shapes are numbered in the order added).
  const ShapeRef *shapes = g.shapes.data;
  const Plane *planes = g.planes.data;
  size_t nearest = g.shapes.size;  // none
  int64_t t = 0;
  bool unit_faces = false;
  if (g.shapes.size == 1) {
    // One plane (a level floor): its test alone, kept in registers, where the loop spills them.
    if (((q.layer_mask >> shapes[0].layer) & 1u) && plane_hit(planes[0], q, q.tmax, &t, &unit_faces)) nearest = 0;
  } else {
    nearest = nearest_plane(planes, shapes, g.shapes.size, q, &t, &unit_faces);
  }
  if (nearest == g.shapes.size) return write_miss(out);
  write_hit_at(q, t, nullptr, facing_normal(planes[nearest], unit_faces), shapes[nearest].velocity, out);
}

}  // namespace mfp::core

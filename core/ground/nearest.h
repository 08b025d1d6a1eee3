// The nearest hit found so far while a ray visits the shapes.
#pragma once

#include <stdint.h>

#include "ray_query.h"
#include "math/vec3.h"

namespace mfp::core {

struct Nearest {
  bool found;
  int64_t t;         // Q16.16, in units of the query's direction
  vec3 normal;       // unit, facing the ray
  int64_t point[3];  // raw: the contact of a swept sphere (unused for a ray)
};

// The farthest parameter still worth testing: a hit at exactly this distance
// cannot replace the current one (ties keep the first shape found).
inline int64_t search_limit(const Nearest &n, const RayQuery &q) { return n.found ? n.t : q.tmax; }

// Offers a hit at parameter t whose (any-length, non-zero) normal faces the
// ray exactly. Kept when strictly nearer than the best so far and its unit
// normal still faces the ray's direction after rounding (a ray grazing a
// surface within 2^-16 rad is a miss: the hit contract rejects it anyway).
void offer(Nearest *n, const RayQuery &q, int64_t t, wide3 facing_normal);

// The same for a swept sphere's contact, with its point on the surface.
void offer_contact(Nearest *n, const RayQuery &q, int64_t t, wide3 facing_normal, const int64_t point[3]);

// The same for a normal already normalised (a plane's, once). Inline: the general query's plane
// test is little else.
inline void offer_unit(Nearest *n, const RayQuery &q, int64_t t, vec3 facing_unit) {
  if (n->found && t >= n->t) return;
  if (dot_raw(facing_unit, q.direction) >= 0) return;
  n->found = true;
  n->t = t;
  n->normal = facing_unit;
}

}  // namespace mfp::core

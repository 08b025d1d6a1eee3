// Swept spheres against each shape kind: the first contact of the sphere
// centred on o + d * t, t in [0, search_limit], as Unity's SphereCast finds
// it. Each offers (nearest.h offer_contact) the centre's parameter, the point
// touched on the surface and the surface normal there facing the centre: a
// face's normal on a face, from the contact toward the centre on an edge or a
// vertex.
//
// A shape the sphere touches or overlaps at t = 0 is not hit by it at all
// (like a ray starting inside a box): for a mesh or a heightfield, touching
// any of its triangles is enough.
//
// Integer arithmetic throughout (128-bit where a product needs it), so every
// platform gives the same bits. Not exact to the last bit: the contact point
// is rounded to raw units, the centre's path kept to 2^-8 raw, and a long
// edge's direction (over 2^28 raw) to 2^-27; on 400,000 random sweeps the
// distance was within 3.2e-4 m and the point within 1.6e-4 m of a double
// sweep, the worst at grazing incidence, where any error across the ray is
// multiplied by the cotangent of the angle.
#pragma once

#include "box.h"
#include "heightfield.h"
#include "mesh.h"
#include "nearest.h"
#include "plane.h"
#include "sphere_features.h"

namespace mfp::core {

void sweep(const Plane &p, const SphereQuery &s, Nearest *best);
void sweep(const Box &b, const SphereQuery &s, Nearest *best);
void sweep(const Heightfield &h, const SphereQuery &s, Nearest *best);
void sweep(const Mesh &m, const SphereQuery &s, Nearest *best);

// One closed two-sided triangle, when its box overlaps `near` (a box around
// the centre's path still worth testing, grown by the radius): the face when
// the contact is inside it, else the nearest of its edges and vertices. False
// when the sphere touches it at t = 0 (nothing offered).
bool sweep_triangle(const int64_t a[3], const int64_t b[3], const int64_t c[3], const SphereQuery &s,
                    const Bounds &near, Nearest *best);

// The bounds grown by `by` raw on every side.
Bounds grown(const Bounds &b, int64_t by);

}  // namespace mfp::core

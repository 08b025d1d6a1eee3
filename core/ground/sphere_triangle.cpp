// A sphere against one closed two-sided triangle: its face, its three edges
// and its three vertices.
#include "sphere_sweep.h"

#include "int128.h"
#include "triangle.h"
#include "wide_math.h"

namespace mfp::core {
namespace {

// 2^32 raw: a face contact farther out than this is far outside Q16.16 (a miss).
constexpr int64_t kFarOutside = (int64_t)1 << 32;

struct Triangle {
  const int64_t *v[3];
  wide3 normal;  // (b - a) x (c - a), scaled to 28 bits; zero when degenerate
  int64_t nn;    // |normal|^2 (< 2^57.6), 0 when degenerate
};

// Whether p (in the triangle's plane, up to rounding) lies in the closed triangle: the volumes
// normal . ((v_i - p) x (v_j - p)) all share the normal's orientation. normal * (v - p) fits in
// 64 bits (2^28 * 2^32.5).
bool contains(const Triangle &tri, const int64_t p[3]) {
  const int64_t n[3] = {tri.normal.x, tri.normal.y, tri.normal.z};
  int64_t rel[3][3];
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) rel[k][i] = tri.v[k][i] - p[i];
  for (int k = 0; k < 3; ++k)
    if (is_negative(triple_product(n, rel[k], rel[(k + 1) % 3]))) return false;
  return true;
}

// The signed distance of the start from the plane, times |normal| (< 2^62).
int64_t side_of(const Triangle &tri, const RayQuery &q) {
  const wide3 &n = tri.normal;
  return n.x * (q.o[0] - tri.v[0][0]) + n.y * (q.o[1] - tri.v[0][1]) + n.z * (q.o[2] - tri.v[0][2]);
}

// Whether the sphere at t = 0 touches the triangle: its face, an edge or a vertex.
bool touches(const Triangle &tri, const SphereQuery &s) {
  for (int k = 0; k < 3; ++k)
    if (touches_point(s, tri.v[k]) || touches_segment(s, tri.v[k], tri.v[(k + 1) % 3])) return true;
  if (tri.nn == 0) return false;
  const int64_t side = side_of(tri, s.q), reach = times_length(s.r, tri.normal);
  if (side > reach || side < -reach) return false;
  // The foot of the start on the plane: o - normal * side / |normal|^2.
  const wide3 &n = tri.normal;
  const int64_t f[3] = {n.x, n.y, n.z};
  int64_t foot[3];
  for (int i = 0; i < 3; ++i) foot[i] = s.q.o[i] - div_round_wide(mul_wide(f[i], side), tri.nn);
  return contains(tri, foot);
}

// The face contact, when the sphere meets the plane inside the triangle: then it is the first.
bool sweep_face(const Triangle &tri, const SphereQuery &s, int64_t limit, Contact *out) {
  if (tri.nn == 0) return false;
  const RayQuery &q = s.q;
  const wide3 &n = tri.normal;
  const int64_t side = side_of(tri, q), reach = times_length(s.r, n);
  const int64_t approach = n.x * q.d[0] + n.y * q.d[1] + n.z * q.d[2];
  if (approach == 0 || (approach < 0) == (side < 0)) return false;
  // A sphere that starts across the plane (outside the triangle: touches() ruled out the rest)
  // meets an edge or a vertex first, not the face.
  const int64_t gap = (side < 0 ? -side : side) - reach;
  int64_t t;
  if (gap < 0 || !div_q16(gap, approach < 0 ? -approach : approach, limit, &t)) return false;
  const wide3 facing = side > 0 ? n : wide3{-n.x, -n.y, -n.z};
  int64_t centre[3];
  centre_at(q, t, centre);
  face_contact(centre, facing, reach, out->point);
  // Far outside Q16.16 (a miss anyway) contains() would overflow.
  for (int i = 0; i < 3; ++i)
    if (out->point[i] > kFarOutside || out->point[i] < -kFarOutside) return false;
  if (!contains(tri, out->point)) return false;
  out->t = t;
  out->normal = facing;
  return true;
}

int64_t min3(int64_t a, int64_t b, int64_t c) { return a < b ? (a < c ? a : c) : (b < c ? b : c); }
int64_t max3(int64_t a, int64_t b, int64_t c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); }

}  // namespace

Bounds grown(const Bounds &b, int64_t by) {
  Bounds r = b;
  for (int i = 0; i < 3; ++i) {
    r.lo[i] -= by;
    r.hi[i] += by;
  }
  return r;
}

bool sweep_triangle(const int64_t a[3], const int64_t b[3], const int64_t c[3], const SphereQuery &s,
                    const Bounds &near, Nearest *best) {
  for (int i = 0; i < 3; ++i)
    if (max3(a[i], b[i], c[i]) < near.lo[i] || min3(a[i], b[i], c[i]) > near.hi[i]) return true;
  Triangle tri = {{a, b, c}, triangle_normal(a, b, c), 0};
  const wide3 &n = tri.normal;
  tri.nn = n.x * n.x + n.y * n.y + n.z * n.z;
  if (touches(tri, s)) return false;
  const RayQuery &q = s.q;
  Contact contact;
  // Each feature is solved over the ray's whole length, not up to the best hit so far, so that a
  // shape's answer does not depend on the shapes tested before it.
  if (sweep_face(tri, s, q.tmax, &contact)) {
    offer_contact(best, q, contact.t, contact.normal, contact.point);
    return true;
  }
  // Else the first contact, if any, is on an edge or at a vertex: the earliest of them.
  for (int k = 0; k < 3; ++k)
    if (sweep_segment(s, tri.v[k], tri.v[(k + 1) % 3], q.tmax, &contact))
      offer_contact(best, q, contact.t, contact.normal, contact.point);
  for (int k = 0; k < 3; ++k)
    if (sweep_point(s, tri.v[k], q.tmax, &contact))
      offer_contact(best, q, contact.t, contact.normal, contact.point);
  return true;
}

}  // namespace mfp::core

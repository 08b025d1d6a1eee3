// A sphere against a solid box: the box rounded by the radius, faces, edges
// and corners. The rounded box lies inside the box grown by r on every axis,
// so the sphere first touches where its centre enters the grown box, when
// that entry is on a face (within the box on the other two axes); else the
// contact is on an edge or a corner, the earliest of them.
#include "sphere_sweep.h"

#include "int128.h"
#include "wide_math.h"

namespace mfp::core {
namespace {

// The centre's offset along axis a from the box's centre, at t = 0 and per unit of t, in the
// axes' units (< 2^59.5 and 2^44.8).
void axis_offsets(const Box &b, const RayQuery &q, int a, int64_t *at_start, int64_t *per_unit) {
  const wide3 &u = b.axis[a];
  *at_start = u.x * (q.o[0] - b.center.x) + u.y * (q.o[1] - b.center.y) + u.z * (q.o[2] - b.center.z);
  *per_unit = u.x * q.d[0] + u.y * q.d[1] + u.z * q.d[2];
}

// Whether the sphere at t = 0 touches the box: the start's distance outside each slab, in raw
// units (rounded), within r.
bool touches(const Box &b, const SphereQuery &s) {
  int64_t sum = 0;
  for (int a = 0; a < 3; ++a) {
    int64_t offset, per_unit;
    axis_offsets(b, s.q, a, &offset, &per_unit);
    int64_t outside = (offset < 0 ? -offset : offset) - b.half[a];
    if (outside <= 0) continue;
    outside = div_round(outside, kAxisOne);
    if (outside > s.r) return false;
    sum += outside * outside;  // <= 3 * 2^44
  }
  return sum <= s.r * s.r;
}

// Whether the grown box's entry point lies within the box itself on every axis but the face's.
bool on_face(const Box &b, const RayQuery &q, const SlabEntry &e) {
  for (int a = 0; a < 3; ++a) {
    if (a == e.face) continue;
    int64_t offset, per_unit;
    axis_offsets(b, q, a, &offset, &per_unit);
    // |offset + per_unit * num / den| <= half, times den: products below 2^105.
    const i128 scaled = mul_wide(offset, e.enter.den) + mul_wide(per_unit, e.enter.num);
    const i128 bound = mul_wide(b.half[a], e.enter.den);
    if (less(bound, scaled) || less(scaled, -bound)) return false;
  }
  return true;
}

}  // namespace

void sweep(const Box &b, const SphereQuery &s, Nearest *best) {
  const RayQuery &q = s.q;
  SlabEntry e;
  const BoxEntry entry = enter_box(b, q, s.r * kAxisOne, &e);
  if (entry == BoxEntry::kMiss || touches(b, s)) return;
  Contact contact;
  if (entry == BoxEntry::kEnters && on_face(b, q, e)) {
    int64_t t;
    if (!div_q16(e.enter.num, e.enter.den, q.tmax, &t)) return;
    const wide3 &u = b.axis[e.face];
    const wide3 facing = e.face_sign > 0 ? u : wide3{-u.x, -u.y, -u.z};
    const int64_t f[3] = {facing.x, facing.y, facing.z};
    int64_t centre[3], point[3];
    centre_at(q, t, centre);
    for (int i = 0; i < 3; ++i) point[i] = centre[i] - div_round(f[i] * s.r, kAxisOne);
    offer_contact(best, q, t, facing, point);
    return;
  }
  int64_t corners[8][3];
  box_corners(b, corners);
  // The twelve edges join corners that differ in one bit (one axis). Each is solved over the
  // ray's whole length, so that the box's answer does not depend on the shapes before it.
  for (int k = 0; k < 8; ++k)
    for (int a = 0; a < 3; ++a)
      if (!((k >> a) & 1) && sweep_segment(s, corners[k], corners[k | (1 << a)], q.tmax, &contact))
        offer_contact(best, q, contact.t, contact.normal, contact.point);
  for (int k = 0; k < 8; ++k)
    if (sweep_point(s, corners[k], q.tmax, &contact))
      offer_contact(best, q, contact.t, contact.normal, contact.point);
}

}  // namespace mfp::core

#include "box.h"

#include "int128.h"
#include "wide_math.h"
#include "math/wide_normalize.h"

namespace mfp::core {

bool less(Fraction a, Fraction b) { return less(mul_wide(a.num, b.den), mul_wide(b.num, a.den)); }

bool make_box(vec3 center, vec3 half_extents, quat rotation, Box *out) {
  const int64_t h[3] = {half_extents.x, half_extents.y, half_extents.z};
  for (int64_t v : h)
    if (v <= 0 || v > ((int64_t)1 << 30)) return false;
  int64_t c[4] = {rotation.x, rotation.y, rotation.z, rotation.w};
  int64_t largest = 0;
  for (int64_t v : c) largest = v < 0 ? (-v > largest ? -v : largest) : (v > largest ? v : largest);
  if (largest == 0) return false;
  // The rotation of q / |q| does not depend on |q|: scale q by a power of two
  // (exactly, for any quaternion whose components are below 2) so that
  // its largest component is in [2^15, 2^17).
  while (largest < ((int64_t)1 << 15)) {
    for (int64_t &v : c) v *= 2;
    largest *= 2;
  }
  while (largest >= ((int64_t)1 << 17)) {
    for (int64_t &v : c) v = v < 0 ? -((-v + 1) >> 1) : (v + 1) >> 1;
    largest = (largest + 1) >> 1;
  }
  const int64_t x = c[0], y = c[1], z = c[2], w = c[3];
  const int64_t n = x * x + y * y + z * z + w * w;  // |q|^2 in [2^30, 2^36)
  // The rotation matrix of q / |q| is this matrix divided by |q|^2, exactly,
  // so the axes are orthonormal to the rounding of kAxisOne.
  const int64_t m[3][3] = {
      {w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
      {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
      {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}};
  for (int a = 0; a < 3; ++a) {
    // Column a is the rotated axis a. |entry| <= |q|^2 < 2^36, so entry * 2^27 fits.
    out->axis[a] = {div_round(m[0][a] * kAxisOne, n), div_round(m[1][a] * kAxisOne, n),
                    div_round(m[2][a] * kAxisOne, n)};
    out->half[a] = h[a] * kAxisOne;
  }
  out->center = center;
  return true;
}

void box_corners(const Box &b, int64_t out[8][3]) {
  const int64_t c[3] = {b.center.x, b.center.y, b.center.z};
  for (int k = 0; k < 8; ++k) {
    for (int i = 0; i < 3; ++i) {
      // half is h * 2^27 and the axes have 27 fraction bits: (half >> 27) * axis fits (< 2^57).
      int64_t sum = 0;
      for (int a = 0; a < 3; ++a) {
        const int64_t u[3] = {b.axis[a].x, b.axis[a].y, b.axis[a].z};
        const int64_t term = (b.half[a] / kAxisOne) * u[i];
        sum += ((k >> a) & 1) ? term : -term;
      }
      out[k][i] = c[i] + div_round(sum, kAxisOne);
    }
  }
}

BoxEntry enter_box(const Box &b, const RayQuery &q, int64_t grow, SlabEntry *out) {
  // Along the ray, the offset from the centre along axis a is
  // s(t) = t * den - num with num = axis . (center - o), den = axis . d, and
  // the box is |s| <= half + grow on every axis.
  const int64_t rel[3] = {(int64_t)b.center.x - q.o[0], (int64_t)b.center.y - q.o[1],
                          (int64_t)b.center.z - q.o[2]};
  bool entered = false;
  Fraction enter = {0, 1}, leave = {0, 1};
  bool bounded = false;
  int face = 0;
  int64_t face_sign = 0;
  for (int a = 0; a < 3; ++a) {
    const wide3 &u = b.axis[a];
    int64_t num = u.x * rel[0] + u.y * rel[1] + u.z * rel[2];  // < 2^59.5
    int64_t den = u.x * q.d[0] + u.y * q.d[1] + u.z * q.d[2];  // < 2^44.8
    int64_t h = b.half[a] + grow;                               // <= 2^57 + 2^49
    if (den == 0) {
      if (num - h > 0 || num + h < 0) return BoxEntry::kMiss;  // parallel and outside this slab
      continue;
    }
    // Entering where s = -half (den > 0) or s = +half (den < 0).
    Fraction in = den > 0 ? Fraction{num - h, den} : Fraction{-(num + h), -den};
    Fraction out_at = den > 0 ? Fraction{num + h, den} : Fraction{-(num - h), -den};
    if (!entered || less(enter, in)) {
      entered = true;
      enter = in;
      face = a;
      face_sign = den > 0 ? -1 : 1;  // the entered face's outward normal is -sign(den) * axis
    }
    if (!bounded || less(out_at, leave)) {
      bounded = true;
      leave = out_at;
    }
  }
  if (!entered) return BoxEntry::kMiss;
  if (less(leave, enter)) return BoxEntry::kMiss;  // passes beside the box
  *out = SlabEntry{enter, face, face_sign};
  // Starts inside (or on the surface, heading out), unless the box is behind.
  if (enter.num < 0) return leave.num < 0 ? BoxEntry::kMiss : BoxEntry::kInside;
  return BoxEntry::kEnters;
}

void intersect(const Box &b, const RayQuery &q, Nearest *best) {
  SlabEntry e;
  if (enter_box(b, q, 0, &e) != BoxEntry::kEnters) return;
  int64_t t;
  if (!div_q16(e.enter.num, e.enter.den, search_limit(*best, q), &t)) return;
  const wide3 &u = b.axis[e.face];
  offer(best, q, t, e.face_sign > 0 ? u : wide3{-u.x, -u.y, -u.z});
}

}  // namespace mfp::core

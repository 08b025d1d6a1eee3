#include "sphere_features.h"

#include "int128.h"
#include "wide_math.h"

namespace mfp::core {
namespace {

int64_t dot3(const int64_t a[3], const int64_t b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

i128 dot3_wide(const int64_t a[3], const int64_t b[3]) {
  return mul_wide(a[0], b[0]) + mul_wide(a[1], b[1]) + mul_wide(a[2], b[2]);
}

void cross3(const int64_t a[3], const int64_t b[3], int64_t out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

void to_array(wide3 v, int64_t out[3]) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

// Whether every component of v is within `bound` of zero.
bool within(const int64_t v[3], int64_t bound) {
  for (int i = 0; i < 3; ++i)
    if (v[i] > bound || v[i] < -bound) return false;
  return true;
}

// The sphere's centre at parameter t in units of 2^-8 raw, split into a whole raw part and a
// fraction (0..255): solving from it rather than from a rounded centre keeps the rounding off a
// grazing contact, where an error across the ray is multiplied by the cotangent of the angle.
void fine_centre_at(const RayQuery &q, int64_t t, int64_t whole[3], int64_t fraction[3]) {
  for (int i = 0; i < 3; ++i) {
    const int64_t fine = q.o[i] * 256 + div_round(q.d[i] * t, 256);  // < 2^42
    whole[i] = fine >> 8;  // floor
    fraction[i] = fine - whole[i] * 256;
  }
}

// reach_span, after scaling g, h and rr by one power of two so that all fit in 30 bits.
bool solve_scaled(int64_t g[3], int64_t h[3], int64_t rr, ReachSpan *span) {
  uint64_t largest = magnitude(rr);
  for (int i = 0; i < 3; ++i) largest |= magnitude(g[i]) | magnitude(h[i]);
  const int bits = 64 - count_leading_zeros(largest | 1u);
  const int shift = bits > 30 ? bits - 30 : 0;
  for (int i = 0; i < 3; ++i) {
    g[i] = shift_round(make_i128(g[i]), shift);
    h[i] = shift_round(make_i128(h[i]), shift);
  }
  return reach_span(g, h, shift_round(make_i128(rr), shift), span);
}

// The first contact's parameter, from the span (relative to t0) in which the sphere is within
// reach of a feature: its start, unless the whole span lies before t = 0 (a sphere moving away
// from a feature it has passed meets nothing ahead, however near the ray runs to it: nearly
// along an edge, the roots lie far behind) or after limit. A span that holds t = 0 is clamped to
// it: the caller has checked that the sphere does not touch the feature there, so that is rounding
// (or, for an edge, a touch of its line beyond the ends, which the edge's test then rejects).
bool first_contact(int64_t t0, const ReachSpan &span, int64_t limit, int64_t *t) {
  if (t0 + span.leave < 0) return false;
  *t = t0 + span.enter < 0 ? 0 : t0 + span.enter;
  return *t <= limit;
}

// The contact found at parameter t of the sphere with the point p: the normal from p to the centre.
bool contact_with(const RayQuery &q, int64_t t, const int64_t p[3], Contact *out) {
  int64_t c[3];
  centre_at(q, t, c);
  out->t = t;
  for (int i = 0; i < 3; ++i) out->point[i] = p[i];
  out->normal = {c[0] - p[0], c[1] - p[1], c[2] - p[2]};
  return out->normal.x != 0 || out->normal.y != 0 || out->normal.z != 0;
}

// The parameter where the ray passes closest to the segment ab's line, clamped to [0, limit];
// only a place to solve from, so an estimate: the products are scaled to fit.
int64_t closest_approach(const RayQuery &q, const int64_t a[3], wide3 edge, int64_t limit) {
  int64_t m[3], e[3], g[3], h[3];
  for (int i = 0; i < 3; ++i) m[i] = q.o[i] - a[i];  // < 2^32.5
  to_array(edge, e);                                  // <= 2^28
  cross3(m, e, g);                                    // < 2^61.5
  cross3(q.d, e, h);                                  // < 2^46
  // The distance to the line is |g + h t| / |edge|: least at t = -(g . h) / (h . h).
  const i128 num = dot3_wide(g, h), den = dot3_wide(h, h);
  if (sign(den) == 0) return 0;  // parallel: every place is as close
  const int k = bit_length(den) > 46 ? bit_length(den) - 46 : 0;
  if (bit_length(num) - k > 62) return is_negative(num) ? limit : 0;  // beyond any ray's reach
  const int64_t n = shift_round(num, k), d = shift_round(den, k);
  int64_t t = 0;
  if (n < 0 && !div_q16(-n, d, limit, &t)) t = limit;
  return t;
}

}  // namespace

void centre_at(const RayQuery &q, int64_t t, int64_t out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = q.o[i] + div_round(q.d[i] * t, 65536);
}

void foot_on_line(const int64_t base[3], wide3 dir, const int64_t p[3], int64_t out[3]) {
  int64_t e[3], rel[3];
  to_array(dir, e);
  for (int i = 0; i < 3; ++i) rel[i] = p[i] - base[i];
  const int64_t along = dot3(rel, e);  // < 2^62.6
  const int64_t len2 = dot3(e, e);     // < 2^57.6
  for (int i = 0; i < 3; ++i) out[i] = base[i] + div_round_wide(mul_wide(e[i], along), len2);
}

void face_contact(const int64_t centre[3], wide3 facing, int64_t reach, int64_t out[3]) {
  int64_t f[3];
  to_array(facing, f);
  const int64_t ff = dot3(f, f);  // < 2^57.6
  // f * reach < 2^28 * 2^50.8 takes 128 bits; the quotient is within r.
  for (int i = 0; i < 3; ++i) out[i] = centre[i] - div_round_wide(mul_wide(f[i], reach), ff);
}

bool reach_span(const int64_t g[3], const int64_t h[3], int64_t rr, ReachSpan *out) {
  // a s^2 + 2 b s + c = 0: each below 2^61.6, so b^2 - a c fits in 128 bits.
  const int64_t a = dot3(h, h), b = dot3(g, h), c = dot3(g, g) - rr * rr;
  if (a == 0) return false;
  const i128 disc = mul_wide(b, b) - mul_wide(a, c);
  if (is_negative(disc)) return false;
  const int64_t root = (int64_t)isqrt_wide(disc);  // < 2^62.1
  // The roots (-b -+ root) / a: |b| + root < 2^63.
  out->enter = div_round_wide(mul_wide(-b - root, 65536), a);
  out->leave = div_round_wide(mul_wide(-b + root, 65536), a);
  return true;
}

bool sweep_point(const SphereQuery &s, const int64_t p[3], int64_t limit, Contact *out) {
  const RayQuery &q = s.q;
  int64_t m[3];
  for (int i = 0; i < 3; ++i) m[i] = q.o[i] - p[i];
  const int64_t md = dot3(m, q.d);  // < 2^51.1
  int64_t t0 = 0;
  if (md < 0 && !div_q16(-md, dot3(q.d, q.d), limit, &t0)) t0 = limit;
  // In units of 2^-8 raw: the offset from p, and the motion per unit of s.
  int64_t whole[3], fraction[3], g[3], h[3];
  fine_centre_at(q, t0, whole, fraction);
  for (int i = 0; i < 3; ++i) {
    g[i] = (whole[i] - p[i]) * 256 + fraction[i];
    h[i] = q.d[i] * 256;
  }
  if (!within(g, (s.r + 2) * 256)) return false;  // even at its closest the sphere stays off p
  ReachSpan span;
  int64_t t;
  if (!solve_scaled(g, h, s.r * 256, &span) || !first_contact(t0, span, limit, &t)) return false;
  return contact_with(q, t, p, out);
}

bool sweep_segment(const SphereQuery &s, const int64_t a[3], const int64_t b[3], int64_t limit, Contact *out) {
  const RayQuery &q = s.q;
  int64_t e[3];
  for (int i = 0; i < 3; ++i) e[i] = b[i] - a[i];
  if (e[0] == 0 && e[1] == 0 && e[2] == 0) return false;
  const wide3 edge = reduce_normal(make_i128(e[0]), make_i128(e[1]), make_i128(e[2]));
  // Solve from the closest approach, around the foot of the centre there on the line.
  const int64_t t0 = closest_approach(q, a, edge, limit);
  // The distance to the line is |(c - a) x edge| / |edge|, c the centre: the first contact of a
  // point moving by d x edge from (c - a) x edge with a circle of radius r |edge|, in units of
  // 2^-8 raw. The whole part's product is small when the sphere can reach the line at all.
  int64_t whole[3], fraction[3], m[3], u[3], g[3], f[3], h[3];
  fine_centre_at(q, t0, whole, fraction);
  for (int i = 0; i < 3; ++i) m[i] = whole[i] - a[i];
  // Within the world and a unit direction this is under 2^33, which keeps the cross below 2^62;
  // farther (a miss anyway) it could overflow.
  if (!within(m, (int64_t)1 << 33)) return false;
  to_array(edge, u);
  cross3(m, u, g);  // < 2^62
  // The estimate of t0 may be off: allow twice the radius.
  const int64_t bound = times_length(2 * s.r + 8, edge);
  if (!within(g, bound)) return false;
  cross3(fraction, u, f);
  cross3(q.d, u, h);  // < 2^46
  for (int i = 0; i < 3; ++i) {
    g[i] = g[i] * 256 + f[i];  // < 2^61
    h[i] *= 256;               // < 2^54
  }
  ReachSpan span;
  int64_t t;
  if (!solve_scaled(g, h, times_length(s.r * 256, edge), &span) || !first_contact(t0, span, limit, &t)) return false;
  // Strictly between the ends, decided exactly: 0 < (centre - a) . e < e . e.
  int64_t centre[3], rel[3], foot[3];
  centre_at(q, t, centre);
  for (int i = 0; i < 3; ++i) rel[i] = centre[i] - a[i];
  const i128 along = dot3_wide(rel, e);
  if (sign(along) <= 0 || !less(along, dot3_wide(e, e))) return false;
  foot_on_line(a, edge, centre, foot);
  return contact_with(q, t, foot, out);
}

bool touches_point(const SphereQuery &s, const int64_t p[3]) {
  int64_t m[3];
  for (int i = 0; i < 3; ++i) m[i] = s.q.o[i] - p[i];
  return !less(mul_wide(s.r, s.r), dot3_wide(m, m));
}

bool touches_segment(const SphereQuery &s, const int64_t a[3], const int64_t b[3]) {
  int64_t e[3], rel[3], foot[3];
  for (int i = 0; i < 3; ++i) {
    e[i] = b[i] - a[i];
    rel[i] = s.q.o[i] - a[i];
  }
  const i128 along = dot3_wide(rel, e);
  if (sign(along) <= 0 || !less(along, dot3_wide(e, e))) return false;
  foot_on_line(a, reduce_normal(make_i128(e[0]), make_i128(e[1]), make_i128(e[2])), s.q.o, foot);
  return touches_point(s, foot);
}

}  // namespace mfp::core

// The pieces every sphere sweep is made of: the sphere against a point (a
// vertex, a corner) and against a segment (an edge), the point it touches on
// a face, and whether the sphere already touches one at the start.
//
// The sphere of radius r is centred on o + d * t (RayQuery units). Each test
// first moves to the ray's closest approach to the feature, so that the
// quadratic it then solves has small coefficients: the centre's offset from
// the feature there is at most a few radii (else the sphere cannot reach it),
// whatever the distances along the ray or along the edge.
#pragma once

#include <stdint.h>

#include "ray_query.h"
#include "math/vec3.h"

namespace mfp::core {

// The largest radius a sweep takes (raw): MFP_MAX_LENGTH, 2^22. It keeps the
// products below within their bounds.
constexpr int64_t kMaxSweepRadius = (int64_t)1 << 22;

struct SphereQuery {
  RayQuery q;
  int64_t r;  // 1..kMaxSweepRadius raw
};

// A first contact: the centre's parameter, the point touched and a normal
// from it toward the centre (any length, non-zero).
struct Contact {
  int64_t t;
  int64_t point[3];
  wide3 normal;
};

// The sphere's centre at parameter t, raw and rounded.
void centre_at(const RayQuery &q, int64_t t, int64_t out[3]);

// base + dir * ((p - base) . dir) / |dir|^2, the foot of p on the line
// through base along dir (|dir| <= 2^28.8, |p - base| < 2^33 raw), rounded.
void foot_on_line(const int64_t base[3], wide3 dir, const int64_t p[3], int64_t out[3]);

// Where a point moving by h per unit is within rr of the origin, |g + h s| <= rr: s from enter
// to leave, each times 2^16 rounded (the two roots of |g + h s| = rr).
struct ReachSpan {
  int64_t enter, leave;
};

// The span of s within reach. Every component and rr below 2^30 in magnitude. False when the
// point never comes within reach (or h is zero).
bool reach_span(const int64_t g[3], const int64_t h[3], int64_t rr, ReachSpan *out);

// The first contact of the sphere with point p in [0, limit], if any. The
// caller has checked that the sphere does not touch p at t = 0.
bool sweep_point(const SphereQuery &s, const int64_t p[3], int64_t limit, Contact *out);

// The first contact with the open segment ab (vertices within +-2^30 raw)
// in [0, limit], if it lies strictly between a and b (at an end, sweep_point
// finds it). The caller has checked that the sphere does not touch ab at t = 0.
bool sweep_segment(const SphereQuery &s, const int64_t a[3], const int64_t b[3], int64_t limit, Contact *out);

// The point a sphere centred on `centre` touches on a face: r along -facing (the face's normal
// toward the centre, any length, components within 2^28), given reach = times_length(r, facing):
// centre - facing * reach / |facing|^2, rounded, so within a raw unit of the truth whatever the
// normal's length. (Not r * facing / |facing| rounded: a short normal, a plane's (1, 1, 0) raw or
// a tiny triangle's, has a length far from any integer.)
void face_contact(const int64_t centre[3], wide3 facing, int64_t reach, int64_t out[3]);

// Whether the sphere at t = 0 touches point p (|o - p| <= r).
bool touches_point(const SphereQuery &s, const int64_t p[3]);

// Whether it touches the segment ab between its ends (the ends: touches_point).
bool touches_segment(const SphereQuery &s, const int64_t a[3], const int64_t b[3]);

}  // namespace mfp::core

// An infinite, two-sided plane.
#pragma once

#include "nearest.h"
#include "ray_query.h"
#include "wide_math.h"
#include "math/vec3.h"

namespace mfp::core {

struct Plane {
  vec3 point;    // within +-2^30 raw
  wide3 normal;  // the normal as given, scaled down to 28 bits if larger
  vec3 unit;     // normal normalised once (normalize(-n) is exactly -normalize(n))
};

// False for a zero normal. point within +-2^30 raw.
bool make_plane(vec3 point, vec3 normal, Plane *out);

// Where the ray meets the plane, if at t <= limit and with the plane's unit normal, turned to
// face the ray, still facing its direction after rounding: into *t, and into *unit_faces whether
// that normal is the unit one (else its negation). A ray parallel to the plane misses it, even
// one lying in it.
inline bool plane_hit(const Plane &p, const RayQuery &q, int64_t limit, int64_t *t, bool *unit_faces) {
  const wide3 &n = p.normal;
  // |n| < 2^28.8 and |p - o| < 2^32.5: each sum stays below 2^62.
  int64_t num = n.x * ((int64_t)p.point.x - q.o[0]) + n.y * ((int64_t)p.point.y - q.o[1]) +
                n.z * ((int64_t)p.point.z - q.o[2]);
  int64_t den = n.x * q.d[0] + n.y * q.d[1] + n.z * q.d[2];  // < 2^46.6
  if (den == 0) return false;
  // Both negated when den < 0 (t = num / den either way): then num < 0 means the plane is behind
  // the origin.
  const int64_t flip = den >> 63;  // 0 or -1
  const int64_t ahead = (num ^ flip) - flip, rate = (den ^ flip) - flip;
  if (ahead < 0) return false;
  if (!div_q16(ahead, rate, limit, t)) return false;
  // The negated normal's dot product is the negated dot product: a unit normal's components
  // are within an ulp of 2^16, so negating them is exact.
  const int64_t along = dot_raw(p.unit, q.direction);
  *unit_faces = den < 0;
  return den < 0 ? along < 0 : along > 0;
}

// Whether the plane is level, its normal along y (a floor, or a ceiling): scaling the normal
// down keeps a zero component zero.
inline bool is_level(const Plane &p) { return p.normal.x == 0 && p.normal.z == 0; }

// plane_hit for a level plane at height plane_y and a ray straight along y a unit long either way
// (direction (0, dy, 0), dy = +-2^16): the same t without a product or a division. t =
// n.(p - o) / n.d is then the height from the origin to the plane, signed along dy, exactly. The normal plane_hit
// reports faces the ray: n = (0, ny, 0) faces it when ny and dy differ in sign, and the unit
// normal, (0, +-2^16, 0), agrees in sign with ny, so its facing test after rounding always
// passes (plane_ground.h: level_floor).
inline bool level_plane_hit(fx plane_y, int64_t origin_y, fx dy, int64_t limit, int64_t *t) {
  const int64_t rise = (int64_t)plane_y - origin_y;
  const int64_t at = dy > 0 ? rise : -rise;
  if (at < 0 || at > limit) return false;
  *t = at;
  return true;
}

// The plane's unit normal, or its negation: the one plane_hit found facing the ray.
inline vec3 facing_normal(const Plane &p, bool unit_faces) {
  return unit_faces ? p.unit : vec3{-p.unit.x, -p.unit.y, -p.unit.z};
}

// plane_hit, offered to *best: the general query's plane test.
inline void intersect(const Plane &p, const RayQuery &q, Nearest *best) {
  int64_t t;
  bool unit_faces;
  if (plane_hit(p, q, search_limit(*best, q), &t, &unit_faces)) offer_unit(best, q, t, facing_normal(p, unit_faces));
}

}  // namespace mfp::core

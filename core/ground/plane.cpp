#include "plane.h"

#include "wide_math.h"

namespace mfp::core {

bool make_plane(vec3 point, vec3 normal, Plane *out) {
  if (normal.x == 0 && normal.y == 0 && normal.z == 0) return false;
  out->point = point;
  // Scaling does not move the plane: t = n.(p - o) / n.d is scale-free.
  out->normal = reduce_normal(make_i128(normal.x), make_i128(normal.y), make_i128(normal.z));
  return normalize(out->normal, &out->unit);
}

void intersect(const Plane &p, const RayQuery &q, Nearest *best) {
  const wide3 &n = p.normal;
  // |n| < 2^28.8 and |p - o| < 2^32.5: each sum stays below 2^62.
  int64_t num = n.x * ((int64_t)p.point.x - q.o[0]) + n.y * ((int64_t)p.point.y - q.o[1]) +
                n.z * ((int64_t)p.point.z - q.o[2]);
  int64_t den = n.x * q.d[0] + n.y * q.d[1] + n.z * q.d[2];  // < 2^46.6
  if (den == 0) return;
  if (num != 0 && (num < 0) != (den < 0)) return;  // behind the origin
  int64_t t;
  if (!div_q16(num < 0 ? -num : num, den < 0 ? -den : den, search_limit(*best, q), &t)) return;
  offer_unit(best, q, t, den < 0 ? p.unit : neg(p.unit));
}

}  // namespace mfp::core

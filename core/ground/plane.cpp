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

}  // namespace mfp::core

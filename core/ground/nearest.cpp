#include "nearest.h"

namespace mfp::core {

void offer(Nearest *n, const RayQuery &q, int64_t t, wide3 facing_normal) {
  if (n->found && t >= n->t) return;
  vec3 unit;
  if (!normalize(facing_normal, &unit)) return;
  if (dot_raw(unit, q.direction) >= 0) return;
  n->found = true;
  n->t = t;
  n->normal = unit;
}

}  // namespace mfp::core

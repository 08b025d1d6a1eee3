#include "nearest.h"

namespace mfp::core {

void offer(Nearest *n, const RayQuery &q, int64_t t, wide3 facing_normal) {
  if (n->found && t >= n->t) return;
  vec3 unit;
  if (!normalize(facing_normal, &unit)) return;
  offer_unit(n, q, t, unit);
}

void offer_contact(Nearest *n, const RayQuery &q, int64_t t, wide3 facing_normal, const int64_t point[3]) {
  if (n->found && t >= n->t) return;
  offer(n, q, t, facing_normal);
  if (!n->found || n->t != t) return;  // refused: the normal does not face the ray
  for (int i = 0; i < 3; ++i) n->point[i] = point[i];
}

}  // namespace mfp::core

// A sphere against an infinite two-sided plane: it touches when the centre
// is r from the plane, on the side it starts.
#include "sphere_sweep.h"

#include "wide_math.h"

namespace mfp::core {

void sweep(const Plane &p, const SphereQuery &s, Nearest *best) {
  const RayQuery &q = s.q;
  const wide3 &n = p.normal;  // <= 2^28 per component
  // Signed distance of the start times |n|, as in the ray test: < 2^62.
  const int64_t side = n.x * (q.o[0] - p.point.x) + n.y * (q.o[1] - p.point.y) + n.z * (q.o[2] - p.point.z);
  const int64_t reach = times_length(s.r, n);  // < 2^51
  if (side <= reach && side >= -reach) return;  // touching at the start
  const int64_t approach = n.x * q.d[0] + n.y * q.d[1] + n.z * q.d[2];
  if (approach == 0 || (approach < 0) == (side < 0)) return;  // parallel, or moving away
  const int64_t gap = (side < 0 ? -side : side) - reach;
  int64_t t;
  if (!div_q16(gap, approach < 0 ? -approach : approach, search_limit(*best, q), &t)) return;
  // The normal facing the start, and the contact r along it below the centre.
  const wide3 facing = side > 0 ? n : wide3{-n.x, -n.y, -n.z};
  int64_t centre[3], point[3];
  centre_at(q, t, centre);
  face_contact(centre, facing, reach, point);
  offer_contact(best, q, t, facing, point);
}

}  // namespace mfp::core

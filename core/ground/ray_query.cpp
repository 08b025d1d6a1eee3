#include "ray_query.h"

namespace mfp {

bool prepare_ray(const Ray &ray, RayQuery *q) {
  if (ray.max_distance < 0) return false;
  int64_t d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
  int64_t largest = 0;
  for (int64_t c : d) {
    int64_t m = c < 0 ? -c : c;
    if (m > largest) largest = m;
  }
  if (largest == 0) return false;
  int shift = 0;
  while ((largest >> shift) >= ((int64_t)1 << 17)) ++shift;
  for (int i = 0; i < 3; ++i) {
    if (shift) {
      // Round half away from zero, symmetric in sign.
      int64_t m = d[i] < 0 ? -d[i] : d[i];
      m = (m + ((int64_t)1 << (shift - 1))) >> shift;
      d[i] = d[i] < 0 ? -m : m;
    }
    q->d[i] = d[i];
  }
  q->o[0] = ray.origin.x;
  q->o[1] = ray.origin.y;
  q->o[2] = ray.origin.z;
  q->shift = shift;
  int64_t tmax = (int64_t)ray.max_distance * ((int64_t)1 << shift);
  q->tmax = tmax > kMaxParam ? kMaxParam : tmax;
  q->direction = ray.direction;
  q->layer_mask = ray.layer_mask;
  return true;
}

bool clip_to_bounds(const RayQuery &q, const Bounds &b, int64_t limit, int64_t *t0, int64_t *t1) {
  int64_t enter = 0, leave = limit;
  for (int i = 0; i < 3; ++i) {
    if (q.d[i] == 0) {
      if (q.o[i] < b.lo[i] || q.o[i] > b.hi[i]) return false;
      continue;
    }
    // (bound - o) < 2^33 raw, times 2^16 stays far inside 64 bits.
    int64_t ta = (b.lo[i] - q.o[i]) * 65536 / q.d[i];
    int64_t tb = (b.hi[i] - q.o[i]) * 65536 / q.d[i];
    if (ta > tb) {
      int64_t s = ta;
      ta = tb;
      tb = s;
    }
    // Truncated quotients: widen by one unit so the range stays conservative.
    if (ta - 1 > enter) enter = ta - 1;
    if (tb + 1 < leave) leave = tb + 1;
    if (enter > leave) return false;
  }
  *t0 = enter;
  *t1 = leave;
  return true;
}

Bounds segment_bounds(const RayQuery &q, int64_t t0, int64_t t1) {
  Bounds r;
  for (int i = 0; i < 3; ++i) {
    int64_t a = coordinate_at(q, i, t0), b = coordinate_at(q, i, t1);
    // coordinate_at floors: the true coordinate is below the floor + 1.
    r.lo[i] = a < b ? a : b;
    r.hi[i] = (a < b ? b : a) + 1;
  }
  return r;
}

}  // namespace mfp

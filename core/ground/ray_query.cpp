#include "ray_query.h"

#include "wide_math.h"

namespace mfp::core {

bool prepare_any_ray(const Ray &ray, RayQuery *q) {
  if (ray.max_distance < 0) return false;
  const int64_t d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
  // The largest component's top bit is its magnitudes' OR's: every component below 2^17 (any
  // unit direction) needs no shift, and a larger one the shift that brings it below.
  const uint64_t any = magnitude(d[0]) | magnitude(d[1]) | magnitude(d[2]);
  if (any == 0) return false;
  const int bits = 64 - count_leading_zeros(any);
  const int shift = bits > 17 ? bits - 17 : 0;
  MFP_UNROLL(4) for (int i = 0; i < 3; ++i) {
    int64_t c = d[i];
    if (shift) {
      // Round half away from zero, symmetric in sign.
      const int64_t m = (int64_t)((magnitude(c) + ((uint64_t)1 << (shift - 1))) >> shift);
      c = c < 0 ? -m : m;
    }
    q->d[i] = c;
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

bool narrow_to_slab(const RayQuery &q, int axis, int64_t lo, int64_t hi, int64_t *enter, int64_t *leave) {
  if (q.d[axis] == 0) return q.o[axis] >= lo && q.o[axis] <= hi;
  // (bound - o) < 2^33 raw, times 2^16 stays far inside 64 bits.
  int64_t ta = floor_div((lo - q.o[axis]) * 65536, q.d[axis]);
  int64_t tb = floor_div((hi - q.o[axis]) * 65536, q.d[axis]);
  if (ta > tb) {
    int64_t s = ta;
    ta = tb;
    tb = s;
  }
  // Floored quotients are within a unit below the true values: widen by one.
  if (ta - 1 > *enter) *enter = ta - 1;
  if (tb + 1 < *leave) *leave = tb + 1;
  return *enter <= *leave;
}

bool clip_to_bounds(const RayQuery &q, const Bounds &b, int64_t limit, int64_t *t0, int64_t *t1) {
  int64_t enter = 0, leave = limit;
  MFP_UNROLL(4) for (int i = 0; i < 3; ++i)
    if (!narrow_to_slab(q, i, b.lo[i], b.hi[i], &enter, &leave)) return false;
  *t0 = enter;
  *t1 = leave;
  return true;
}

Bounds segment_bounds(const RayQuery &q, int64_t t0, int64_t t1) {
  Bounds r;
  MFP_UNROLL(4) for (int i = 0; i < 3; ++i) {
    int64_t a = coordinate_at(q, i, t0), b = coordinate_at(q, i, t1);
    // coordinate_at floors: the true coordinate is below the floor + 1.
    r.lo[i] = a < b ? a : b;
    r.hi[i] = (a < b ? b : a) + 1;
  }
  return r;
}

}  // namespace mfp::core

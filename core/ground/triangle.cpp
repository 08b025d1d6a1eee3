#include "triangle.h"

#include "int128.h"
#include "wide_math.h"

namespace mfp::core {
namespace {

int64_t min3(int64_t a, int64_t b, int64_t c) { return a < b ? (a < c ? a : c) : (b < c ? b : c); }
int64_t max3(int64_t a, int64_t b, int64_t c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); }

}  // namespace

wide3 triangle_normal(const int64_t va[3], const int64_t vb[3], const int64_t vc[3]) {
  // Edges are below 2^31 raw, so each product fits in 64 bits and each difference in 128.
  int64_t e1[3], e2[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = vb[i] - va[i];
    e2[i] = vc[i] - va[i];
  }
  return reduce_normal(mul_wide(e1[1], e2[2]) - mul_wide(e1[2], e2[1]), mul_wide(e1[2], e2[0]) - mul_wide(e1[0], e2[2]),
                       mul_wide(e1[0], e2[1]) - mul_wide(e1[1], e2[0]));
}

void intersect_triangle(vec3 a, vec3 b, vec3 c, const RayQuery &q, const Bounds &near, Nearest *best) {
  const int64_t va[3] = {a.x, a.y, a.z}, vb[3] = {b.x, b.y, b.z}, vc[3] = {c.x, c.y, c.z};
  for (int i = 0; i < 3; ++i)
    if (max3(va[i], vb[i], vc[i]) < near.lo[i] || min3(va[i], vb[i], vc[i]) > near.hi[i]) return;

  int64_t A[3], B[3], C[3];
  for (int i = 0; i < 3; ++i) {
    A[i] = va[i] - q.o[i];
    B[i] = vb[i] - q.o[i];
    C[i] = vc[i] - q.o[i];
  }
  // Each d[i] * A[j] fits in 64 bits (2^17 * 2^32.5).
  int s[3] = {sign(triple_product(q.d, A, B)), sign(triple_product(q.d, B, C)), sign(triple_product(q.d, C, A))};
  bool positive = s[0] > 0 || s[1] > 0 || s[2] > 0;
  bool negative = s[0] < 0 || s[1] < 0 || s[2] < 0;
  if (positive == negative) return;  // outside the triangle, or in its plane / degenerate

  // The volumes sum to d . N with N = (b - a) x (c - a), which is therefore
  // non-zero with the volumes' sign.
  wide3 n = triangle_normal(va, vb, vc);
  int64_t den = n.x * q.d[0] + n.y * q.d[1] + n.z * q.d[2];  // < 2^46.6
  // A rounded normal that no longer agrees with the exact orientation means a
  // ray grazing the plane within 2^-27 rad: no hit.
  if (den == 0 || (den > 0) != positive) return;
  int64_t num = n.x * A[0] + n.y * A[1] + n.z * A[2];  // < 2^62
  if (num != 0 && (num < 0) != (den < 0)) return;     // behind the origin
  int64_t t;
  if (!div_q16(num < 0 ? -num : num, den < 0 ? -den : den, search_limit(*best, q), &t)) return;
  offer(best, q, t, den < 0 ? n : wide3{-n.x, -n.y, -n.z});
}

}  // namespace mfp::core

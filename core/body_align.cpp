#include "body_align.h"

#include "math/trig.h"

namespace mfp::core {
namespace {

// round(pi / 180 * 2^32).
constexpr int64_t kRadiansPerDegreeQ32 = 74961321;
constexpr int64_t kOneQ30 = (int64_t)1 << 30;

// The mean of the contacts of the grounded limbs among ids a and b; false when neither is.
bool mean_contact(const BodyLimb limbs[kLimbCount], int a, int b, vec3 *out) {
  const BodyLimb &la = limbs[a], &lb = limbs[b];
  if (la.grounded && lb.grounded) {
    // Floor halves of 64-bit sums: no overflow, the same on every target.
    *out = vec3{(fx)(((int64_t)la.contact.x + lb.contact.x) >> 1), (fx)(((int64_t)la.contact.y + lb.contact.y) >> 1),
                (fx)(((int64_t)la.contact.z + lb.contact.z) >> 1)};
    return true;
  }
  if (!la.grounded && !lb.grounded) return false;
  *out = la.grounded ? la.contact : lb.contact;
  return true;
}

quat negated(quat q) { return {-q.x, -q.y, -q.z, -q.w}; }

}  // namespace

BodyAlignLimits make_body_align_limits(const PelvisSettings &s) {
  const fx half = s.align_limit / 2;
  return BodyAlignLimits{sin_deg(half), cos_deg(half), ((int64_t)s.align_speed * kRadiansPerDegreeQ32) >> 16};
}

quat body_target(const BodyLimb limbs[kLimbCount]) {
  int grounded = 0;
  vec3 up_sum = kZero3;
  for (int id = 0; id < kLimbCount; ++id) {
    if (!limbs[id].grounded) continue;
    ++grounded;
    up_sum = add(up_sum, limbs[id].up);
  }
  if (grounded < 3) return kIdentity;
  vec3 hands, feet, left, right;
  if (!mean_contact(limbs, 2, 3, &hands) || !mean_contact(limbs, 0, 1, &feet) || !mean_contact(limbs, 0, 2, &left) ||
      !mean_contact(limbs, 1, 3, &right))
    return kIdentity;
  vec3 up, normal;
  if (!normalize(up_sum, &up) || !normalize(cross_raw(sub(hands, feet), sub(left, right)), &normal)) return kIdentity;
  if (dot_raw(normal, up) < 0) normal = neg(normal);
  // The shortest arc from up to normal: (up x normal, 1 + up . normal), normalised; never
  // zero, as the normal is on up's side.
  const vec3 axis = cross(up, normal);
  quat q;
  if (!normalize(quat{axis.x, axis.y, axis.z, add_sat(kOne, dot(up, normal))}, &q)) return kIdentity;
  return q;
}

quat limit_body_rotation(const BodyAlignLimits &limits, quat q) {
  if (q.w < 0) q = negated(q);
  const vec3 v = {q.x, q.y, q.z};
  // Compared by the half angle's sine, which resolves small angles (its cosine would not).
  if (!length_exceeds(v, limits.sin_half_limit)) return q;
  vec3 axis;
  if (!normalize(v, &axis)) return q;
  const vec3 w = scale(axis, limits.sin_half_limit);
  return quat{w.x, w.y, w.z, limits.cos_half_limit};
}

quat turn_body(const BodyAlignLimits &limits, quat current, quat target, fx dt) {
  quat d = mul(target, conjugate(current));
  if (d.w < 0) d = negated(d);
  // t = a / 4 in Q30; a turn of 4 atan(t) has half-angle cosine (1 - t^2) / (1 + t^2) and sine
  // 2t / (1 + t^2): rational, so exact to the rounding. t >= 1 is a half turn or more, which
  // reaches any target.
  const int64_t t = (limits.speed * dt) >> 20;
  if (t >= kOneQ30) return target;
  const int64_t t_sq = (t * t) >> 30;
  const int64_t denominator = kOneQ30 + t_sq;
  // The sine rounded down, so that rounding never turns the body faster than align_speed.
  const fx sine = (fx)(((2 * t) << 16) / denominator);
  const fx cosine = (fx)div_round((kOneQ30 - t_sq) << 16, denominator);
  const vec3 v = {d.x, d.y, d.z};
  if (!length_exceeds(v, sine)) return target;
  if (sine == 0) return current;  // align_speed 0: it never turns
  vec3 axis;
  if (!normalize(v, &axis)) return target;
  const vec3 w = scale(axis, sine);
  return mul(quat{w.x, w.y, w.z, cosine}, current);
}

vec3 turn_about(quat body, vec3 pivot, vec3 p) {
  if (body == kIdentity) return p;
  return add(pivot, rotate(body, sub(p, pivot)));
}

}  // namespace mfp::core

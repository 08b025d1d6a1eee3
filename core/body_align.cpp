#include "body_align.h"

#include "math/isqrt.h"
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

// q normalised: a rotation kept as it was may come from a loaded state, which is only within
// 10% of unit length.
quat unit(quat q) {
  quat u = q;
  normalize(q, &u);
  return u;
}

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

namespace {

// How far a is from b: the axis part of a * b^-1 (the shorter way) and the sine of half the
// angle between them, in Q30, from the exact product of their Q16.16 components.
struct Relative {
  int64_t axis[3];  // Q30, of length |a| |b| sin(angle / 2)
  int64_t axis_length;
  int64_t sine;
};

Relative relative(quat a, quat b) {
  int64_t p[4];
  mul_raw(a, conjugate(b), p);
  const int64_t sign = p[3] < 0 ? -1 : 1;
  Relative r;
  int64_t axis_sq = 0;
  for (int i = 0; i < 3; ++i) {
    r.axis[i] = sign * (p[i] >> 2);  // Q32 to Q30: each within 2^30, so squares sum below 2^62
    axis_sq += r.axis[i] * r.axis[i];
  }
  const int64_t w = p[3] >> 2;
  r.axis_length = (int64_t)isqrt_round((uint64_t)axis_sq);
  const int64_t length = (int64_t)isqrt_round((uint64_t)(axis_sq + w * w));
  r.sine = length > 0 ? (r.axis_length << 30) / length : 0;
  return r;
}

}  // namespace

quat turn_body(const BodyAlignLimits &limits, quat current, quat target, fx dt) {
  // t = a / 4 in Q30; a turn of 4 atan(t) has half-angle cosine (1 - t^2) / (1 + t^2) and sine
  // 2t / (1 + t^2): rational, no trigonometry. t >= 1 is a half turn or more, which reaches any
  // target.
  const int64_t t = (limits.speed * dt) >> 20;
  if (t >= kOneQ30) return target;
  const int64_t t_sq = (t * t) >> 30;
  const int64_t denominator = kOneQ30 + t_sq;
  const int64_t sine = ((2 * t) << 30) / denominator;
  const int64_t cosine = ((kOneQ30 - t_sq) << 30) / denominator;
  const Relative d = relative(target, current);
  if (d.sine <= sine) return target;
  if (sine == 0) return unit(current);  // align_speed 0 (or a step too short to turn): it stays
  // The turn is kept in Q30 and rounded once, into the new rotation. That rounding may lengthen
  // the step by up to an ulp or so: measured between the two rotations as stored, a longer step
  // is shortened by its excess and a growing margin (a quarter ulp of Q16.16, doubling) and taken
  // again, so no step ever exceeds the speed.
  int64_t step_sine = sine;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const int64_t turn[4] = {d.axis[0] * step_sine / d.axis_length, d.axis[1] * step_sine / d.axis_length,
                             d.axis[2] * step_sine / d.axis_length, cosine};
    const quat next = mul_wide(turn, current);
    const int64_t taken = relative(next, current).sine;
    if (taken <= sine) return next;
    step_sine -= (taken - sine) + ((int64_t)1 << (12 + attempt));
  }
  return unit(current);
}

vec3 turn_about(quat body, vec3 pivot, vec3 p) {
  if (body == kIdentity) return p;
  return add(pivot, rotate(body, sub(p, pivot)));
}

}  // namespace mfp::core

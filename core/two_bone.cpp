#include "two_bone.h"

#include "math/isqrt.h"
#include "math/wide_normalize.h"

namespace mfp::core {
namespace {

// Closer to the hip-target line than this, the hint's direction is blended
// with the current knee's, so the bend side cannot flip between frames.
constexpr fx kHintBlendDistance = kOne / 100;  // 1 cm

// The side of the hip-target line (unit direction u) the current knee is on.
vec3 knee_side(const TwoBoneInput &in, vec3 u, fx thigh) {
  // A knee on the hip-target line leaves only rounding in its rejection, which may point along u
  // itself (a straight leg along a diagonal): below this it has no side. u's half-ulp error times
  // the thigh, plus the products' own rounding.
  const fx no_side = thigh / 8192 + 8;
  const vec3 knee_off_line = reject(sub(in.knee, in.hip), u);
  vec3 side;
  if (!length_exceeds(knee_off_line, no_side) || !normalize(knee_off_line, &side)) side = any_perpendicular(u);
  return side;
}

// The unit direction, normal to u, in which the knee bends.
vec3 bend_direction(const TwoBoneInput &in, vec3 u, fx thigh) {
  const vec3 toward_hint = reject(sub(in.hint, in.hip), u);
  vec3 v = kZero3;  // always replaced (quiets -Wmaybe-uninitialized)
  if (!length_below(toward_hint, kHintBlendDistance)) {
    normalize(toward_hint, &v);  // at least 1 cm: never zero
  } else {
    // Continuous at kHintBlendDistance; the current knee's side on the line.
    const vec3 side = knee_side(in, u, thigh);
    v = side;
    normalize(add(toward_hint, scale(side, kHintBlendDistance - length(toward_hint))), &v);
  }
  // What rounding left along u is taken out, so the knee stays at the thigh's length: a part
  // dot(v, u) along u moves the knee's distance from the hip by about along * off * dot / thigh.
  // A v that came out nearly along u (knee and hint both within rounding of a long hip-target
  // line: fuzz_two_bone's 41 m thigh, off by 9 mm) leaves a short rejection whose direction is
  // known to a few ulps only, so a second rejection settles it; below 4 ulps it is rounding. A v
  // within rounding of u itself (the blend above cancelling: a hint half a centimetre from the
  // line on the side away from the knee) leaves a rejection of an ulp or two along u again, which
  // no number of passes turns aside, so that has no direction: any normal to u will do.
  for (int pass = 0; pass < 2 && abs(dot(v, u)) > 4; ++pass) {
    const vec3 off_line = reject(v, u);
    vec3 w;
    v = length_exceeds(off_line, 4) && normalize(off_line, &w) ? w : any_perpendicular(u);
  }
  return v;
}

// The reach actually used: d, softened near full extension, within what the bones can span.
// In the soft zone also how far it falls short of full extension, in Q32.32: the knee's offset
// grows as the root of that shortfall, so Q16.16 would quantise the bend (a 1-ulp shortfall is a
// 2.6 mm offset on a 0.9 m leg).
struct Reach {
  fx reach;
  int64_t shortfall_q32;  // thigh + calf - reach, times 2^32; -1 outside the soft zone
};

Reach solve_reach(fx d, fx thigh, fx calf, fx soften) {
  const fx full = add_sat(thigh, calf);
  fx reach = d;
  int64_t shortfall = -1;
  const fx s = mul(mul(soften, kSoftZone), full);
  if (s > 0 && d > full - s) {
    // L - s^2 / (s + x), x = d - (L - s): C1 at x = 0, approaches L. s is at most a tenth of
    // two bones within the input limits (33 m, 2^21 raw), so s^2 * 2^16 stays below 2^59.
    const int64_t x = (int64_t)d - (full - s);
    reach = (fx)(full - div_round((int64_t)s * s, s + x));
    shortfall = div_round(((int64_t)s * s) << 16, s + x);
  }
  const fx clamped = clamp(reach, abs(thigh - calf), full);
  return Reach{clamped, clamped == reach ? shortfall : -1};
}

// sqrt(v) * 2^*extra, correctly rounded, with as many extra bits as keep the square below 2^62
// (the root then below 2^31).
uint64_t sqrt_with_extra_bits(uint64_t v, int *extra) {
  const int bits = v == 0 ? 0 : 64 - count_leading_zeros(v);
  *extra = bits >= 62 ? 0 : (62 - bits) / 2;
  return isqrt_round(v << (2 * *extra));
}

// How far the knee sits off the hip-target line: the height over the reach side of the triangle
// (thigh, calf, reach), by Heron's formula as h = sqrt((c - t + r)(c + t - r)) *
// sqrt((t + r - c)(t + r + c)) / 2r. Every factor is an exact sum, so a thin triangle (a short
// calf on a long thigh, a target next to the hip) keeps its precision, where
// sqrt(t^2 - along^2) would cancel it away; the roots carry extra bits for the same reason.
// reach is within |t - c|..t + c, so no factor is negative. In the soft zone the factor
// c + t - r is the Q32.32 shortfall: the product is then Q48.48 (below 2^62 within the input
// limits), its root Q24.24, 8 bits more to drop.
fx knee_offset(fx thigh, fx calf, const Reach &reach) {
  if (reach.reach == 0) return thigh;  // thigh == calf, folded onto the hip: any side, at full height
  const int64_t t = thigh, c = calf, r = reach.reach;
  int extra_thin, extra_wide;
  uint64_t thin;
  if (reach.shortfall_q32 >= 0) {
    thin = sqrt_with_extra_bits((uint64_t)(c - t + r) * (uint64_t)reach.shortfall_q32, &extra_thin);
    extra_thin += 8;
  } else {
    thin = sqrt_with_extra_bits((uint64_t)((c - t + r) * (c + t - r)), &extra_thin);
  }
  const uint64_t wide = sqrt_with_extra_bits((uint64_t)((t + r - c) * (t + r + c)), &extra_wide);
  const int64_t scaled = div_round((int64_t)(thin * wide), 2 * r);  // h * 2^(extra_thin + extra_wide)
  const int extra = extra_thin + extra_wide;
  // scaled < 2^62 (each root below 2^31 once it carries extra bits), so past 62 extra bits (a
  // soft-zone shortfall of an ulp's fraction on bones of a few ulps) h rounds to 0.
  if (extra > 62) return 0;
  return (fx)(extra == 0 ? scaled : (scaled + ((int64_t)1 << (extra - 1))) >> extra);
}

// The rotation taking a bone's old frame onto its new one, each frame the unit bone direction,
// the unit bend normal (normal to the bone) and their cross product.
quat bone_delta(vec3 old_bone, vec3 old_bend, vec3 new_bone, vec3 new_bend) {
  return rotation_between(Frame{old_bone, old_bend, cross(old_bone, old_bend)},
                          Frame{new_bone, new_bend, cross(new_bone, new_bend)});
}

}  // namespace

bool solve_two_bone(const TwoBoneInput &in, TwoBoneOutput *out) {
  // Each bone's length and old direction, and the target's distance and direction, in one go.
  fx thigh, calf;
  vec3 t_old = {0, kOne, 0}, c_old = {0, kOne, 0};
  distance_and_direction(in.hip, in.knee, &thigh, &t_old);
  distance_and_direction(in.knee, in.ankle, &calf, &c_old);
  if (thigh == 0 || calf == 0) return false;

  const vec3 to_target = sub(in.target, in.hip);
  vec3 u = {0, kOne, 0};  // always replaced: a thigh of non-zero length has knee != hip
  fx target_distance;
  if (!length_and_direction(to_target, &target_distance, &u) && !normalize(sub(in.ankle, in.hip), &u))
    normalize(sub(in.knee, in.hip), &u);
  const Reach solved_reach = solve_reach(target_distance, thigh, calf, in.soften);
  const fx reach = solved_reach.reach;

  // Law of cosines: the knee projects onto the hip-target line at
  // a = (thigh^2 - calf^2 + reach^2) / (2 reach), and sits h off it.
  const int64_t thigh_sq = (int64_t)thigh * thigh, calf_sq = (int64_t)calf * calf;
  fx along = 0;
  if (reach > 0) along = (fx)div_round(thigh_sq - calf_sq + (int64_t)reach * reach, 2 * (int64_t)reach);
  along = clamp(along, -thigh, thigh);
  const fx off = knee_offset(thigh, calf, solved_reach);

  const vec3 v = bend_direction(in, u, thigh);
  out->knee = add(add(in.hip, scale(u, along)), scale(v, off));
  out->ankle = add(in.hip, scale(u, reach));
  out->reached = !distance_exceeds(out->ankle, in.target, kReachTolerance);

  // Hinge-preserving deltas: (old bone, old bend normal) -> (new, new).
  vec3 bend_new;
  if (!normalize(cross_raw(v, u), &bend_new)) bend_new = any_perpendicular(u);
  const vec3 thigh_old = sub(in.knee, in.hip), calf_old = sub(in.ankle, in.knee);
  vec3 t_new, c_new, bend_old;
  if (!normalize(cross_raw(thigh_old, calf_old), &bend_old) &&  // straight: no old plane, so the new
      !normalize(reject(bend_new, t_old), &bend_old))           // one, made normal to the old bones
    bend_old = any_perpendicular(t_old);
  if (!normalize(sub(out->knee, in.hip), &t_new)) t_new = u;
  if (!normalize(sub(out->ankle, out->knee), &c_new)) c_new = u;
  out->upper_rotation = bone_delta(t_old, bend_old, t_new, bend_new);
  out->lower_rotation = bone_delta(c_old, bend_old, c_new, bend_new);
  return true;
}

}  // namespace mfp::core

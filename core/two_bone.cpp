#include "two_bone.h"

#include "math/isqrt.h"
#include "math/wide_normalize.h"

namespace mfp::core {
namespace {

// Closer to the hip-target line than this, the hint's direction is blended
// with the current knee's, so the bend side cannot flip between frames.
constexpr fx kHintBlendDistance = kOne / 100;  // 1 cm

// The side of the hip-target line (unit direction u) the current knee is on.
MFP_COLD vec3 knee_side(const TwoBoneInput &in, vec3 u, fx thigh) {
  // A knee on the hip-target line leaves only rounding in its rejection, which may point along u
  // itself (a straight leg along a diagonal): below this it has no side. u's half-ulp error times
  // the thigh, plus the products' own rounding.
  const fx no_side = thigh / 8192 + 8;
  const vec3 knee_off_line = reject(sub(in.knee, in.hip), u);
  vec3 side;
  if (!length_exceeds(knee_off_line, no_side) || !normalize(knee_off_line, &side)) side = any_perpendicular(u);
  return side;
}

// v, which rounding left more than 4 ulps along u, made normal to u (see bend_direction). Out
// of line, as knee_side and straight_bend are: with the rare cases apart, a solve is 2% faster.
MFP_COLD vec3 settled_normal(vec3 v, vec3 u) {
  for (int pass = 0; pass < 2 && abs(dot(v, u)) > 4; ++pass) {
    const vec3 off_line = reject(v, u);
    vec3 w;
    v = length_exceeds(off_line, 4) && normalize(off_line, &w) ? w : any_perpendicular(u);
  }
  return v;
}

// The unit direction, normal to u, in which the knee bends.
vec3 bend_direction(const TwoBoneInput &in, vec3 u, fx thigh) {
  // The hint's offset from the hip-target line, unrounded (Q32.32: the hint within 2^23 raw of
  // the hip keeps every term below 2^58), so its direction is normal to u to well within an ulp.
  const vec3 to_hint = sub(in.hint, in.hip);
  const int64_t hint_along = dot_raw(to_hint, u);
  const wide3 off_line = {(int64_t)to_hint.x * kOne - round_q32_wide(hint_along * u.x),
                          (int64_t)to_hint.y * kOne - round_q32_wide(hint_along * u.y),
                          (int64_t)to_hint.z * kOne - round_q32_wide(hint_along * u.z)};
  const vec3 toward_hint = {round_q32(off_line.x), round_q32(off_line.y), round_q32(off_line.z)};
  vec3 v = kZero3;  // always replaced (quiets -Wmaybe-uninitialized)
  if (!length_below(toward_hint, kHintBlendDistance)) {
    normalize(off_line, &v);  // at least 1 cm: never zero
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
  if (abs(dot(v, u)) > 4) v = settled_normal(v, u);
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

// v > 0 times 2^*shift so that it lies in [2^30, 2^31): its top 31 bits (truncated when shifted
// down, exact when shifted up).
uint64_t top_31_bits(uint64_t v, int *shift) {
  *shift = 31 - (64 - count_leading_zeros(v));
  return *shift >= 0 ? v << *shift : v >> -*shift;
}

// How far the knee sits off the hip-target line: the height over the reach side of the triangle
// (thigh, calf, reach), by Heron's formula as h = sqrt((c - t + r)(c + t - r)(t + r - c)(t + r + c))
// / 2r. Every factor is an exact sum, so a thin triangle (a short calf on a long thigh, a target
// next to the hip) keeps its precision, where sqrt(t^2 - along^2) would cancel it away. The two
// exact products (each below 2^64) keep their top 31 bits, scaled by powers of two whose sum is
// even, so one root of their product (below 2^62) carries every bit h needs. reach is within
// |t - c|..t + c, so no factor is negative. In the soft zone the factor c + t - r is the Q32.32
// shortfall: the product is then Q48.48, its root Q24.24, 8 bits more to drop.
fx knee_offset(fx thigh, fx calf, const Reach &reach) {
  if (reach.reach == 0) return thigh;  // thigh == calf, folded onto the hip: any side, at full height
  const int64_t t = thigh, c = calf, r = reach.reach;
  const bool soft = reach.shortfall_q32 >= 0;
  const uint64_t thin = soft ? (uint64_t)(c - t + r) * (uint64_t)reach.shortfall_q32 : (uint64_t)((c - t + r) * (c + t - r));
  const uint64_t wide = (uint64_t)((t + r - c) * (t + r + c));
  if (thin == 0 || wide == 0) return 0;
  int thin_shift, wide_shift;
  const uint64_t thin_top = top_31_bits(thin, &thin_shift);
  uint64_t wide_top = top_31_bits(wide, &wide_shift);
  if ((thin_shift + wide_shift) & 1) wide_top >>= 1, --wide_shift;  // an even shift, for the root
  // h = root / 2^down / 2r, root = sqrt(thin_top wide_top) < 2^31.
  const int64_t root = (int64_t)isqrt_round(thin_top * wide_top);
  const int down = (thin_shift + wide_shift) / 2 + (soft ? 8 : 0);
  if (down < 0) return (fx)div_round(root << -down, 2 * r);  // -down <= 27: root << -down below 2^58
  if (down > 62 - 26) return 0;                              // 2r 2^down > 2^62 > 2 root
  return (fx)div_round(root, (2 * r) << down);
}

// A straight leg has no old bend plane: the new one, made normal to the old thigh.
MFP_COLD vec3 straight_bend(vec3 thigh_old, vec3 bend_new) {
  vec3 t_old = {0, kOne, 0}, bend = kZero3;
  normalize(thigh_old, &t_old);  // a thigh of non-zero length
  if (!normalize(reject(bend_new, t_old), &bend)) bend = any_perpendicular(t_old);
  return bend;
}

// The bits the old thigh's frame carries below Q16.16: up to 8, so that a short thigh keeps its
// precision, as many as keep its axes (as long as the thigh) below 2^29.
int frame_bits(fx length) {
  const int bits = 64 - count_leading_zeros((uint64_t)length);  // length in [2^(bits-1), 2^bits)
  return bits >= 29 ? 0 : bits >= 21 ? 29 - bits : 8;
}

// v * 2^extra, rounded half away from zero when extra < 0.
int64_t shift_rounded(int64_t v, int extra) {
  if (extra >= 0) return v * ((int64_t)1 << extra);
  return shift_round_half_away(v, -extra);
}

// The shift that brings a value in [m, 8 m] (m > 0) to at most 2^30 and, for m's own top bit,
// at least 2^26: the scale of each unnormalised quaternion below, known from the norm it was
// built from, without looking at its components.
int shift_to_30_bits(int64_t m) { return 27 - (64 - count_leading_zeros((uint64_t)m)); }

// A turn about the new bend normal n by the angle whose cosine and sine are (c, s) / norm, as an
// unnormalised half-angle quaternion (w, s n): (norm + c, s) while the cosine is not negative,
// else the same rotation as (s, norm - c), so that a norm off by rounding (the bones' lengths)
// never meets a sum that cancels. Either way the larger component is within [norm, 2 norm]
// (to rounding), and is scaled to 2^26..2^30.
struct Turn {
  int64_t w, s;
};
Turn half_angle_turn(int64_t norm, int64_t c, int64_t s) {
  const int shift = shift_to_30_bits(norm);
  const int64_t w = c >= 0 ? norm + c : s, t = c >= 0 ? s : norm - c;
  if (w == 0 && t == 0) return Turn{0, 1};  // a half turn: (0, n)
  return Turn{shift_rounded(w, shift), shift_rounded(t, shift)};
}

// The base rotation G, taking the old thigh (direction t, bend normal b) onto the hip-target
// direction u and the new bend normal n (so t x b onto u x n = v), unnormalised, its largest
// component in [2^26, 2^29); and (0, n) * G, below 2^30 per component. Every delta is a turn
// about n after G: both are worked out once.
struct Base {
  int64_t g[4];   // (x, y, z, w)
  int64_t ng[4];  // (0, n) * G
};
Base base_rotation(vec3 thigh_old, vec3 bend_old, fx thigh, vec3 u, vec3 n, vec3 v) {
  const int extra = frame_bits(thigh);
  // The old frame with every axis the thigh's length, in Q(16 + extra); the new one unit.
  const vec3 t = {(fx)shift_rounded(thigh_old.x, extra), (fx)shift_rounded(thigh_old.y, extra),
                  (fx)shift_rounded(thigh_old.z, extra)};
  const wide3 side = cross_raw(t, bend_old);  // Q(32 + extra)
  const Frame from = {t,
                      {(fx)shift_rounded((int64_t)bend_old.x * thigh, extra - 16),
                       (fx)shift_rounded((int64_t)bend_old.y * thigh, extra - 16),
                       (fx)shift_rounded((int64_t)bend_old.z * thigh, extra - 16)},
                      {(fx)round_q32_wide(side.x), (fx)round_q32_wide(side.y), (fx)round_q32_wide(side.z)}};
  int64_t raw[4];
  rotation_between_raw(from, Frame{u, n, v}, (int64_t)thigh << (16 + extra), raw);
  Base base;
  // Shepperd's candidate's largest component is within one..4 one.
  const int shift = shift_to_30_bits((int64_t)thigh << (16 + extra));
  MFP_UNROLL(4) for (int i = 0; i < 4; ++i) base.g[i] = shift_rounded(raw[i], shift);
  const int64_t gx = base.g[0], gy = base.g[1], gz = base.g[2], gw = base.g[3];
  // (0, n) * (g, gw) = (gw n + n x g, -n . g), Q16 times 2^30, back to 2^30.
  base.ng[0] = round_q32_wide(gw * n.x + (n.y * gz - n.z * gy));
  base.ng[1] = round_q32_wide(gw * n.y + (n.z * gx - n.x * gz));
  base.ng[2] = round_q32_wide(gw * n.z + (n.x * gy - n.y * gx));
  base.ng[3] = round_q32_wide(-(n.x * gx + n.y * gy + n.z * gz));
  return base;
}

// turn * G = w G + s (0, n) G, normalised. Its components are below 2^59 (w and s below 2^28,
// G's below 2^29 and (0, n) G's below 2^30), and its largest at least 2^51 (half its length, the
// product of the two lengths, each at least 2^26): shifted down by 30, every component is within
// what normalisation takes unscaled, the largest with at least 21 bits. Inline (both calls): 4%
// of a solve.
MFP_ALWAYS_INLINE quat turned(const Base &base, Turn turn) {
  int64_t q[4];
  MFP_UNROLL(4) for (int i = 0; i < 4; ++i) q[i] = shift_rounded(turn.w * base.g[i] + turn.s * base.ng[i], -30);
  int32_t r[4];
  if (!normalize_components<4>(q, r)) return kIdentity;
  return quat{r[0], r[1], r[2], r[3]};
}

}  // namespace

bool solve_two_bone(const TwoBoneInput &in, TwoBoneOutput *out) {
  const vec3 thigh_old = sub(in.knee, in.hip), calf_old = sub(in.ankle, in.knee);
  // Joints within the input limits (128 m apart per axis, 2^23 raw) keep the sums of squares
  // below 2^48: their correctly rounded roots, without length()'s scaling for larger ones.
  const fx thigh = (fx)isqrt_round((uint64_t)dot_raw(thigh_old, thigh_old));
  const fx calf = (fx)isqrt_round((uint64_t)dot_raw(calf_old, calf_old));
  if (thigh == 0 || calf == 0) return false;

  const vec3 to_target = sub(in.target, in.hip);
  vec3 u = {0, kOne, 0};  // always replaced: a thigh of non-zero length has knee != hip
  fx target_distance;
  if (!length_and_direction(to_target, &target_distance, &u) && !normalize(sub(in.ankle, in.hip), &u))
    normalize(thigh_old, &u);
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
  out->knee = {round_q32((int64_t)u.x * along + (int64_t)v.x * off) + in.hip.x,
               round_q32((int64_t)u.y * along + (int64_t)v.y * off) + in.hip.y,
               round_q32((int64_t)u.z * along + (int64_t)v.z * off) + in.hip.z};
  out->ankle = add(in.hip, scale(u, reach));
  out->reached = !distance_exceeds(out->ankle, in.target, kReachTolerance);

  // Hinge-preserving deltas: each maps its bone's old direction and the old bend normal b onto the
  // new direction and the new bend normal n = v x u (unit to rounding: v and u are unit and
  // normal to each other). Both are turns about n after one base rotation G, which takes the old
  // thigh onto u and b onto n:
  // - the thigh turns from u to (a u + h v) / thigh: cosine a / thigh, sine -h / thigh;
  // - the calf turns from u to ((r - a) u - h v) / calf, less the old knee bend (the calf's old
  //   direction is the thigh's turned about b by it): cosine T.C / (thigh calf), sine
  //   |T x C| / (thigh calf).
  const vec3 n = cross(v, u);
  const wide3 bend_old_raw = cross_raw(thigh_old, calf_old);
  vec3 bend_old;
  if (!normalize(bend_old_raw, &bend_old)) bend_old = straight_bend(thigh_old, n);
  const Base base = base_rotation(thigh_old, bend_old, thigh, u, n, v);
  out->upper_rotation = turned(base, half_angle_turn(thigh, along, -off));

  // The old knee bend (cosine, sine) times thigh calf, and that product, shifted to 30 bits.
  const int64_t tc = (int64_t)thigh * calf;  // Q32.32, below 2^49
  const int down = tc >> 30 ? 64 - count_leading_zeros((uint64_t)tc) - 30 : 0;
  const int64_t bend_cos = shift_rounded(dot_raw(thigh_old, calf_old), -down);
  const int64_t cross_down[3] = {shift_rounded(bend_old_raw.x, -down), shift_rounded(bend_old_raw.y, -down),
                                 shift_rounded(bend_old_raw.z, -down)};
  const int64_t bend_sin =
      round_q32_wide(cross_down[0] * bend_old.x + cross_down[1] * bend_old.y + cross_down[2] * bend_old.z);
  const int64_t rest = (int64_t)reach - along;  // the calf's new cosine times calf; its sine is h
  const int64_t norm = (int64_t)calf * shift_rounded(tc, -down);
  out->lower_rotation = turned(base, half_angle_turn(norm, rest * bend_cos + off * bend_sin,
                                                     off * bend_cos - rest * bend_sin));
  return true;
}

}  // namespace mfp::core

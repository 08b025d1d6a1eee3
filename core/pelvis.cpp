#include "pelvis.h"

#include "math/isqrt.h"
#include "math/wide_normalize.h"

namespace mfp::core {
namespace {

struct LegAlong {
  fx along;         // a = d . D, d = H - target
  int64_t perp_sq;  // |d - a D|^2, Q32.32
};

LegAlong measure(const PelvisLeg &leg, vec3 direction) {
  const vec3 d = sub(leg.hip, leg.target);
  const fx a = dot(d, direction);
  const vec3 perp = sub(d, scale(direction, a));
  return LegAlong{a, dot_raw(perp, perp)};
}

// The s that makes |d - s D| = length on the hip's side (a - sqrt(L^2 - p^2)),
// or a when even s = a leaves the leg longer than length.
fx offset_to_length(const LegAlong &m, fx length) {
  const int64_t length_sq = (int64_t)length * length;
  if (m.perp_sq >= length_sq) return m.along;
  return sub_sat(m.along, (fx)isqrt_round((uint64_t)(length_sq - m.perp_sq)));
}

}  // namespace

vec3 pelvis_target(const PelvisSettings &settings, const PelvisLeg *legs, int count) {
  const int64_t min_sq = (int64_t)settings.min_leg_length * settings.min_leg_length;

  // Raise instead when a leg is already shorter than the minimum.
  bool raise = false;
  fx raise_by = 0;  // most negative s
  vec3 raise_up = kZero3;
  for (int i = 0; i < count; ++i) {
    const vec3 d = sub(legs[i].hip, legs[i].target);
    if (dot_raw(d, d) >= min_sq) continue;
    const fx s = offset_to_length(measure(legs[i], legs[i].up), settings.min_leg_length);
    if (!raise || s < raise_by) raise_by = s, raise_up = legs[i].up;
    raise = true;
  }
  if (raise) return scale(raise_up, -raise_by);

  // Lower for the leg that needs it most, along its own up.
  int lowest = -1;
  fx lower_by = 0;
  for (int i = 0; i < count; ++i) {
    const fx s = offset_to_length(measure(legs[i], legs[i].up), settings.max_leg_length);
    if (s > lower_by) lower_by = s, lowest = i;
  }
  if (lowest < 0) return kZero3;
  const vec3 direction = legs[lowest].up;

  // No other leg may end up shorter than the minimum.
  for (int j = 0; j < count; ++j) {
    if (j == lowest) continue;
    const LegAlong m = measure(legs[j], direction);
    if (m.perp_sq >= min_sq) continue;  // lowering never brings it under
    const fx cap = offset_to_length(m, settings.min_leg_length);
    if (cap < lower_by) lower_by = max(cap, 0);
  }
  return scale(direction, -lower_by);
}

vec3 pelvis_approach(const PelvisSettings &settings, vec3 current, vec3 target, fx dt) {
  const vec3 diff = sub(target, current);
  const fx remaining = length(diff);
  if (remaining == 0) return target;
  fx step = mul_sat(settings.adjust_speed, dt);
  if (settings.damp) {
    const fx ease = dt >= settings.damp_time ? kOne : fraction(dt, settings.damp_time);
    step = min(step, max(mul(remaining, ease), 1));
  }
  if (step >= remaining) return target;
  // current + diff * step / remaining, in 64 bits.
  return add(current, vec3{(fx)div_round((int64_t)diff.x * step, remaining),
                           (fx)div_round((int64_t)diff.y * step, remaining),
                           (fx)div_round((int64_t)diff.z * step, remaining)});
}

vec3 cap_offset(vec3 offset, fx max_offset) {
  if (max_offset == 0 || !length_exceeds(offset, max_offset)) return offset;
  const fx length_now = length(offset);
  // Truncated toward zero, so the shortened offset is never longer than the cap.
  return vec3{(fx)((int64_t)offset.x * max_offset / length_now), (fx)((int64_t)offset.y * max_offset / length_now),
              (fx)((int64_t)offset.z * max_offset / length_now)};
}

}  // namespace mfp::core

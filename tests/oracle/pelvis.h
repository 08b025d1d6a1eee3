// docs/DESIGN.md, "Pelvis": the pelvis offset's closed form, its approach over time and its cap
// (core/pelvis.cpp; mfp.h's mfp_pelvis_def documents the rules).
#pragma once

#include <algorithm>

#include "config.h"

namespace oracle {

/// One foot the pelvis considers.
template <class T>
struct PelvisLeg {
  Vec3<T> hip;     ///< H, FK
  Vec3<T> target;  ///< the placed ankle
  Vec3<T> up;      ///< the limb's own U
};

/// d = H - target split along a unit direction D: a = d . D, and |d - a D|^2.
template <class T>
struct LegAlong {
  T along;    ///< a
  T perp_sq;  ///< |d - a D|^2
};

/// The split of a leg along direction.
template <class T>
LegAlong<T> measure(const PelvisLeg<T> &leg, const Vec3<T> &direction) {
  const Vec3<T> d = leg.hip - leg.target;
  const T a = glm::dot(d, direction);
  const Vec3<T> perp = d - direction * a;
  return LegAlong<T>{a, glm::dot(perp, perp)};
}

/// The s with |d - s D| = length on the hip's side, a - sqrt(length^2 - p^2);
/// a when even s = a leaves the leg longer than length.
template <class T>
T offset_to_length(const LegAlong<T> &m, T length) {
  const T length_sq = length * length;
  if (m.perp_sq >= length_sq) return m.along;
  return m.along - std::sqrt(length_sq - m.perp_sq);
}

/// The pelvis target: raise when a leg is shorter than min (the shortest
/// wins); else lower for the leg that needs it most, along its own up,
/// capped so no other leg gets shorter than min. Zero with no legs.
template <class T>
Vec3<T> pelvis_target(const PelvisConfig<T> &p, const PelvisLeg<T> *legs, int count) {
  const T min_sq = p.min_leg_length * p.min_leg_length;
  bool raise = false;
  T raise_by = 0;
  Vec3<T> raise_up(0);
  for (int i = 0; i < count; ++i) {
    const Vec3<T> d = legs[i].hip - legs[i].target;
    if (glm::dot(d, d) >= min_sq) continue;
    const T s = offset_to_length(measure(legs[i], legs[i].up), p.min_leg_length);
    if (!raise || s < raise_by) raise_by = s, raise_up = legs[i].up;
    raise = true;
  }
  if (raise) return raise_up * -raise_by;

  int lowest = -1;
  T lower_by = 0;
  for (int i = 0; i < count; ++i) {
    const T s = offset_to_length(measure(legs[i], legs[i].up), p.max_leg_length);
    if (s > lower_by) lower_by = s, lowest = i;
  }
  if (lowest < 0) return Vec3<T>(0);
  const Vec3<T> direction = legs[lowest].up;
  for (int j = 0; j < count; ++j) {
    if (j == lowest) continue;
    const LegAlong<T> m = measure(legs[j], direction);
    if (m.perp_sq >= min_sq) continue;  // lowering never brings it under
    const T cap = offset_to_length(m, p.min_leg_length);
    if (cap < lower_by) lower_by = std::max(cap, T(0));
  }
  return direction * -lower_by;
}

/// v shortened to at most max_offset along itself (max_offset 0: no cap).
template <class T>
Vec3<T> cap_offset(const PelvisConfig<T> &p, const Vec3<T> &v) {
  const T length = glm::length(v);
  if (p.max_offset <= T(0) || length <= p.max_offset) return v;
  return v * (p.max_offset / length);
}

/// current moved toward target by at most adjust_speed * dt; with damp, by at
/// most remaining * dt / damp_time as well (damp_time 0: no ease). Like the
/// library, the damped step never drops below 2^-16 m, so the offset lands on
/// its target in finite time (and a leg solve skipped at zero offset is
/// skipped in both).
template <class T>
Vec3<T> pelvis_approach(const PelvisConfig<T> &p, const Vec3<T> &current, const Vec3<T> &target, T dt) {
  const Vec3<T> diff = target - current;
  const T remaining = glm::length(diff);
  if (remaining == T(0)) return target;
  T step = p.adjust_speed * dt;
  if (p.damp) {
    const T ease = dt >= p.damp_time ? T(1) : dt / p.damp_time;
    step = std::min(step, std::max(remaining * ease, T(1) / T(65536)));
  }
  if (step >= remaining) return target;
  return current + diff * (step / remaining);
}

}  // namespace oracle

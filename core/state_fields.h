// The saved state's fields in the order capi/STATE_FORMAT.md lists them: the one list that the
// writer, the reader and the byte counts all walk, so they cannot disagree. Each visit_* calls
// io.field(...) once per field, with that field of the object it is given. Each is forced inline
// into its pass, so that a pass compiles to straight loads and stores, its reader's or writer's
// position in a register (out of line, a save took 3.5 times as long).
#pragma once

#include <stddef.h>

#include "character.h"
#include "platform.h"

namespace mfp::core {

template <class IO, class T>
MFP_ALWAYS_INLINE constexpr void visit_target(IO &io, T &t) {
  io.field(t.position);
  io.field(t.rotation);
  io.field(t.toe_point);
}

template <class IO, class T>
MFP_ALWAYS_INLINE constexpr void visit_limb_settings(IO &io, T &s) {
  io.field(s.plant_foot);
  io.field(s.disable_plant_distance);
  io.field(s.disable_plant_angle);
  io.field(s.forward);
  io.field(s.up);
  io.field(s.ik_hint_offset);
  io.field(s.foot_offset_distance);
  io.field(s.foot_length);
  io.field(s.foot_half_width);
  io.field(s.foot_height);
  io.field(s.foot_rotation_limit);
  io.field(s.transition_time);
  io.field(s.extra_ray_distance);
  io.field(s.auto_extra_ray_distance);
  io.field(s.foot_ground_threshold);
  io.field(s.extra_ray_distance_min);
  io.field(s.extra_ray_distance_max);
  io.field(s.debug_rays);
  io.field(s.solve_leg);
  io.field(s.leg_soften);
  io.field(s.foot_radius);
  io.field(s.height_smoothing_time);
  io.field(s.rotation_smoothing_time);
  io.field(s.sole_on_slope);
  io.field(s.disable_plant_speed);
  io.field(s.transition_curve);
}

template <class IO, class T>
MFP_ALWAYS_INLINE constexpr void visit_limb_state(IO &io, T &st) {
  io.field(st.active);
  io.field(st.ik_weight);
  io.field(st.plant_blend_weight);
  io.field(st.plant_blend_target);
  io.field(st.plant_blend_speed);
  io.field(st.has_target);
  visit_target(io, st.target);
  io.field(st.contact_point);
  io.field(st.contact_normal);
  io.field(st.plant.planted);
  io.field(st.plant.awaiting_liftoff);
  io.field(st.plant.plantedness);
  io.field(st.plant.point);
  io.field(st.plant.forward);
  visit_target(io, st.plant.held);
  io.field(st.plant.carry_remainder);
  io.field(st.has_last_fk_foot);
  io.field(st.last_fk_foot);
}

template <class IO, class T>
MFP_ALWAYS_INLINE constexpr void visit_pelvis_settings(IO &io, T &p) {
  io.field(p.adjust_vertically);
  io.field(p.damp);
  io.field(p.max_leg_length);
  io.field(p.min_leg_length);
  io.field(p.adjust_speed);
  io.field(p.max_offset);
  io.field(p.damp_time);
  io.field(p.align_body);
  io.field(p.align_speed);
  io.field(p.align_limit);
}

// What comes before the limb mask, of a Character or a CharacterImage.
template <class IO, class T>
MFP_ALWAYS_INLINE constexpr void visit_character_values(IO &io, T &ch) {
  io.field(ch.layer_mask);
  visit_pelvis_settings(io, ch.pelvis);
  io.field(ch.pelvis_offset);
  io.field(ch.body_rotation);
}

// Counts the bytes the format gives each field.
struct FieldBytes {
  size_t bytes = 0;
  constexpr void field(const bool &) { bytes += 1; }
  constexpr void field(const int32_t &) { bytes += 4; }
  constexpr void field(const uint32_t &) { bytes += 4; }
  constexpr void field(const vec3 &) { bytes += 12; }
  constexpr void field(const quat &) { bytes += 16; }
};

// The character's part of the payload: its values and the limb mask (a u8).
constexpr size_t kCharacterStateBytes = [] {
  FieldBytes count;
  const CharacterImage image = {};
  visit_character_values(count, image);
  return count.bytes + 1;
}();

// One limb's part: its settings, then its run-time values.
constexpr size_t kLimbSettingsBytes = [] {
  FieldBytes count;
  const LimbSettings settings = {};
  visit_limb_settings(count, settings);
  return count.bytes;
}();
constexpr size_t kLimbBytes = [] {
  FieldBytes count;
  const LimbState state = {};
  visit_limb_state(count, state);
  return kLimbSettingsBytes + count.bytes;
}();

}  // namespace mfp::core

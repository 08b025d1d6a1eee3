#include "state_codec.h"

// Header-only xxHash: nothing to link, the same code on every target.
#define XXH_INLINE_ALL
#include <xxhash.h>

#include "byte_io.h"
#include "input_limits.h"
#include "settings_check.h"

namespace mfp::core {
namespace {

// One field list serves both directions: Save writes each field, Load reads
// it back into place.
struct Save {
  ByteWriter &w;
  void field(fx &v) { w.i32(v); }
  void field(uint32_t &v) { w.u32(v); }
  void field(bool &v) { w.flag(v); }
  void field(vec3 &v) { w.vec(v); }
  void field(quat &q) { w.rot(q); }
  void presence(bool present[kLimbCount]) {
    uint8_t mask = 0;
    for (int id = 0; id < kLimbCount; ++id) mask |= (uint8_t)(present[id] ? 1u << id : 0);
    w.u8(mask);
  }
};

struct Load {
  ByteReader &r;
  void field(fx &v) { v = r.i32(); }
  void field(uint32_t &v) { v = r.u32(); }
  void field(bool &v) { v = r.flag(); }
  void field(vec3 &v) { v = r.vec(); }
  void field(quat &q) { q = r.rot(); }
  void presence(bool present[kLimbCount]) {
    uint8_t mask = r.u8();
    if (mask == 0 || mask >= (1u << kLimbCount)) r.fail();
    for (int id = 0; id < kLimbCount; ++id) present[id] = (mask >> id) & 1;
  }
};

template <class IO>
void visit(IO &io, FootTarget &t) {
  io.field(t.position);
  io.field(t.rotation);
  io.field(t.toe_point);
}

template <class IO>
void visit(IO &io, LimbSettings &s) {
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

template <class IO>
void visit(IO &io, LimbState &st) {
  io.field(st.active);
  io.field(st.ik_weight);
  io.field(st.plant_blend_weight);
  io.field(st.plant_blend_target);
  io.field(st.plant_blend_speed);
  io.field(st.has_target);
  visit(io, st.target);
  io.field(st.contact_point);
  io.field(st.contact_normal);
  io.field(st.plant.planted);
  io.field(st.plant.awaiting_liftoff);
  io.field(st.plant.plantedness);
  io.field(st.plant.point);
  io.field(st.plant.forward);
  visit(io, st.plant.held);
  io.field(st.plant.carry_remainder);
  io.field(st.has_last_fk_foot);
  io.field(st.last_fk_foot);
}

template <class IO>
void visit(IO &io, PelvisSettings &p) {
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

template <class IO>
void visit(IO &io, CharacterImage &ch) {
  io.field(ch.layer_mask);
  visit(io, ch.pelvis);
  io.field(ch.pelvis_offset);
  io.field(ch.body_rotation);
  io.presence(ch.present);
  for (int id = 0; id < kLimbCount; ++id) {
    if (!ch.present[id]) continue;
    visit(io, ch.limbs[id].config.settings);
    visit(io, ch.limbs[id].state);
  }
}

bool is_unit_weight(fx w) { return w >= 0 && w <= kOne; }

// carry_plant leaves each component in -2^15..2^15.
bool is_remainder(vec3 r) {
  const fx limit = kOne / 2;
  return in_range(r.x, -limit, limit) && in_range(r.y, -limit, limit) && in_range(r.z, -limit, limit);
}

bool is_target(const FootTarget &t) {
  return is_position(t.position) && is_rotation(t.rotation) && is_position(t.toe_point);
}

bool is_valid(const LimbState &st) {
  const PlantState &p = st.plant;
  return is_unit_weight(st.ik_weight) && is_unit_weight(st.plant_blend_weight) &&
         is_unit_weight(st.plant_blend_target) && st.plant_blend_speed >= 0 && is_target(st.target) &&
         is_position(st.contact_point) && is_position(st.contact_normal) && is_unit_weight(p.plantedness) &&
         is_position(p.point) && is_position(p.forward) && (!p.planted || p.forward != kZero3) &&
         is_target(p.held) && is_remainder(p.carry_remainder) && is_position(st.last_fk_foot);
}

void write_header(ByteWriter &w, size_t payload) {
  w.u32(kStateMagic);
  w.u16(kStateVersion);
  w.u16(0);
  w.u32((uint32_t)payload);
}

// The payload's bytes, or only their count when out is null.
size_t write_payload(const Character &ch, uint8_t *out) {
  ByteWriter w(out);
  Save save{w};
  CharacterImage image = image_of(ch);  // Save only reads it
  visit(save, image);
  return w.size();
}

}  // namespace

size_t state_size(const Character &ch) {
  return kStateHeaderSize + write_payload(ch, nullptr) + kStateChecksumSize;
}

void write_state(const Character &ch, uint8_t *out) {
  const size_t payload = write_payload(ch, out + kStateHeaderSize);
  ByteWriter header(out);
  write_header(header, payload);
  ByteWriter checksum(out + kStateHeaderSize + payload);
  checksum.u64(XXH64(out, kStateHeaderSize + payload, 0));
}

bool read_state(const uint8_t *data, size_t size, CharacterImage *out) {
  if (size < kStateHeaderSize + kStateChecksumSize) return false;
  ByteReader header(data, kStateHeaderSize);
  if (header.u32() != kStateMagic || header.u16() != kStateVersion || header.u16() != 0) return false;
  const size_t body = size - kStateChecksumSize;
  if (header.u32() != body - kStateHeaderSize) return false;  // truncated or extra bytes
  ByteReader checksum(data + body, kStateChecksumSize);
  if (checksum.u64() != XXH64(data, body, 0)) return false;

  CharacterImage ch = {};
  ByteReader r(data + kStateHeaderSize, body - kStateHeaderSize);
  Load load{r};
  visit(load, ch);
  if (!r.at_end()) return false;
  if (check_pelvis_settings(ch.pelvis) != SettingsCheck::kOk || !is_position(ch.pelvis_offset) ||
      !is_rotation(ch.body_rotation))
    return false;
  for (int id = 0; id < kLimbCount; ++id) {
    if (!ch.present[id]) continue;
    LimbSettings &s = ch.limbs[id].config.settings;
    s.limb = id;
    if (check_limb_settings(s) != SettingsCheck::kOk || !is_valid(ch.limbs[id].state)) return false;
    ch.limbs[id].config = make_limb_config(s);
  }
  *out = ch;
  return true;
}

uint64_t state_hash(const Character &ch) {
  // The checksum covers every byte of the state.
  uint8_t buffer[kMaxStateSize];
  write_state(ch, buffer);
  ByteReader r(buffer + state_size(ch) - kStateChecksumSize, kStateChecksumSize);
  return r.u64();
}

}  // namespace mfp::core

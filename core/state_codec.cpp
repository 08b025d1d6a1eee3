#include "state_codec.h"

// Header-only xxHash: nothing to link, the same code on every target.
#define XXH_INLINE_ALL
#include <xxhash.h>

#include "byte_io.h"
#include "input_limits.h"
#include "settings_check.h"
#include "state_fields.h"

namespace mfp::core {
namespace {

static_assert(kCharacterStateBytes == 64 && kLimbBytes == 290, "capi/STATE_FORMAT.md gives these sizes");
static_assert(kStateHeaderSize + kCharacterStateBytes + kLimbCount * kLimbBytes + kStateChecksumSize ==
                  kMaxStateSize,
              "a four-limb state takes kMaxStateSize bytes");

// Save writes each field the visit gives it; Load reads it back into place.
struct Save {
  ByteWriter &w;
  void field(fx v) { w.i32(v); }
  void field(uint32_t v) { w.u32(v); }
  void field(bool v) { w.flag(v); }
  void field(vec3 v) { w.vec(v); }
  void field(quat q) { w.rot(q); }
};

struct Load {
  ByteReader &r;
  void field(fx &v) { v = r.i32(); }
  void field(uint32_t &v) { v = r.u32(); }
  void field(bool &v) { v = r.flag(); }
  void field(vec3 &v) { v = r.vec(); }
  void field(quat &q) { q = r.rot(); }
};

size_t payload_size(int limb_count) { return kCharacterStateBytes + (size_t)limb_count * kLimbBytes; }

int limbs_in(uint8_t mask) {
  int count = 0;
  for (int id = 0; id < kLimbCount; ++id) count += (mask >> id) & 1;
  return count;
}

bool is_unit_weight(fx w) { return w >= 0 && w <= kOne; }

// carry_plant leaves each component in -2^15..2^15.
bool is_remainder(vec3 r) {
  const fx limit = kOne / 2;
  return in_range(r.x, -limit, limit) && in_range(r.y, -limit, limit) && in_range(r.z, -limit, limit);
}

// Forced inline: out of line, its four calls made a load 10% slower.
MFP_ALWAYS_INLINE bool is_target(const FootTarget &t) {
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

// The limb mask of a state that is at least a header and the character's part long, or 0 (which
// no state has).
uint8_t limb_mask_of(const uint8_t *data, size_t size) {
  if (size < kStateHeaderSize + kCharacterStateBytes + kStateChecksumSize) return 0;
  return data[kStateHeaderSize + kCharacterStateBytes - 1];
}

// The header and checksum: false for a bad magic, version or reserved field, a size that
// disagrees with the limb mask (truncated or extra bytes), or a bad checksum.
bool is_sealed(const uint8_t *data, size_t size) {
  const uint8_t mask = limb_mask_of(data, size);
  if (mask == 0 || mask >= (1u << kLimbCount)) return false;
  const size_t body = kStateHeaderSize + payload_size(limbs_in(mask));
  if (size != body + kStateChecksumSize) return false;
  ByteReader header(data);
  if (header.u32() != kStateMagic || header.u16() != kStateVersion || header.u16() != 0 ||
      header.u32() != body - kStateHeaderSize)
    return false;
  return ByteReader(data + body).u64() == XXH64(data, body, 0);
}

// Match compares the saved bytes with the fields the visit gives it, without reading them into
// place: differ gets every bit that differs. (Writing the fields out to compare them with memcmp
// took three times as long: its wide loads wait for the narrow stores just before them.)
struct Match {
  ByteReader r;
  uint32_t differ = 0;
  void field(fx v) { differ |= r.u32() ^ (uint32_t)v; }
  void field(uint32_t v) { differ |= r.u32() ^ v; }
  void field(bool v) { differ |= r.u8() ^ (uint32_t)v; }
  void field(vec3 v) { field(v.x), field(v.y), field(v.z); }
};

// Whether the bytes at `at` are settings as the state saves them. Equal bytes are equal values
// (each field's bytes are its value, a flag's 0 or 1), so a rollback's load, which brings back
// the definitions the character holds, needs neither to read them back nor to check them.
bool saved_as(const uint8_t *at, const LimbSettings &s) {
  Match match{ByteReader(at)};
  visit_limb_settings(match, s);
  return match.differ == 0;
}
bool saved_as(const uint8_t *at, const PelvisSettings &p) {
  Match match{ByteReader(at)};
  visit_pelvis_settings(match, p);
  return match.differ == 0;
}

// One limb's part of a state.
bool read_limb(ByteReader &r, int id, const Character &current, LoadedCharacter *out) {
  Load load{r};
  LimbSettings &s = out->settings[id];
  bool &kept = out->settings_kept[id];
  kept = current.present(id) && saved_as(r.position(), current.config(id).settings);
  if (kept) {
    r.skip(kLimbSettingsBytes);
  } else {
    visit_limb_settings(load, s);
    s.limb = id;
    if (check_limb_settings(s) != SettingsCheck::kOk) return false;
  }
  visit_limb_state(load, out->state[id]);
  return is_valid(out->state[id]);
}

}  // namespace

size_t state_size(const Character &ch) {
  return kStateHeaderSize + payload_size(ch.limb_count) + kStateChecksumSize;
}

uint64_t write_state(const Character &ch, uint8_t *out) {
  ByteWriter w(out);
  w.u32(kStateMagic);
  w.u16(kStateVersion);
  w.u16(0);
  w.u32((uint32_t)payload_size(ch.limb_count));
  Save save{w};
  visit_character_values(save, ch);
  uint8_t mask = 0;
  for (int id = 0; id < kLimbCount; ++id) mask |= (uint8_t)(ch.present(id) ? 1u << id : 0);
  w.u8(mask);
  for (int i = 0; i < ch.limb_count; ++i) {  // in id order
    visit_limb_settings(save, ch.limbs[i].config.settings);
    visit_limb_state(save, ch.limbs[i].state);
  }
  const uint64_t checksum = XXH64(out, (size_t)(w.position() - out), 0);
  w.u64(checksum);
  return checksum;
}

bool read_state(const uint8_t *data, size_t size, const Character &current, LoadedCharacter *out) {
  if (!is_sealed(data, size)) return false;
  constexpr size_t kPelvisAt = kStateHeaderSize + 4;  // after the layer mask
  out->pelvis_kept = saved_as(data + kPelvisAt, current.pelvis);
  ByteReader r(data + kStateHeaderSize);
  Load load{r};
  visit_character_values(load, *out);
  const uint8_t mask = r.u8();
  if ((!out->pelvis_kept && check_pelvis_settings(out->pelvis) != SettingsCheck::kOk) ||
      !is_position(out->pelvis_offset) || !is_rotation(out->body_rotation))
    return false;
  for (int id = 0; id < kLimbCount; ++id) {
    out->present[id] = (mask >> id) & 1;
    if (out->present[id] && !read_limb(r, id, current, out)) return false;
  }
  return r.ok();  // no flag byte beyond 0/1
}

uint64_t state_hash(const Character &ch) {
  uint8_t buffer[kMaxStateSize];
  return write_state(ch, buffer);
}

}  // namespace mfp::core

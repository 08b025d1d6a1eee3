// A golden trace (tools/trace/TRACE_FORMAT.md) replayed through the library
// (C ABI, exactly as tools/trace/replay.c does it: every rays, output and
// state hash checked) and, in lockstep, through Character<double> and
// Character<float>. The oracles get the hits the library's own rays got,
// matched by (character, limb, kind, from_plant); a ray the library did not
// cast is a miss for them (its surface_velocity included). Run-time calls go to
// all three; save and load copy the oracles whole, so a load restores what the
// library's state restores, the last FK ankle of the speed release among it.
// For the accuracy test, and for benchmarks on real input.
#pragma once

#include <stdio.h>
#include <string.h>

#include <string>
#include <vector>

#include "character.h"
#include "trace_io.h"

namespace oracle {

/// The most characters a trace holds.
constexpr int kMaxTraceCharacters = 64;
/// The most rays the library casts for one character in a step.
constexpr int kMaxLibraryRays = 24;

/// What the library's raycast got for one character in this frame.
struct Recorded {
  int count = 0;                  ///< rays recorded
  mfp_ray rays[kMaxLibraryRays];  ///< as the library cast them
  mfp_hit hits[kMaxLibraryRays];  ///< as the trace answered them
};

/// One trace's replay: where it is, the callback record being replayed, and
/// what the library's rays got. Large: allocate it on the heap.
struct LockstepReplay {
  std::string name;        ///< the trace's name, for messages
  trace_in in = {};        ///< the trace's bytes and read position
  std::string failure;     ///< the first failure; empty while the library replays exactly
  int frame = 0;           ///< the frame being replayed
  int32_t result = 0;      ///< what the recorded callback returned
  uint32_t ray_count = 0;  ///< how many rays it got
  uint64_t rays_hash = 0;  ///< their hash
  int called = 0;          ///< callback calls in this step
  int stepping = -1;       ///< mode 0: the character in mfp_step; -1: mfp_step_many
  Recorded recorded[kMaxTraceCharacters];  ///< this frame's rays and hits, per character

  /// Keeps the first failure, with where it happened.
  void report(const std::string &why, int character) {
    if (failure.empty())
      failure = name + " frame " + std::to_string(frame) + " character " + std::to_string(character) + ": " + why;
  }
};

/// The library's raycast: checks the rays against the record and hands out its hits.
inline int32_t lockstep_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
  LockstepReplay *r = static_cast<LockstepReplay *>(user);
  r->called++;
  if ((uint32_t)count != r->ray_count) return r->report("the library cast a different number of rays", -1), 1;
  if (trace_rays_hash(rays, count) != r->rays_hash) return r->report("the library cast different rays", -1), 1;
  for (int32_t i = 0; i < count; ++i) {
    if (!trace_get_hit(&r->in, &rays[i], &hits[i])) return r->report("bad hit record", -1), 1;
    const int c = r->stepping >= 0 ? r->stepping : rays[i].character;
    if (c < 0 || c >= kMaxTraceCharacters || r->recorded[c].count == kMaxLibraryRays)
      return r->report("bad ray character", c), 1;
    Recorded &rec = r->recorded[c];
    rec.rays[rec.count] = rays[i];
    rec.hits[rec.count++] = hits[i];
  }
  return r->result;
}

/// The oracles' raycast: the hit the library's matching ray got, else a miss.
template <class T>
struct RecordedRaycast {
  const Recorded *recorded;  ///< the character's recorded rays and hits
  /// Fills hits[i] for rays[i].
  void operator()(const Ray<T> *rays, Hit<T> *hits, int count) const {
    for (int i = 0; i < count; ++i) {
      hits[i] = miss<T>();
      for (int k = 0; k < recorded->count; ++k) {
        const mfp_ray &r = recorded->rays[k];
        if (r.limb == rays[i].limb && r.kind == rays[i].kind && r.from_plant == rays[i].from_plant)
          hits[i] = to_hit<T>(recorded->hits[k]);
      }
    }
  }
};

/// A character in all three implementations, with one save slot each.
struct LockstepCharacter {
  mfp_character *library = nullptr;  ///< owned by the replay's context
  uint32_t limbs = 0;                ///< bit per limb id the character has
  Character<double> dbl, dbl_slot;   ///< the double oracle and its saved copy
  Character<float> flt, flt_slot;    ///< the float oracle and its saved copy
  uint8_t slot[MFP_STATE_MAX_SIZE];  ///< the library's saved state
  size_t slot_size = 0;              ///< its size
  /// All three from the same definition.
  explicit LockstepCharacter(const mfp_character_def &def) : dbl(def), dbl_slot(def), flt(def), flt_slot(def) {}
};

/// The recorded run-time call on one oracle (its saved copy standing for the library's state slot).
template <class T>
void apply_to_oracle(const trace_call &c, Character<T> *oracle, Character<T> *saved) {
  switch (c.op) {
    case TRACE_OP_SET_LIMB_ACTIVE: oracle->set_limb_active(c.limb, c.value != 0); break;
    case TRACE_OP_ENABLE_PLANT: oracle->enable_plant(c.limb, to_scalar<T>(c.value)); break;
    case TRACE_OP_DISABLE_PLANT: oracle->disable_plant(c.limb, to_scalar<T>(c.value)); break;
    case TRACE_OP_SET_PLANT_BLEND: oracle->set_plant_blend_weight(c.limb, to_scalar<T>(c.value)); break;
    case TRACE_OP_SET_LAYER_MASK: oracle->set_layer_mask((uint32_t)c.value); break;
    case TRACE_OP_SET_LIMB_DEF: oracle->set_limb_def(c.limb_def); break;
    case TRACE_OP_SET_PELVIS_DEF: oracle->set_pelvis_def(c.pelvis_def); break;
    case TRACE_OP_SAVE_STATE: *saved = *oracle; break;
    case TRACE_OP_LOAD_STATE: *oracle = *saved; break;
    default: break;
  }
}

/// Applies one recorded run-time call to the library and both oracles.
inline void apply_call(LockstepReplay *r, std::vector<LockstepCharacter> &chars) {
  trace_call call;
  if (!trace_get_call(&r->in, &call)) return r->report("unknown call", (int)call.character);
  if (call.character >= chars.size()) return r->report("a call names no character", (int)call.character);
  LockstepCharacter &t = chars[call.character];
  if (trace_apply_call(&call, t.library, t.slot, &t.slot_size) != MFP_OK)
    r->report("a recorded run-time call failed", (int)call.character);
  apply_to_oracle(call, &t.dbl, &t.dbl_slot);
  apply_to_oracle(call, &t.flt, &t.flt_slot);
}

/// Checks a step's status and callback use against the record, as replay.c does.
inline void check_step(LockstepReplay *r, mfp_status got, int character) {
  const mfp_status want = trace_get_i32(&r->in);
  if (r->called != (r->ray_count > 0)) r->report("the raycast callback was not called as recorded", character);
  if (got != want) r->report(std::string("step returned ") + mfp_status_name(got), character);
}

/// Reads the head of the next callback record; the callback reads its hits.
inline void read_record(LockstepReplay *r) {
  r->result = trace_get_i32(&r->in);
  r->ray_count = trace_get_u32(&r->in);
  r->rays_hash = trace_get_u64(&r->in);
  r->called = 0;
}

/// A file's bytes (empty when it cannot be read).
inline std::vector<uint8_t> read_trace_file(const char *path) {
  std::vector<uint8_t> data;
  FILE *f = fopen(path, "rb");
  if (!f) return data;
  uint8_t buffer[1 << 16];
  size_t got;
  while ((got = fread(buffer, 1, sizeof buffer, f)) > 0) data.insert(data.end(), buffer, buffer + got);
  fclose(f);
  return data;
}

/// What a replay hands its visitor after each successful step of a character.
struct LockstepStep {
  const LockstepReplay *replay;       ///< name and frame
  const LockstepCharacter *character; ///< limbs present
  int index;                          ///< the character's index in the trace
  const mfp_frame_input *input;       ///< what all three stepped from
  const mfp_frame_output *library;    ///< the library's output (its hash checked)
  const Output<double> *dbl;          ///< the double oracle's
  const Output<float> *flt;           ///< the float oracle's
};

/// Replays r.in (a whole trace file) in lockstep, calling visit(const
/// LockstepStep &) after every successful step of every character. False,
/// with r.failure, when the library does not replay the trace exactly;
/// *frames gets the trace's frame count.
template <class Visit>
bool replay_lockstep(LockstepReplay &r, Visit &&visit, long *frames_out) {
  trace_in *in = &r.in;
  if (in->size < 8) return r.report("too short", -1), false;
  trace_in tail = {in->data + in->size - 8, 8, 0, 0};
  if (trace_get_u64(&tail) != XXH64(in->data, in->size - 8, 0)) return r.report("file checksum mismatch", -1), false;
  in->size -= 8;
  if (trace_get_u32(in) != TRACE_MAGIC || trace_get_u16(in) != TRACE_VERSION || trace_get_u16(in) != 0)
    return r.report("not a version 2 trace", -1), false;
  const uint32_t count = trace_get_u32(in), frames = trace_get_u32(in);
  if (count == 0 || count > kMaxTraceCharacters) return r.report("bad character count", -1), false;

  mfp_context_def cdef;
  mfp_context_def_default(&cdef);
  cdef.raycast = lockstep_raycast;
  cdef.raycast_user = &r;
  mfp_context *ctx = nullptr;
  if (mfp_context_create(&cdef, &ctx) != MFP_OK) return r.report("context_create failed", -1), false;
  std::vector<LockstepCharacter> chars;
  chars.reserve(count);
  for (uint32_t i = 0; i < count && r.failure.empty(); ++i) {
    trace_character c;
    if (!trace_get_character(in, &c)) {
      r.report("bad character record", (int)i);
      break;
    }
    const mfp_character_def def = trace_character_def(&c);
    mfp_character *ch = nullptr;
    if (mfp_character_create(ctx, &def, &ch) != MFP_OK) {
      r.report("character_create failed", (int)i);
      break;
    }
    chars.emplace_back(def);
    chars.back().library = ch;
    chars.back().limbs = c.limbs_present;
  }

  std::vector<mfp_character *> handles;
  for (LockstepCharacter &t : chars) handles.push_back(t.library);
  std::vector<mfp_frame_input> inputs(count);
  std::vector<mfp_frame_output> outputs(count);
  std::vector<mfp_status> status(count);
  Output<double> dbl;
  Output<float> flt;
  for (r.frame = 0; (uint32_t)r.frame < frames && r.failure.empty() && !in->failed; ++r.frame) {
    const uint32_t mode = trace_get_u8(in), calls = trace_get_u16(in);
    for (uint32_t k = 0; k < calls && r.failure.empty(); ++k) apply_call(&r, chars);
    for (uint32_t i = 0; i < count; ++i) {
      trace_get_frame_input(in, &inputs[i], chars[i].limbs);
      memset(&outputs[i], 0, sizeof outputs[i]);
      outputs[i].struct_size = sizeof outputs[i];
      r.recorded[i].count = 0;
    }
    if (mode == TRACE_STEP_MANY) {
      r.stepping = -1;
      read_record(&r);
      const mfp_status s = mfp_step_many(ctx, handles.data(), inputs.data(), outputs.data(), (int32_t)count);
      check_step(&r, s, -1);
      for (uint32_t i = 0; i < count; ++i) status[i] = s;
    } else {
      for (uint32_t i = 0; i < count && r.failure.empty(); ++i) {
        r.stepping = (int)i;
        read_record(&r);
        status[i] = mfp_step(chars[i].library, &inputs[i], &outputs[i]);
        check_step(&r, status[i], (int)i);
      }
    }
    for (uint32_t i = 0; i < count && r.failure.empty(); ++i) {
      const uint64_t want_output = trace_get_u64(in), want_state = trace_get_u64(in);
      uint64_t state = 0;
      mfp_state_hash(chars[i].library, &state);
      if (trace_output_hash(&outputs[i]) != want_output) r.report("output hash differs", (int)i);
      else if (state != want_state) r.report("state hash differs", (int)i);
      if (!r.failure.empty() || status[i] != MFP_OK) continue;  // a failed step changes nothing: skip the oracles
      chars[i].dbl.step(to_input<double>(inputs[i]), RecordedRaycast<double>{&r.recorded[i]}, &dbl);
      chars[i].flt.step(to_input<float>(inputs[i]), RecordedRaycast<float>{&r.recorded[i]}, &flt);
      visit(LockstepStep{&r, &chars[i], (int)i, &inputs[i], &outputs[i], &dbl, &flt});
    }
  }
  mfp_context_destroy(ctx);
  if (r.failure.empty() && (in->failed || in->pos != in->size)) r.report("malformed trace", -1);
  if (!r.failure.empty()) return false;
  *frames_out = frames;
  return true;
}

}  // namespace oracle

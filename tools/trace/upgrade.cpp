// mfp-trace-upgrade: converts a version-1 trace (mfp 1.x) to version 2 (TRACE_FORMAT.md), and so
// proves that this library, with 2.0's settings at their defaults, behaves exactly as 1.x did.
//
// It replays the version-1 trace through the library (the recorded hits back through the raycast
// callback, each with surface velocity 0) and requires, at every step: that the library casts the
// recorded number of rays, each with radius 0 and, over 1.x's fields, the recorded rays hash; that
// the step returns the recorded status; that every output hash over 1.x's fields is the recorded
// one, but for characters that solve their legs (2.0 reformulated the two-bone solve: the same
// geometry with other rounding, so those outputs are counted, not matched; their rays, which the
// state decides, still are); and that body_rotation, which 1.x did not have, is the identity (after a failed step,
// unwritten: zero like the rest of the output). Only then does it write the version-2 trace: every
// call, input and hit as recorded, and only what 2.0's layouts changed re-derived (limb and pelvis
// definitions and raw hits in version 2's layout, the rays hashes over radius too, the output
// hashes over body_rotation too, the state hashes of 2.0's state format). On any mismatch it says
// where and what, writes nothing, and exits 1.
//
//   mfp-trace-upgrade IN_V1.mfpt OUT_V2.mfpt
//   mfp-trace-upgrade --corrupt IN_V1.mfpt...   exit 0 when every corrupted copy is refused
#include <stdio.h>
#include <string.h>

#include <string>
#include <vector>

#include "trace_io.h"
#include "trace_recorder.h"
#include "trace_v1.h"
#include "upgrade_step.h"

namespace {

using trace::Upgrade;

// What body_rotation must be after a step of 1.x's: the identity, or after a failed step the
// untouched zero of the rest of the output.
bool body_rotation_is_1x(const mfp_quat &q, mfp_status step) {
  const int32_t w = step == MFP_OK ? MFP_FIXED_ONE : 0;
  return q.x == 0 && q.y == 0 && q.z == 0 && q.w == w;
}

// Whether any limb of the character solves its leg (solve_leg), as it stands now (a recorded
// call may have changed it). 2.0 reformulated the two-bone solve (same geometry, other rounding),
// so such a character's outputs cannot match 1.x's bit for bit; everything else still must.
bool solves_a_leg(const mfp_character *ch) {
  for (int32_t limb = 0; limb < MFP_LIMB_COUNT; ++limb) {
    mfp_limb_def d;
    d.struct_size = sizeof d;
    if (mfp_get_limb_def(ch, limb, &d) == MFP_OK && d.solve_leg) return true;
  }
  return false;
}

constexpr uint32_t kMaxCharacters = 64;

bool read_file(const char *path, std::vector<uint8_t> *bytes) {
  FILE *f = fopen(path, "rb");
  if (!f) return false;
  uint8_t buffer[65536];
  size_t got;
  while ((got = fread(buffer, 1, sizeof buffer, f)) > 0) bytes->insert(bytes->end(), buffer, buffer + got);
  const bool ok = !ferror(f);
  fclose(f);
  return ok;
}

// One frame: its calls made and re-encoded, its inputs copied, its steps checked, its hashes.
void upgrade_frame(Upgrade &u, mfp_context *ctx, std::vector<mfp_character *> &chars,
                   const std::vector<uint32_t> &limbs, std::vector<std::vector<uint8_t>> &slots,
                   std::vector<size_t> &slot_sizes) {
  const size_t n = chars.size();
  const uint32_t mode = trace_get_u8(&u.in), calls = trace_get_u16(&u.in);
  trace_u8(&u.out, mode);
  trace_u16(&u.out, calls);
  for (uint32_t k = 0; k < calls && !u.failed(); ++k) {
    trace_call c;
    if (!trace_v1_get_call(&u.in, &c)) return (void)u.fail((int)c.character, "unknown call");
    if (c.character >= n) return (void)u.fail((int)c.character, "a call names no character");
    if (trace_apply_call(&c, chars[c.character], slots[c.character].data(), &slot_sizes[c.character]) != MFP_OK)
      return (void)u.fail((int)c.character, "a recorded run-time call failed");
    trace::write_call(&u.out, (int)c.op, (int)c.character, c.limb, c.value, &c.limb_def, &c.pelvis_def);
  }
  std::vector<mfp_frame_input> inputs(n);
  std::vector<mfp_frame_output> outputs(n);
  std::vector<mfp_status> status(n, MFP_OK);
  for (size_t i = 0; i < n; ++i) {
    const size_t from = u.in.pos;
    trace_get_frame_input(&u.in, &inputs[i], limbs[i]);
    if (u.in.failed) return;
    for (size_t b = from; b < u.in.pos; ++b) trace_u8(&u.out, u.in.data[b]);  // inputs are as they were
    memset(&outputs[i], 0, sizeof outputs[i]);
    outputs[i].struct_size = sizeof outputs[i];
  }
  if (mode == TRACE_STEP_MANY) {
    u.begin_step(-1);
    status.assign(n, mfp_step_many(ctx, chars.data(), inputs.data(), outputs.data(), (int32_t)n));
    u.end_step(status[0], -1);
  } else {
    for (size_t i = 0; i < n && !u.failed(); ++i) {
      u.begin_step((int)i);
      status[i] = mfp_step(chars[i], &inputs[i], &outputs[i]);
      u.end_step(status[i], (int)i);
    }
  }
  u.last_frame_solving.assign(n, false);
  for (size_t i = 0; i < n && !u.failed(); ++i) {
    u.last_frame_solving[i] = solves_a_leg(chars[i]);
    const uint64_t want_output = trace_get_u64(&u.in);
    (void)trace_get_u64(&u.in);  // 1.x's state hash: 2.0's state bytes differ, so it is re-derived
    if (trace_v1_output_hash(&outputs[i]) != want_output) {
      if (!u.last_frame_solving[i]) return (void)u.fail((int)i, "the output hash differs from 1.x's");
      ++u.solved_outputs_changed;  // 2.0's two-bone formulation: the solved legs' bits moved
    }
    if (!body_rotation_is_1x(outputs[i].body_rotation, status[i]))
      return (void)u.fail((int)i, "body_rotation is not the identity (1.x turns no body)");
    trace::write_hashes(&u.out, outputs[i], chars[i]);  // the output hash over body_rotation too
  }
}

// Converts the version-1 bytes into u.out; false with u.why on any mismatch.
bool upgrade(Upgrade &u) {
  if (!trace_strip_checksum(&u.in)) return u.fail(-1, "too short, or file checksum mismatch");
  uint32_t version, count, frames;
  trace_get_header(&u.in, &version, &count, &frames);
  if (version != TRACE_VERSION_1)
    return u.fail(-1, version == TRACE_VERSION ? "already a version 2 trace" : "not a version 1 trace");
  if (count == 0 || count > kMaxCharacters) return u.fail(-1, "bad character count");
  trace::write_header(&u.out, count, frames);

  mfp_context_def cdef;
  mfp_context_def_default(&cdef);
  cdef.raycast = Upgrade::callback;
  cdef.raycast_user = &u;
  mfp_context *ctx = nullptr;
  if (mfp_context_create(&cdef, &ctx) != MFP_OK) return u.fail(-1, "context_create failed");
  std::vector<mfp_character *> chars;
  std::vector<uint32_t> limbs;
  for (uint32_t i = 0; i < count && !u.failed(); ++i) {
    trace_character c;
    if (!trace_v1_get_character(&u.in, &c)) {
      u.fail((int)i, "bad character record");
      break;
    }
    const mfp_character_def def = trace_character_def(&c);
    mfp_character *ch = nullptr;
    if (mfp_character_create(ctx, &def, &ch) != MFP_OK) {
      u.fail((int)i, "character_create failed");
      break;
    }
    chars.push_back(ch);
    limbs.push_back(c.limbs_present);
    trace::write_character(&u.out, c.layer_mask, c.pelvis, std::vector<mfp_limb_def>(c.limbs, c.limbs + c.limb_count));
  }
  std::vector<std::vector<uint8_t>> slots(count, std::vector<uint8_t>(MFP_STATE_MAX_SIZE));
  std::vector<size_t> slot_sizes(count);
  for (u.frame = 0; (uint32_t)u.frame < frames && !u.failed() && !u.in.failed; ++u.frame)
    upgrade_frame(u, ctx, chars, limbs, slots, slot_sizes);
  mfp_context_destroy(ctx);
  if (u.failed()) return false;
  if (u.in.failed || u.in.pos != u.in.size) return u.fail(-1, "malformed trace");
  trace_u64(&u.out, XXH64(u.out.data, u.out.size, 0));
  return !u.out.failed || u.fail(-1, "out of memory");
}

// The upgrade must be able to refuse: with an expected output hash of the last frame flipped (the
// file's checksum re-sealed, so only the replay can notice), it must write nothing. The hash
// flipped is the last character's that does not solve its legs (whose outputs must match 1.x's;
// the frame ends with each character's output and state hash). True when it refused for that
// reason, or when every character solves its legs (said so: nothing there can be refused).
bool refuses_corrupt_copy(const char *path, std::vector<uint8_t> bytes) {
  Upgrade clean;
  clean.in.data = bytes.data(), clean.in.size = bytes.size();
  const bool converted = upgrade(clean);
  free(clean.out.data);
  int victim = (int)clean.last_frame_solving.size() - 1;
  while (victim >= 0 && clean.last_frame_solving[(size_t)victim]) --victim;
  if (!converted || bytes.size() < 64) return printf("FAIL %s: does not convert\n", path), false;
  if (victim < 0) return printf("ok   %s: every character solves its legs, no 1.x output to corrupt\n", path), true;
  const size_t n = bytes.size();
  bytes[n - 8 - 16 * (clean.last_frame_solving.size() - (size_t)victim)] ^= 0x10;
  const uint64_t sum = XXH64(bytes.data(), n - 8, 0);
  for (int i = 0; i < 8; ++i) bytes[n - 8 + (size_t)i] = (uint8_t)(sum >> (8 * i));
  Upgrade u;
  u.in.data = bytes.data(), u.in.size = n;
  const bool refused = !upgrade(u) && u.why.find("output hash differs") != std::string::npos;
  printf("%s %s: a wrong expected output hash %s\n", refused ? "ok  " : "FAIL", path,
         refused ? "refused" : ("not refused for it: " + (u.why.empty() ? "converted" : u.why)).c_str());
  free(u.out.data);
  return refused;
}

// Converts, or refuses and writes nothing.
int convert(const char *in_path, const char *out_path, const std::vector<uint8_t> &bytes) {
  Upgrade u;
  u.in.data = bytes.data(), u.in.size = bytes.size();
  if (!upgrade(u)) {
    fprintf(stderr, "mfp-trace-upgrade: %s: %s; nothing written\n", in_path, u.why.c_str());
    free(u.out.data);
    return 1;
  }
  FILE *f = fopen(out_path, "wb");
  bool written = f && fwrite(u.out.data, 1, u.out.size, f) == u.out.size;
  if (f && fclose(f) != 0) written = false;
  free(u.out.data);
  if (!written) {
    remove(out_path);
    return fprintf(stderr, "mfp-trace-upgrade: %s: cannot write\n", out_path), 1;
  }
  if (u.solved_outputs_changed == 0)
    printf("ok   %s -> %s: %u frames, every 1.x output matched\n", in_path, out_path, (unsigned)u.frame);
  else
    printf("ok   %s -> %s: %u frames, every 1.x output matched but %u of characters that solve their legs "
           "(the two-bone solve was reformulated); every ray and status matched\n",
           in_path, out_path, (unsigned)u.frame, (unsigned)u.solved_outputs_changed);
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  const bool corrupt = argc >= 3 && strcmp(argv[1], "--corrupt") == 0;
  if (!corrupt && argc != 3) {
    fprintf(stderr, "usage: mfp-trace-upgrade IN_V1.mfpt OUT_V2.mfpt  |  mfp-trace-upgrade --corrupt IN_V1.mfpt...\n");
    return 2;
  }
  int failed = 0;
  for (int i = corrupt ? 2 : 1; i < (corrupt ? argc : 2); ++i) {
    std::vector<uint8_t> bytes;
    if (!read_file(argv[i], &bytes)) {
      fprintf(stderr, "mfp-trace-upgrade: %s: cannot read\n", argv[i]);
      ++failed;
    } else if (corrupt) {
      failed += !refuses_corrupt_copy(argv[i], bytes);
    } else {
      failed += convert(argv[1], argv[2], bytes);
    }
  }
  return failed ? 1 : 0;
}

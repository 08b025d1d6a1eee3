// mfp-trace-record: runs the golden scenarios and writes one trace per
// scenario (tools/trace/TRACE_FORMAT.md) into a folder: every scenario, or
// those named. The traces are the suite's expected behaviour: re-record them
// only for a deliberate, documented change, with `make golden-traces`.
//
//   mfp-trace-record OUT_DIR [SCENARIO...]
#include <stdio.h>

#include <string.h>

#include <string>
#include <vector>

#include "scenarios.h"
#include "trace_io.h"
#include "trace_recorder.h"

namespace {

uint32_t limb_mask(const trace::CharacterSetup &c) {
  uint32_t m = 0;
  for (const mfp_limb_def &d : c.limbs) m |= 1u << d.limb;
  return m;
}

bool check(mfp_status s, const char *what) {
  if (s == MFP_OK) return true;
  fprintf(stderr, "mfp-trace-record: %s: %s\n", what, mfp_status_name(s));
  return false;
}

bool apply(mfp_character *ch, const trace::Call &c, std::vector<uint8_t> *slot) {
  size_t n = 0;
  switch (c.op) {
    case TRACE_OP_SET_LIMB_ACTIVE: return check(mfp_set_limb_active(ch, c.limb, c.value), "set_limb_active");
    case TRACE_OP_SET_LAYER_MASK: return check(mfp_set_layer_mask(ch, (uint32_t)c.value), "set_layer_mask");
    case TRACE_OP_ENABLE_PLANT: return check(mfp_enable_plant(ch, c.limb, c.value), "enable_plant");
    case TRACE_OP_DISABLE_PLANT: return check(mfp_disable_plant(ch, c.limb, c.value), "disable_plant");
    case TRACE_OP_SET_PLANT_BLEND: return check(mfp_set_plant_blend_weight(ch, c.limb, c.value), "set_plant_blend");
    case TRACE_OP_SET_LIMB_DEF: return check(mfp_set_limb_def(ch, &c.limb_def), "set_limb_def");
    case TRACE_OP_SET_PELVIS_DEF: return check(mfp_set_pelvis_def(ch, &c.pelvis_def), "set_pelvis_def");
    case TRACE_OP_SAVE_STATE:
      slot->resize(MFP_STATE_MAX_SIZE);
      if (!check(mfp_save_state(ch, slot->data(), slot->size(), &n), "save_state")) return false;
      slot->resize(n);
      return true;
    case TRACE_OP_LOAD_STATE: return check(mfp_load_state(ch, slot->data(), slot->size()), "load_state");
    default: return false;
  }
}

// What a scenario exercised, to show that the suite covers every feature.
struct Coverage {
  long planted = 0, releases = 0, airborne = 0, pelvis_moved = 0, reached = 0, failed_steps = 0, rays = 0;
};

void count(const mfp_frame_output &now, const mfp_frame_output &before, Coverage *c) {
  if (now.pelvis_offset.x || now.pelvis_offset.y || now.pelvis_offset.z) c->pelvis_moved++;
  for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
    const int32_t f = now.limbs[l].flags;
    if (!(f & MFP_FLAG_ACTIVE)) continue;
    c->planted += (f & MFP_FLAG_PLANTED) != 0;
    c->releases += (before.limbs[l].flags & MFP_FLAG_PLANTED) && !(f & MFP_FLAG_PLANTED) && (f & MFP_FLAG_GROUNDED);
    c->airborne += !(f & MFP_FLAG_GROUNDED);
    c->reached += (f & MFP_FLAG_REACHED) != 0;
  }
}

bool record(trace::Scenario &s, const std::string &path, long *frames_out, Coverage *cov) {
  trace::Recorder rec;
  rec.ground = s.ground;
  rec.hostile = s.hostile;
  mfp_context_def cdef;
  mfp_context_def_default(&cdef);
  cdef.raycast = trace::Recorder::callback;
  cdef.raycast_user = &rec;
  mfp_context *ctx = nullptr;
  if (!check(mfp_context_create(&cdef, &ctx), "context_create")) return false;

  trace_out o = {nullptr, 0, 0, 0};
  const size_t n = s.characters.size();
  trace::write_header(&o, (uint32_t)n, (uint32_t)s.frames);
  std::vector<mfp_character *> chars(n);
  for (size_t i = 0; i < n; ++i) {
    trace::CharacterSetup &c = s.characters[i];
    trace::write_character(&o, c.layer_mask, c.pelvis, c.limbs);
    if (!check(trace::create_character(ctx, c.layer_mask, c.pelvis, c.limbs, &chars[i]), "character_create"))
      return false;
  }

  std::vector<std::vector<uint8_t>> slots(n);
  std::vector<mfp_frame_input> inputs(n);
  std::vector<mfp_frame_output> outputs(n), previous(n);
  for (int frame = 0; frame < s.frames; ++frame) {
    rec.frame = frame;
    const bool many = s.step_many && s.step_many(frame);
    trace_u8(&o, many ? TRACE_STEP_MANY : TRACE_STEP_EACH);
    std::vector<trace::Call> calls;
    if (s.calls) s.calls(frame, &calls);
    trace_u16(&o, (uint32_t)calls.size());
    for (const trace::Call &c : calls) {
      if (!apply(chars[c.character], c, &slots[c.character])) return false;
      trace::write_call(&o, c.op, c.character, c.limb, c.value, &c.limb_def, &c.pelvis_def);
    }
    s.inputs(frame, &inputs);
    for (size_t i = 0; i < n; ++i) {
      trace_frame_input(&o, &inputs[i], limb_mask(s.characters[i]));
      memset(&outputs[i], 0, sizeof outputs[i]);
      outputs[i].struct_size = sizeof outputs[i];
    }
    if (many) {
      rec.begin();
      const mfp_status st = mfp_step_many(ctx, chars.data(), inputs.data(), outputs.data(), (int32_t)n);
      rec.write(&o, st);
      cov->failed_steps += st != MFP_OK;
      cov->rays += (long)rec.rays.size();
    } else {
      for (size_t i = 0; i < n; ++i) {
        rec.begin();
        const mfp_status st = mfp_step(chars[i], &inputs[i], &outputs[i]);
        rec.write(&o, st);
        cov->failed_steps += st != MFP_OK;
        cov->rays += (long)rec.rays.size();
      }
    }
    for (size_t i = 0; i < n; ++i) {
      count(outputs[i], previous[i], cov);
      previous[i] = outputs[i];
      trace::write_hashes(&o, outputs[i], chars[i]);
    }
  }
  trace_u64(&o, XXH64(o.data, o.size, 0));
  mfp_context_destroy(ctx);
  mfp_ground_destroy(s.ground);
  if (*s.failure) fprintf(stderr, "mfp-trace-record: %s: %s\n", s.name, *s.failure);
  if (o.failed || *s.failure) return free(o.data), false;

  FILE *file = fopen(path.c_str(), "wb");
  bool ok = file && fwrite(o.data, 1, o.size, file) == o.size;
  if (file && fclose(file) != 0) ok = false;
  free(o.data);
  *frames_out = s.frames;
  return ok;
}

// The scenarios named in names[0..count), or all when count is 0; false for a name the suite lacks.
bool choose(char **names, int count, std::vector<trace::GoldenScenario> *chosen) {
  const std::vector<trace::GoldenScenario> all = trace::golden_scenarios();
  if (count == 0) return *chosen = all, true;
  for (int i = 0; i < count; ++i) {
    size_t k = 0;
    while (k < all.size() && strcmp(all[k].name, names[i]) != 0) ++k;
    if (k == all.size()) return fprintf(stderr, "mfp-trace-record: no scenario %s\n", names[i]), false;
    chosen->push_back(all[k]);
  }
  return true;
}

}  // namespace

int main(int argc, char **argv) {
  std::vector<trace::GoldenScenario> chosen;
  if (argc < 2) {
    fprintf(stderr, "usage: mfp-trace-record OUT_DIR [SCENARIO...]\n");
    return 2;
  }
  if (!choose(argv + 2, argc - 2, &chosen)) return 2;
  long total = 0;
  printf("%-12s %6s %7s %8s %9s %8s %7s %7s %7s\n", "trace", "frames", "rays", "planted", "releases",
         "airborne", "pelvis", "reached", "failed");
  for (const trace::GoldenScenario &g : chosen) {
    trace::Scenario s = g.build();
    std::string path = std::string(argv[1]) + "/" + s.name + ".mfpt";
    long frames = 0;
    Coverage c;
    if (!record(s, path, &frames, &c)) {
      fprintf(stderr, "mfp-trace-record: %s failed\n", s.name);
      return 1;
    }
    printf("%-12s %6ld %7ld %8ld %9ld %8ld %7ld %7ld %7ld\n", s.name, frames, c.rays, c.planted, c.releases,
           c.airborne, c.pelvis_moved, c.reached, c.failed_steps);
    total += frames;
  }
  printf("%ld frames in all\n", total);
  return 0;
}

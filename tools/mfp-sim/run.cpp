#include "run.h"

#include <stdio.h>

#include <chrono>

#include "angles.h"
#include "body_tilt.h"
#include "gait.h"
#include "ground_build.h"
#include "measures.h"
#include "output_file.h"
#include "trace_recorder.h"

namespace sim {
namespace {

// The engine side: the reference ground (through a trace recorder when
// recording), counting every character's rays.
struct Engine {
  mfp_ground *ground = nullptr;
  trace::Recorder *recorder = nullptr;
  std::vector<int32_t> rays;  // this frame, per character

  static int32_t callback(const mfp_ray *r, mfp_hit *h, int32_t count, void *user) {
    Engine *e = (Engine *)user;
    for (int32_t i = 0; i < count; ++i)
      if (r[i].character >= 0 && (size_t)r[i].character < e->rays.size()) e->rays[r[i].character]++;
    if (e->recorder) return e->recorder->raycast(r, h, count);
    return mfp_ground_raycast(r, h, count, e->ground);
  }
};

uint32_t limb_mask(const CharacterSpec &c) {
  uint32_t m = 0;
  for (const mfp_limb_def &d : c.limbs) m |= 1u << d.limb;
  return m;
}

mfp_vec3 unit(mfp_vec3 v) {
  const double x = mfp_fixed_to_double(v.x), y = mfp_fixed_to_double(v.y), z = mfp_fixed_to_double(v.z);
  const double n = x * x + y * y + z * z;
  if (n == 0) return {0, MFP_FIXED_ONE, 0};
  // Only for measuring (the library normalises its own up vectors).
  double k = 1;
  for (int i = 0; i < 30; ++i) k = k * (1.5 - 0.5 * n * k * k);  // 1/sqrt(n), no libm
  return {mfp_fixed_from_double(x * k), mfp_fixed_from_double(y * k), mfp_fixed_from_double(z * k)};
}

// Applies one event to character c (index i), noting it for the trace.
bool apply(const Event &e, const CharacterSpec &spec, int i, mfp_character *ch, std::vector<mfp_vec3> *ups,
           trace_out *calls, int *call_count, std::string *error) {
  auto fail = [&](const char *what, mfp_status s) {
    *error = spec.name + ": event at frame " + std::to_string(e.frame) + ": " + what + ": " + mfp_status_name(s);
    return false;
  };
  for (const mfp_limb_def &d : spec.limbs) {
    if (e.limb >= 0 && d.limb != e.limb) continue;
    mfp_status s = MFP_OK;
    mfp_limb_def def;
    switch (e.kind) {
      case EventKind::kEnablePlant:
      case EventKind::kDisablePlant: {
        const bool enable = e.kind == EventKind::kEnablePlant;
        s = enable ? mfp_enable_plant(ch, d.limb, e.speed) : mfp_disable_plant(ch, d.limb, e.speed);
        if (calls)
          trace::write_call(calls, enable ? TRACE_OP_ENABLE_PLANT : TRACE_OP_DISABLE_PLANT, i, d.limb, e.speed, nullptr,
                            nullptr);
        break;
      }
      case EventKind::kSetActive:
        s = mfp_set_limb_active(ch, d.limb, e.active);
        if (calls) trace::write_call(calls, TRACE_OP_SET_LIMB_ACTIVE, i, d.limb, e.active, nullptr, nullptr);
        break;
      case EventKind::kSetUp:
        mfp_limb_def_default(&def, d.limb);
        if ((s = mfp_get_limb_def(ch, d.limb, &def)) != MFP_OK) break;
        def.up = e.up;
        s = mfp_set_limb_def(ch, &def);
        (*ups)[d.limb] = unit(e.up);
        if (calls) trace::write_call(calls, TRACE_OP_SET_LIMB_DEF, i, 0, 0, &def, nullptr);
        break;
      default: continue;  // pelvis events below
    }
    if (s != MFP_OK) return fail("a limb call failed", s);
    ++*call_count;
  }
  if (e.kind == EventKind::kPelvisOn || e.kind == EventKind::kPelvisOff) {
    mfp_pelvis_def p;
    mfp_pelvis_def_default(&p);
    mfp_status s = mfp_get_pelvis_def(ch, &p);
    p.adjust_vertically = e.kind == EventKind::kPelvisOn;
    if (s == MFP_OK) s = mfp_set_pelvis_def(ch, &p);
    if (s != MFP_OK) return fail("set_pelvis_def", s);
    if (calls) trace::write_call(calls, TRACE_OP_SET_PELVIS_DEF, i, 0, 0, nullptr, &p);
    ++*call_count;
  }
  return true;
}

// Every shape with a velocity moves by velocity * dt: one frame of a moving platform.
bool move_platforms(const Scenario &s, mfp_ground *g, std::string *error) {
  for (size_t k = 0; k < s.ground.size(); ++k) {
    const mfp_vec3 v = s.ground[k].velocity;
    if (v.x == 0 && v.y == 0 && v.z == 0) continue;
    const mfp_status st = mfp_ground_move_shape(g, (int32_t)k, scale(v, s.dt));
    if (st != MFP_OK) return *error = "ground[" + std::to_string(k) + "]: moving it: " + mfp_status_name(st), false;
  }
  return true;
}

bool write_file(const char *path, const trace_out &o, std::string *error) {
  if (o.failed) return *error = "out of memory recording the trace", false;
  FILE *f = open_output(path, error);
  return f && close_output(f, fwrite(o.data, 1, o.size, f) == o.size, path, error);
}

}  // namespace

bool run_scenario(const Scenario &s, const RunOptions &options, RunRecord *out, std::string *error) {
  const int32_t frames = options.frames >= 0 && options.frames < s.frames ? options.frames : s.frames;
  const size_t n = s.characters.size();
  if (n == 0) return *error = "the scenario has no characters", false;

  Engine engine;
  engine.ground = build_ground(s.ground, error);
  if (!engine.ground) return false;
  engine.rays.assign(n, 0);
  trace::Recorder recorder;
  recorder.ground = engine.ground;
  trace_out trace = {nullptr, 0, 0, 0};
  if (options.record_path) engine.recorder = &recorder;

  mfp_context_def cdef;
  mfp_context_def_default(&cdef);
  cdef.raycast = Engine::callback;
  cdef.raycast_user = &engine;
  mfp_context *ctx = nullptr;
  mfp_status st = mfp_context_create(&cdef, &ctx);
  if (st == MFP_OK) st = mfp_context_reserve(ctx, (int32_t)n);
  if (st != MFP_OK) {
    mfp_ground_destroy(engine.ground);
    return *error = std::string("context: ") + mfp_status_name(st), false;
  }
  if (options.record_path) trace::write_header(&trace, (uint32_t)n, (uint32_t)frames);

  std::vector<mfp_character *> chars(n);
  std::vector<std::vector<mfp_vec3>> ups(n, std::vector<mfp_vec3>(MFP_LIMB_COUNT, mfp_vec3{0, MFP_FIXED_ONE, 0}));
  bool ok = true;
  for (size_t i = 0; i < n && ok; ++i) {
    const CharacterSpec &c = s.characters[i];
    st = trace::create_character(ctx, c.layer_mask, c.pelvis, c.limbs, &chars[i]);
    if (st != MFP_OK) {
      *error = c.name + ": mfp_character_create: " + mfp_status_name(st);
      ok = false;
      break;
    }
    for (const mfp_limb_def &d : c.limbs) ups[i][d.limb] = unit(d.up);
    if (options.record_path) trace::write_character(&trace, c.layer_mask, c.pelvis, c.limbs);
  }

  std::vector<GaitState> gaits(n);
  std::vector<mfp_frame_input> inputs(n);
  std::vector<mfp_frame_output> outputs(n);
  trace_out hashes = {nullptr, 0, 0, 0};
  out->frames.assign((size_t)frames, std::vector<CharacterFrame>(n));
  out->rays_per_step.assign((size_t)frames, 0);
  out->step_seconds.assign((size_t)frames, 0);
  out->rays_per_character.assign((size_t)frames, std::vector<int32_t>(n, 0));
  for (int32_t f = 0; f < frames && ok; ++f) {
    recorder.frame = f;
    trace_out calls = {nullptr, 0, 0, 0};
    int call_count = 0;
    for (size_t i = 0; i < n && ok; ++i)
      for (const Event &e : s.characters[i].events)
        if (e.frame == f && ok)
          ok = apply(e, s.characters[i], (int)i, chars[i], &ups[i], options.record_path ? &calls : nullptr,
                     &call_count, error);
    if (!ok) break;
    if (f > 0 && !(ok = move_platforms(s, engine.ground, error))) break;
    for (size_t i = 0; i < n; ++i) {
      memset(&inputs[i], 0, sizeof inputs[i]);
      inputs[i].struct_size = sizeof inputs[i];
      inputs[i].dt = s.dt;
      pose(s.characters[i], engine.ground, f, s.dt, &gaits[i], &inputs[i]);
      memset(&outputs[i], 0, sizeof outputs[i]);
      outputs[i].struct_size = sizeof outputs[i];
    }
    engine.rays.assign(n, 0);
    recorder.begin();
    const auto t0 = std::chrono::steady_clock::now();
    st = mfp_step_many(ctx, chars.data(), inputs.data(), outputs.data(), (int32_t)n);
    out->step_seconds[f] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (st != MFP_OK) {
      *error = "frame " + std::to_string(f) + ": mfp_step_many: " + mfp_status_name(st);
      ok = false;
      break;
    }
    if (options.record_path) {
      trace_u8(&trace, TRACE_STEP_MANY);
      trace_u16(&trace, (uint32_t)call_count);
      for (size_t b = 0; b < calls.size; ++b) trace_u8(&trace, calls.data[b]);
      for (size_t i = 0; i < n; ++i) trace_frame_input(&trace, &inputs[i], limb_mask(s.characters[i]));
      recorder.write(&trace, st);
      for (size_t i = 0; i < n; ++i) trace::write_hashes(&trace, outputs[i], chars[i]);
    }
    free(calls.data);

    for (size_t i = 0; i < n; ++i) {
      CharacterFrame &cf = out->frames[f][i];
      cf.root = inputs[i].root_position;
      cf.root_rotation = inputs[i].root_rotation;
      cf.pelvis_offset = outputs[i].pelvis_offset;
      cf.body_rotation = outputs[i].body_rotation;
      for (const mfp_limb_def &d : s.characters[i].limbs) {
        const mfp_limb_output &o = outputs[i].limbs[d.limb];
        LimbFrame &lf = cf.limbs[d.limb];
        lf.fk = inputs[i].limbs[d.limb].foot_position;
        lf.fk_rotation = inputs[i].limbs[d.limb].foot_rotation;
        lf.ik = o.ik_position;
        lf.ik_rotation = o.ik_rotation;
        lf.contact = o.contact_point;
        lf.up = ups[i][d.limb];
        lf.ik_weight = o.ik_weight;
        lf.plant_weight = o.plant_weight;
        lf.flags = o.flags;
        lf.solve_leg = d.solve_leg != 0;
        // Since the last frame the surface under the foot moved by its velocity times dt
        // (move_platforms, from frame 1).
        if (f > 0)
          lf.surface_shift = add(out->frames[f - 1][i].limbs[d.limb].surface_shift,
                                 scale(surface_velocity_under(engine.ground, lf.ik, lf.up), s.dt));
        if ((o.flags & MFP_FLAG_GROUNDED) && o.ik_weight == MFP_FIXED_ONE) {
          const SoleMeasure sole = measure_sole(engine.ground, lf, d, inputs[i].root_rotation);
          lf.sole_measured = sole.measured;
          lf.sole_sink = sole.sink;
          lf.sole_gap = sole.gap;
        }
      }
      cf.body = measure_body_tilt(engine.ground, cf, s.characters[i]);
      out->rays_per_character[f][i] = engine.rays[i];
      out->rays_per_step[f] += engine.rays[i];
      trace_u64(&hashes, trace_output_hash(&outputs[i]));
    }
    if (options.progress && (f % 16 == 0 || f == frames - 1)) {
      const int width = 40, done = (int)((int64_t)(f + 1) * width / frames);
      fprintf(stderr, "\r[%.*s%*s] %3d%%", done, "########################################", width - done, "",
              (int)((int64_t)(f + 1) * 100 / frames));
      if (f == frames - 1) fprintf(stderr, "\n");
    }
  }

  if (ok) {
    measure_motion(s, out);
    out->final_state_hash.assign(n, 0);
    for (size_t i = 0; i < n; ++i) mfp_state_hash(chars[i], &out->final_state_hash[i]);
    out->output_hash = XXH64(hashes.data, hashes.size, 0);
    if (options.record_path) {
      trace_u64(&trace, XXH64(trace.data, trace.size, 0));
      ok = write_file(options.record_path, trace, error);
    }
  }
  free(hashes.data);
  free(trace.data);
  mfp_context_destroy(ctx);
  mfp_ground_destroy(engine.ground);
  return ok;
}

}  // namespace sim

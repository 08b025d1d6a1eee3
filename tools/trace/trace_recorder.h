// Recording a run as a golden trace (TRACE_FORMAT.md): the engine side of
// the raycast (the reference ground, hits made canonical so the trace can
// store them compactly, optionally corrupted), and the calls' encoding.
// Shared by mfp-trace-record and mfp-sim --record.
#pragma once

#include <stdlib.h>

#include <vector>

#include "trace_io.h"

namespace trace {

// The engine side of a recording: the reference ground, hits made canonical
// (so a trace can store them compactly), optionally corrupted; and a note
// of what the library asked and got.
struct Recorder {
  mfp_ground *ground = nullptr;
  bool hostile = false;
  uint64_t rng = 0x243F6A8885A308D3ull;
  int frame = 0;
  // The current call.
  bool called = false;
  int32_t result = 0;
  std::vector<mfp_ray> rays;
  std::vector<mfp_hit> hits;

  uint32_t next() {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return (uint32_t)(rng >> 33);
  }

  // One of the ways a callback can be wrong (docs/DESIGN.md, "Bad input").
  void corrupt(const mfp_ray &ray, mfp_hit *h) {
    switch (next() % 8) {
      case 0: h->hit = 7; break;
      case 1: h->hit = 1, h->distance = -MFP_FIXED_ONE; break;
      case 2: h->hit = 1, h->distance = ray.max_distance + 1; break;
      case 3: h->normal = mfp_vec3{0, 0, 0}; break;
      case 4: h->normal = ray.direction; break;  // facing away
      case 5: h->point.x += MFP_FIXED_ONE; break;  // off the ray
      case 6: h->hit = 1, h->distance = INT32_MIN, h->point = mfp_vec3{INT32_MIN, INT32_MAX, 0}; break;
      default: h->hit = 0; break;  // a miss with stale fields
    }
  }

  int32_t raycast(const mfp_ray *r, mfp_hit *h, int32_t count) {
    called = true;
    rays.assign(r, r + count);
    result = 0;
    if (mfp_ground_raycast(r, h, count, ground) != 0) result = 1;
    for (int32_t i = 0; i < count; ++i) {
      // Only a ray's hit lies on its axis; a sphere's contact is radius off it, and stays raw.
      if (h[i].hit == 1 && r[i].radius == 0) {
        mfp_vec3 p = trace_canonical_point(&r[i], h[i].distance);
        if (abs(p.x - h[i].point.x) <= 2 && abs(p.y - h[i].point.y) <= 2 && abs(p.z - h[i].point.z) <= 2)
          h[i].point = p;
      }
      if (hostile && next() % 7 == 0) corrupt(r[i], &h[i]);
    }
    if (hostile && frame % 97 == 50) result = 3;  // the engine reports an error
    hits.assign(h, h + count);
    return result;
  }

  static int32_t callback(const mfp_ray *r, mfp_hit *h, int32_t count, void *user) {
    return ((Recorder *)user)->raycast(r, h, count);
  }

  void begin() {
    called = false;
    rays.clear();
    hits.clear();
  }

  // The record the replayer reads before the step, then the step's status.
  void write(trace_out *o, mfp_status status) {
    trace_i32(o, called ? result : 0);
    trace_u32(o, called ? (uint32_t)rays.size() : 0);
    trace_u64(o, called ? trace_rays_hash(rays.data(), (int32_t)rays.size()) : 0);
    if (called)
      for (size_t i = 0; i < rays.size(); ++i) trace_hit(o, &rays[i], &hits[i]);
    trace_i32(o, status);
  }
};

// One run-time call as the trace stores it (TRACE_OP_*; the arguments it
// does not use are ignored).
inline void write_call(trace_out *o, int op, int character, int32_t limb, int32_t value, const mfp_limb_def *limb_def,
                       const mfp_pelvis_def *pelvis_def) {
  trace_u8(o, (uint32_t)op);
  trace_u8(o, (uint32_t)character);
  switch (op) {
    case TRACE_OP_SET_LAYER_MASK: trace_i32(o, value); break;
    case TRACE_OP_SET_LIMB_ACTIVE:
    case TRACE_OP_ENABLE_PLANT:
    case TRACE_OP_DISABLE_PLANT:
    case TRACE_OP_SET_PLANT_BLEND: trace_i32(o, limb), trace_i32(o, value); break;
    case TRACE_OP_SET_LIMB_DEF: trace_limb_def(o, limb_def); break;
    case TRACE_OP_SET_PELVIS_DEF: trace_pelvis_def(o, pelvis_def); break;
    default: break;
  }
}

// The file header and one character's definition.
inline void write_header(trace_out *o, uint32_t characters, uint32_t frames) {
  trace_u32(o, TRACE_MAGIC);
  trace_u16(o, TRACE_VERSION);
  trace_u16(o, 0);
  trace_u32(o, characters);
  trace_u32(o, frames);
}

inline void write_character(trace_out *o, uint32_t layer_mask, const mfp_pelvis_def &pelvis,
                            const std::vector<mfp_limb_def> &limbs) {
  trace_u32(o, layer_mask);
  trace_pelvis_def(o, &pelvis);
  trace_u8(o, (uint32_t)limbs.size());
  for (const mfp_limb_def &d : limbs) trace_limb_def(o, &d);
}

// Creates a character from its parts, as a trace defines it.
inline mfp_status create_character(mfp_context *ctx, uint32_t layer_mask, const mfp_pelvis_def &pelvis,
                                   const std::vector<mfp_limb_def> &limbs, mfp_character **out) {
  mfp_character_def def;
  mfp_character_def_default(&def);
  def.layer_mask = layer_mask;
  def.pelvis = &pelvis;
  def.limb_count = (int32_t)limbs.size();
  def.limbs = limbs.data();
  return mfp_character_create(ctx, &def, out);
}

// After a frame's steps: each character's output and state hashes.
inline void write_hashes(trace_out *o, const mfp_frame_output &out, const mfp_character *ch) {
  uint64_t state = 0;
  mfp_state_hash(ch, &state);
  trace_u64(o, trace_output_hash(&out));
  trace_u64(o, state);
}

}  // namespace trace

// mfp-trace-upgrade's conversion state (upgrade.cpp): the version-1 trace being read, the
// version-2 trace being written, and the check of each step's raycast and status against what
// 1.x recorded.
#pragma once

#include <stdio.h>

#include <string>
#include <vector>

#include "trace_io.h"
#include "trace_v1.h"

namespace trace {

// One conversion: the version-1 trace being read, the version-2 trace being written.
struct Upgrade {
  trace_in in{nullptr, 0, 0, 0};
  trace_out out{nullptr, 0, 0, 0};
  int frame = 0;
  std::string why;  // the first mismatch, empty while there is none
  uint32_t solved_outputs_changed = 0;  // outputs of leg-solving characters that differ from 1.x's
  std::vector<bool> last_frame_solving;  // per character: solved a leg in the frame last replayed

  // The step record being replayed: the recorded head, and what the callback saw.
  int32_t result = 0;
  uint32_t ray_count = 0;
  uint64_t rays_hash = 0;
  int stepping = -1;  // the character mfp_step steps, -1 in mfp_step_many (the rays say whose)
  int called = 0;
  std::vector<mfp_ray> rays;
  std::vector<mfp_hit> hits;
  std::vector<uint8_t> kinds;  // each hit's recorded kind (TRACE_HIT_*)

  bool fail(int character, const std::string &what) {
    if (why.empty()) why = "frame " + std::to_string(frame) + ", character " + std::to_string(character) + ": " + what;
    return false;
  }
  bool failed() const { return !why.empty(); }

  // The callback: the library's rays must be 1.x's; it gets the recorded hits back.
  int32_t cast(const mfp_ray *r, mfp_hit *h, int32_t count) {
    ++called;
    const int who = stepping >= 0 ? stepping : (count > 0 ? r[0].character : -1);
    if ((uint32_t)count != ray_count)
      return fail(who, "the library cast " + std::to_string(count) + " rays, 1.x cast " + std::to_string(ray_count)), 1;
    for (int32_t i = 0; i < count; ++i)
      if (r[i].radius != 0)
        return fail(stepping >= 0 ? stepping : r[i].character, "ray " + std::to_string(i) + " (limb " + std::to_string(r[i].limb) +
                                        ") has radius " + std::to_string(r[i].radius) + ", 1.x's rays have none"), 1;
    if (trace_v1_rays_hash(r, count) != rays_hash) return fail(who, "the library cast other rays than 1.x did"), 1;
    rays.assign(r, r + count);
    hits.resize((size_t)count);
    kinds.resize((size_t)count);
    for (int32_t i = 0; i < count; ++i) {
      kinds[i] = in.pos < in.size ? in.data[in.pos] : 0;
      if (!trace_v1_get_hit(&in, &r[i], &hits[i])) return fail(who, "bad hit record"), 1;
    }
    for (int32_t i = 0; i < count; ++i) h[i] = hits[i];
    return result;
  }
  static int32_t callback(const mfp_ray *r, mfp_hit *h, int32_t count, void *user) {
    return ((Upgrade *)user)->cast(r, h, count);
  }

  void begin_step(int character) {
    stepping = character;
    result = trace_get_i32(&in), ray_count = trace_get_u32(&in), rays_hash = trace_get_u64(&in);
    called = 0;
    rays.clear(), hits.clear();
  }

  // After a step: the callback ran as recorded and the status is the recorded one; then the
  // version-2 record (the same hits, each of the kind it was recorded as; the rays hash over
  // radius too).
  void end_step(mfp_status got, int character) {
    const mfp_status want = trace_get_i32(&in);
    if (failed()) return;
    if (called != (ray_count > 0 ? 1 : 0)) return (void)fail(character, "the raycast callback was not called as in 1.x");
    if (got != want)
      return (void)fail(character, std::string("the step returned ") + mfp_status_name(got) + ", 1.x returned " +
                                       mfp_status_name(want));
    trace_i32(&out, result);
    trace_u32(&out, ray_count);
    trace_u64(&out, called ? trace_rays_hash(rays.data(), (int32_t)rays.size()) : 0);
    for (size_t i = 0; i < rays.size(); ++i) {
      const size_t at = out.size;
      trace_hit(&out, &rays[i], &hits[i]);
      if (!out.failed && out.data[at] != kinds[i])  // a hit must keep its recorded kind
        return (void)fail(character, "hit " + std::to_string(i) + " would change its kind");
    }
    trace_i32(&out, want);
  }
};

}  // namespace trace

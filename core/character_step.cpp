#include "character_step.h"

#include "leg_solve.h"
#include "limb_step.h"
#include "pelvis.h"

namespace mfp::core {

void begin_step(const Character &ch, const FrameInput &in, int32_t character_index, StepScratch *s, Ray *rays) {
  s->ray_count = 0;
  for (int id = 0; id < kLimbCount; ++id)
    if (ch.present(id)) begin_limb(ch, id, in, character_index, s, rays);  // sets first_ray[id] and the rest
}

void finish_step(Character *ch, const FrameInput &in, const StepScratch &s, const Hit *hits, FrameOutput *out) {
  ch->debug_ray_count = 0;
  for (int id = 0; id < kLimbCount; ++id) {
    if (ch->present(id))
      finish_limb(ch, id, in, s, hits, &out->limbs[id]);
    else
      out->limbs[id] = LimbOutput{};  // absent limbs are zeroed
  }

  // The pelvis considers the feet that are placed at all, where they go.
  PelvisLeg legs[2];
  int count = 0;
  for (int id = 0; id < 2; ++id) {
    if (!ch->present(id) || out->limbs[id].ik_weight == 0) continue;
    legs[count++] = PelvisLeg{in.limbs[id].hip, out->limbs[id].ik_position, ch->config(id).up};
  }
  const vec3 target = ch->pelvis.adjust_vertically ? pelvis_target(ch->pelvis, legs, count) : kZero3;
  ch->pelvis_offset = pelvis_approach(ch->pelvis, ch->pelvis_offset, target, in.dt);
  out->pelvis_offset = ch->pelvis_offset;

  // Legs last: their hips move with the pelvis (the feet's; hands' shoulders
  // do not).
  for (int id = 0; id < kLimbCount; ++id) {
    if (!ch->present(id) || !ch->config(id).settings.solve_leg) continue;
    solve_leg(ch->config(id), in.limbs[id], id < 2 ? ch->pelvis_offset : kZero3, &out->limbs[id]);
  }
}

}  // namespace mfp::core

// One step of a character, in two halves around the engine's raycast:
//   begin_step: pose -> rays (reads the character, changes nothing);
//   finish_step: hits -> placement -> plant -> pelvis -> leg solve -> output
//   (cannot fail).
// The caller runs the raycast in between, so a failing callback leaves the
// character untouched, and many characters can share one raycast call.
#pragma once

#include "character.h"
#include "frame.h"
#include "heading.h"
#include "ray.h"

namespace mfp::core {

// What the first half leaves for the second: the frames, which cost normalisations, and the
// rays' geometry, small (the engine's copies are the C layer's). Indexed by limb id; only
// present limbs' entries are written and read.
struct StepScratch {
  HeadingFrame frames[kLimbCount];        // the animated heading frames
  HeadingFrame plant_frames[kLimbCount];  // the plants' (planted limbs only)
  quat fk_rotation[kLimbCount];           // the FK foot rotations, normalised
  int32_t first_ray[kLimbCount];          // -1: the limb cast nothing
  int32_t first_plant_ray[kLimbCount];    // -1: not planted
  int32_t ray_count;                      // rays written by begin_step
  CastRay *cast;  // the caller's room for the rays' geometry: cast[i] for rays[i], 6 per limb
};

// Fills the frames and writes the character's rays to rays[0..scratch.ray_count), at most
// kMaxRaysPerCharacter (the character index goes on every ray).
void begin_step(const Character &ch, const FrameInput &in, int32_t character_index, StepScratch *scratch,
                Ray *rays);

// How many rays begin_step will write for ch: kRaysPerLimb for each active limb, twice that
// while it is planted. A parallel step (capi/src/parallel_batch.h) counts every character's
// first, to place each one's rays in the batch before any are built.
int32_t step_ray_count(const Character &ch);

// hits[i] is the engine's answer, unchecked, to begin_step's rays[i].
void finish_step(Character *ch, const FrameInput &in, const StepScratch &scratch, const Hit *hits,
                 FrameOutput *out);

}  // namespace mfp::core

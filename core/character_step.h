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

struct StepScratch {
  HeadingFrame frames[kLimbCount];        // the animated heading frames
  HeadingFrame plant_frames[kLimbCount];  // the plants' (planted limbs only)
  quat fk_rotation[kLimbCount];           // the FK foot rotations, normalised
  int32_t first_ray[kLimbCount];          // -1: the limb cast nothing
  int32_t first_plant_ray[kLimbCount];    // -1: not planted
  int32_t ray_count;
  Ray rays[kMaxRaysPerCharacter];
  Hit hits[kMaxRaysPerCharacter];  // filled by the caller
};

// Fills scratch.rays (character index goes on every ray) and the frames.
void begin_step(const Character &ch, const FrameInput &in, int32_t character_index, StepScratch *scratch);

// scratch.hits holds the engine's answers, unchecked.
void finish_step(Character *ch, const FrameInput &in, const StepScratch &scratch, FrameOutput *out);

}  // namespace mfp::core

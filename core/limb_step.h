// One limb's part of a step: its rays, then what it does with their hits.
#pragma once

#include "character_step.h"

namespace mfp::core {

// Appends the limb's rays (three from the FK foot, three more from its plant
// while planted) to scratch.
void begin_limb(const Character &ch, int id, const FrameInput &in, int32_t character_index, StepScratch *s);

// Steps the limb's state and returns its output. Appends debug rays to ch.
LimbOutput finish_limb(Character *ch, int id, const FrameInput &in, const StepScratch &s);

}  // namespace mfp::core

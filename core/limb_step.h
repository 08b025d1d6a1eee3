// One limb's part of a step: its rays, then what it does with their hits.
#pragma once

#include "character_step.h"

namespace mfp::core {

// Fills the limb's frames and appends its rays (three from the FK foot, three more from its
// plant while planted) to rays[s.ray_count..].
void begin_limb(const Character &ch, int id, const FrameInput &in, int32_t character_index, StepScratch *s,
                Ray *rays);

// Steps the limb's state and writes every field of its output, from the hits of the rays
// begin_limb cast (hits indexed like those rays). Appends debug rays to ch.
void finish_limb(Character *ch, int id, const FrameInput &in, const StepScratch &s, const Hit *hits,
                 LimbOutput *out);

}  // namespace mfp::core

// Frame input validation and the conversions of one step's data between the
// C structs and the core's.
#pragma once

#include "mfp.h"

#include "character.h"
#include "frame.h"
#include "ray.h"

namespace mfp::core {

// MFP_OK when in is complete and in range for ch's limbs.
mfp_status check_frame_input(const Character &ch, const mfp_frame_input *in);

// in must have passed its check. The root rotation comes out normalised; the
// foot rotations as given (the core passes them through untouched in FK).
FrameInput to_core(const Character &ch, const mfp_frame_input &in);

mfp_ray to_c(const Ray &r);
Hit to_core(const mfp_hit &h);
void to_c(const FrameOutput &o, mfp_frame_output *out);

}  // namespace mfp::core

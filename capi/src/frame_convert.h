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
// foot rotations as given (the core passes them through untouched in FK). Limbs
// the character lacks are left as they were.
void to_core(const Character &ch, const mfp_frame_input &in, FrameInput *out);

// Rays, hits and limb outputs have the same 32-bit fields in the same order in
// the core and in mfp.h (checked at compile time in frame_convert.cpp), so a
// batch's cross the boundary as one copy each.
void to_c(const Ray *rays, int32_t count, mfp_ray *out);
void to_core(const mfp_hit *hits, int32_t count, Hit *out);
// Leaves out->struct_size alone.
void to_c(const FrameOutput &o, mfp_frame_output *out);

}  // namespace mfp::core

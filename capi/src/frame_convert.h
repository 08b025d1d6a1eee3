// Frame input validation and the conversions of one step's data between the
// C structs and the core's.
#pragma once

#include <stddef.h>
#include <string.h>

#include "mfp.h"

#include "character.h"
#include "frame.h"
#include "ray.h"

namespace mfp::core {

// MFP_OK when in is complete and in range for ch's limbs (its struct_size any valid size).
mfp_status check_frame_input(const Character &ch, const mfp_frame_input *in);

// in must have passed its check. The root rotation comes out normalised; the
// foot rotations as given (the core passes them through untouched in FK). Limbs
// the character lacks are left as they were.
void to_core(const Character &ch, const mfp_frame_input &in, FrameInput *out);

// Rays, hits and limb outputs have the same 32-bit fields in the same order in
// the core and in mfp.h, so a batch's rays and a character's limb outputs cross the
// boundary as one copy each (its hits field by field, below). Checked here at compile
// time: the same size, and each field at the same offset, make a copy of the bytes the
// field-by-field conversion.
#define MFP_SAME_FIELD(core_type, c_type, field) (offsetof(core_type, field) == offsetof(c_type, field))

static_assert(sizeof(Ray) == sizeof(mfp_ray) && MFP_SAME_FIELD(Ray, mfp_ray, origin) &&
                  MFP_SAME_FIELD(Ray, mfp_ray, direction) && MFP_SAME_FIELD(Ray, mfp_ray, max_distance) &&
                  MFP_SAME_FIELD(Ray, mfp_ray, radius) &&
                  MFP_SAME_FIELD(Ray, mfp_ray, layer_mask) && MFP_SAME_FIELD(Ray, mfp_ray, character) &&
                  MFP_SAME_FIELD(Ray, mfp_ray, limb) && MFP_SAME_FIELD(Ray, mfp_ray, kind) &&
                  MFP_SAME_FIELD(Ray, mfp_ray, from_plant),
              "core::Ray and mfp_ray differ");
static_assert(sizeof(Hit) == sizeof(mfp_hit) && MFP_SAME_FIELD(Hit, mfp_hit, hit) &&
                  MFP_SAME_FIELD(Hit, mfp_hit, distance) && MFP_SAME_FIELD(Hit, mfp_hit, point) &&
                  MFP_SAME_FIELD(Hit, mfp_hit, normal) && MFP_SAME_FIELD(Hit, mfp_hit, surface_velocity),
              "core::Hit and mfp_hit differ");
static_assert(sizeof(LimbOutput) == sizeof(mfp_limb_output) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, ik_position) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, ik_rotation) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, hint_position) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, ik_weight) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, plant_weight) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, flags) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, contact_point) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, contact_normal) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, thigh_rotation) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, calf_rotation) &&
                  MFP_SAME_FIELD(LimbOutput, mfp_limb_output, knee_solved),
              "core::LimbOutput and mfp_limb_output differ");
static_assert(sizeof(vec3) == sizeof(mfp_vec3) && sizeof(quat) == sizeof(mfp_quat) &&
                  MFP_SAME_FIELD(quat, mfp_quat, x) && MFP_SAME_FIELD(quat, mfp_quat, w),
              "core vectors and mfp.h's differ");

#undef MFP_SAME_FIELD

inline void to_c(const Ray *rays, int32_t count, mfp_ray *out) { memcpy(out, rays, sizeof(mfp_ray) * (size_t)count); }

// Field by field, which the compiler makes an inline copy of 16-byte moves, rather than a call of
// memcpy: the callback has just written these hits, and the steps with the trivial callback and
// the reference ground ran 2-4% faster so (alternating builds in one run; rays copied so too
// gained nothing).
inline void to_core(const mfp_hit *hits, int32_t count, Hit *out) {
  for (int32_t i = 0; i < count; ++i) {
    const mfp_hit &h = hits[i];
    Hit &o = out[i];
    o.hit = h.hit;
    o.distance = h.distance;
    o.point = {h.point.x, h.point.y, h.point.z};
    o.normal = {h.normal.x, h.normal.y, h.normal.z};
    o.surface_velocity = {h.surface_velocity.x, h.surface_velocity.y, h.surface_velocity.z};
  }
}
// Writes out's first struct_size bytes (a valid size) and leaves struct_size alone.
void to_c(const FrameOutput &o, mfp_frame_output *out);

}  // namespace mfp::core

#include "frame_convert.h"

#include <stddef.h>
#include <string.h>

#include "boundary.h"

namespace mfp::core {

mfp_status check_frame_input(const Character &ch, const mfp_frame_input *in) {
  if (in->struct_size != sizeof(mfp_frame_input)) return MFP_ERR_STRUCT_SIZE;
  if (in->dt <= 0 || in->dt > kOne) return MFP_ERR_RANGE;
  vec3 root = to_core(in->root_position);
  if (!is_position(root)) return MFP_ERR_RANGE;
  if (!is_rotation(to_core(in->root_rotation))) return MFP_ERR_INVALID_ARG;
  for (int id = 0; id < kLimbCount; ++id) {
    if (!ch.present(id)) continue;
    const mfp_limb_pose &p = in->limbs[id];
    const mfp_vec3 joints[3] = {p.foot_position, p.knee_position, p.hip_position};
    for (mfp_vec3 joint : joints) {
      vec3 j = to_core(joint);
      if (!is_position(j) || !is_within(j, root, kMaxLimbReach)) return MFP_ERR_RANGE;
    }
    if (!is_rotation(to_core(p.foot_rotation))) return MFP_ERR_INVALID_ARG;
  }
  return MFP_OK;
}

void to_core(const Character &ch, const mfp_frame_input &in, FrameInput *out) {
  out->dt = in.dt;
  out->root = to_core(in.root_position);
  out->root_rotation = kIdentity;
  normalize(to_core(in.root_rotation), &out->root_rotation);
  for (int id = 0; id < kLimbCount; ++id) {
    if (!ch.present(id)) continue;
    const mfp_limb_pose &p = in.limbs[id];
    out->limbs[id] = LimbPose{to_core(p.foot_position), to_core(p.foot_rotation), to_core(p.knee_position),
                              to_core(p.hip_position)};
  }
}

namespace {

// Same size, and each field at the same offset: then a copy of the bytes is the field-by-field
// conversion (every field is a 32-bit integer or a struct of them in both).
#define MFP_SAME_FIELD(core_type, c_type, field) (offsetof(core_type, field) == offsetof(c_type, field))

static_assert(sizeof(Ray) == sizeof(mfp_ray) && MFP_SAME_FIELD(Ray, mfp_ray, origin) &&
                  MFP_SAME_FIELD(Ray, mfp_ray, direction) && MFP_SAME_FIELD(Ray, mfp_ray, max_distance) &&
                  MFP_SAME_FIELD(Ray, mfp_ray, layer_mask) && MFP_SAME_FIELD(Ray, mfp_ray, character) &&
                  MFP_SAME_FIELD(Ray, mfp_ray, limb) && MFP_SAME_FIELD(Ray, mfp_ray, kind) &&
                  MFP_SAME_FIELD(Ray, mfp_ray, from_plant),
              "core::Ray and mfp_ray differ");
static_assert(sizeof(Hit) == sizeof(mfp_hit) && MFP_SAME_FIELD(Hit, mfp_hit, hit) &&
                  MFP_SAME_FIELD(Hit, mfp_hit, distance) && MFP_SAME_FIELD(Hit, mfp_hit, point) &&
                  MFP_SAME_FIELD(Hit, mfp_hit, normal),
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

}  // namespace

void to_c(const Ray *rays, int32_t count, mfp_ray *out) { memcpy(out, rays, sizeof(mfp_ray) * (size_t)count); }

void to_core(const mfp_hit *hits, int32_t count, Hit *out) { memcpy(out, hits, sizeof(Hit) * (size_t)count); }

void to_c(const FrameOutput &o, mfp_frame_output *out) {
  out->pelvis_offset = to_c(o.pelvis_offset);
  memcpy(out->limbs, o.limbs, sizeof out->limbs);
}

}  // namespace mfp::core

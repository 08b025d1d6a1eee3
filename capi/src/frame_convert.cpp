#include "frame_convert.h"

#include <string.h>

#include "boundary.h"
#include "struct_size.h"

namespace mfp::core {

namespace {

// The caller's input as this library's struct; fields past a shorter struct_size are zero.
const mfp_frame_input *full_input(const mfp_frame_input *in, mfp_frame_input *room) {
  return widened(in, room, mfp_frame_input{});
}

}  // namespace

mfp_status check_frame_input(const Character &ch, const mfp_frame_input *given) {
  if (!is_struct_size<mfp_frame_input>(given->struct_size)) return MFP_ERR_STRUCT_SIZE;
  mfp_frame_input room;
  const mfp_frame_input *in = full_input(given, &room);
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

void to_core(const Character &ch, const mfp_frame_input &given, FrameInput *out) {
  mfp_frame_input room;
  const mfp_frame_input &in = *full_input(&given, &room);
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

void fill(const FrameOutput &o, mfp_frame_output *out) {
  out->pelvis_offset = to_c(o.pelvis_offset);
  memcpy(out->limbs, o.limbs, sizeof out->limbs);
  out->body_rotation = to_c(o.body_rotation);
}

}  // namespace

void to_c(const FrameOutput &o, mfp_frame_output *out) {
  if (out->struct_size == sizeof *out) return fill(o, out);
  mfp_frame_output full;
  full.struct_size = sizeof full;
  fill(o, &full);
  write_prefix(full, out);
}

}  // namespace mfp::core

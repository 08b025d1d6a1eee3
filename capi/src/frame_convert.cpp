#include "frame_convert.h"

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

void to_c(const FrameOutput &o, mfp_frame_output *out) {
  out->pelvis_offset = to_c(o.pelvis_offset);
  memcpy(out->limbs, o.limbs, sizeof out->limbs);
}

}  // namespace mfp::core

#include "frame_convert.h"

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

FrameInput to_core(const Character &ch, const mfp_frame_input &in) {
  FrameInput f = {};
  f.dt = in.dt;
  f.root = to_core(in.root_position);
  normalize(to_core(in.root_rotation), &f.root_rotation);
  for (int id = 0; id < kLimbCount; ++id) {
    if (!ch.present(id)) continue;
    const mfp_limb_pose &p = in.limbs[id];
    f.limbs[id] = LimbPose{to_core(p.foot_position), to_core(p.foot_rotation), to_core(p.knee_position),
                           to_core(p.hip_position)};
  }
  return f;
}

mfp_ray to_c(const Ray &r) {
  return mfp_ray{to_c(r.origin), to_c(r.direction), r.max_distance, r.layer_mask,
                 r.character,    r.limb,            r.kind,         r.from_plant};
}

Hit to_core(const mfp_hit &h) { return Hit{h.hit, h.distance, to_core(h.point), to_core(h.normal)}; }

void to_c(const FrameOutput &o, mfp_frame_output *out) {
  out->pelvis_offset = to_c(o.pelvis_offset);
  for (int id = 0; id < kLimbCount; ++id) {
    const LimbOutput &l = o.limbs[id];
    out->limbs[id] = mfp_limb_output{to_c(l.ik_position),   to_c(l.ik_rotation),    to_c(l.hint_position),
                                     l.ik_weight,           l.plant_weight,         l.flags,
                                     to_c(l.contact_point), to_c(l.contact_normal), to_c(l.thigh_rotation),
                                     to_c(l.calf_rotation), to_c(l.knee_solved)};
  }
}

}  // namespace mfp::core

// mfp_solve_two_bone: the leg solve on its own.
#include "boundary.h"
#include "export.h"
#include "two_bone.h"

using namespace mfp::core;

MFP_EXPORT mfp_status mfp_solve_two_bone(const mfp_two_bone_input *in, mfp_two_bone_output *out) {
  if (!in || !out) return MFP_ERR_NULL;
  const vec3 hip = to_core(in->hip);
  const vec3 points[5] = {hip, to_core(in->knee), to_core(in->ankle), to_core(in->target), to_core(in->hint)};
  for (vec3 p : points)
    if (!is_position(p) || !is_within(p, hip, kMaxLimbReach)) return MFP_ERR_RANGE;
  if (!in_range(in->soften, 0, kOne)) return MFP_ERR_RANGE;

  TwoBoneOutput solved;
  if (!solve_two_bone(TwoBoneInput{points[0], points[1], points[2], points[3], points[4], in->soften}, &solved))
    return MFP_ERR_INVALID_ARG;
  out->upper_rotation = to_c(solved.upper_rotation);
  out->lower_rotation = to_c(solved.lower_rotation);
  out->knee = to_c(solved.knee);
  out->ankle = to_c(solved.ankle);
  out->reached = solved.reached ? 1 : 0;
  return MFP_OK;
}

// mfp_solve_two_bone: the leg solve on its own.
#include <stddef.h>
#include <string.h>

#include "boundary.h"
#include "export.h"
#include "two_bone.h"

using namespace mfp::core;

namespace {

static_assert(offsetof(mfp_two_bone_input, hint) == offsetof(mfp_two_bone_input, hip) + 4 * sizeof(mfp_vec3) &&
                  sizeof(mfp_vec3) == 3 * sizeof(int32_t),
              "the five points of mfp_two_bone_input lie one after another");

// Every joint a position, each of its components within kMaxLimbReach of the hip's. The fifteen
// coordinates are tested side by side (boundary.h's outside), which the compiler vectorises,
// with no early exit: 5% of a solve, against 10% for a branch after each test.
bool chain_in_range(const mfp_two_bone_input &in) {
  uint32_t c[16], hip[16];
  memcpy(c, &in.hip, 15 * sizeof(uint32_t));
  c[15] = c[0];  // a sixteenth lane, the hip's x again
  for (int i = 0; i < 16; ++i) hip[i] = c[i % 3];
  uint32_t bad = 0;
  for (int i = 0; i < 16; ++i) bad |= outside(c[i], kMaxCoordinate) | outside(c[i] - hip[i], kMaxLimbReach);
  return bad == 0;
}

}  // namespace

MFP_EXPORT mfp_status mfp_solve_two_bone(const mfp_two_bone_input *in, mfp_two_bone_output *out) {
  if (!in || !out) return MFP_ERR_NULL;
  if (!chain_in_range(*in) || !in_range(in->soften, 0, kOne)) return MFP_ERR_RANGE;
  const TwoBoneInput chain = {to_core(in->hip),    to_core(in->knee), to_core(in->ankle),
                              to_core(in->target), to_core(in->hint), in->soften};
  TwoBoneOutput solved;
  if (!solve_two_bone(chain, &solved)) return MFP_ERR_INVALID_ARG;
  out->upper_rotation = to_c(solved.upper_rotation);
  out->lower_rotation = to_c(solved.lower_rotation);
  out->knee = to_c(solved.knee);
  out->ankle = to_c(solved.ankle);
  out->reached = solved.reached ? 1 : 0;
  return MFP_OK;
}

#include "gait.h"

#include <stdint.h>

namespace sim {
namespace {

mfp_fixed mul(mfp_fixed a, mfp_fixed b) { return (mfp_fixed)(((int64_t)a * b) >> 16); }

// Phase in [0, 1) of time t over period p.
mfp_fixed phase(mfp_fixed t, mfp_fixed p) {
  int64_t r = (int64_t)t % p;
  return (mfp_fixed)((r << 16) / p);
}

}  // namespace

GaitParams default_gait() {
  return GaitParams{78643 /* 1.2 */, 65536 /* 1.0 */, 6554 /* 0.1 */, 7864 /* 0.12 */, 7864 /* 0.12 */};
}

void biped_pose(const GaitParams &g, mfp_fixed t, mfp_vec3 root, mfp_frame_input *in) {
  // One stride (stance length) is speed * period / 2; a foot spends half the
  // cycle in stance sliding back from +stride/2 to -stride/2 relative to the
  // root (so it is still in the world), and half swinging forward.
  const mfp_fixed stride = mul(g.speed, g.period) / 2;
  for (int side = 0; side < 2; ++side) {
    mfp_fixed p = phase(t + side * (g.period / 2), g.period);
    mfp_fixed z, lift;
    if (p < MFP_FIXED_ONE / 2) {
      mfp_fixed s = p * 2;  // 0..1 through stance
      z = stride / 2 - mul(stride, s);
      lift = 0;
    } else {
      mfp_fixed s = (p - MFP_FIXED_ONE / 2) * 2;  // 0..1 through swing
      z = -stride / 2 + mul(stride, s);
      lift = mul(mul(4 * g.lift, s), MFP_FIXED_ONE - s);  // parabola, apex at mid-swing
    }
    mfp_limb_pose &pose = in->limbs[side];
    const mfp_fixed x = side == 0 ? -g.hip_width : g.hip_width;
    // The animation's stance ankle sits 2 cm low, so the foot ray reaches the
    // ground under a flat-footed stance even at rest height.
    pose.foot_position = {root.x + x, root.y + g.foot_height - 1311 + lift, root.z + z};
    pose.foot_rotation = {0, 0, 0, MFP_FIXED_ONE};
    pose.knee_position = {pose.foot_position.x, root.y + 29491 /* 0.45 */ + lift / 2, root.z + z / 2 + 3277};
    pose.hip_position = {pose.foot_position.x, root.y + 58982 /* 0.9 */, root.z};
  }
}

}  // namespace sim

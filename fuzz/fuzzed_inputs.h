// Definitions and frame inputs chosen by the fuzzer: mostly plausible (so that steps get deep
// into placement, planting, the pelvis and the leg solve), sometimes any value at all (so that
// every range check is pushed past its limit).
#ifndef MFP_FUZZ_FUZZED_INPUTS_H
#define MFP_FUZZ_FUZZED_INPUTS_H

#include <cmath>
#include <cstring>

#include "hostile_raycast.h"

namespace fuzz {

// A position: near `near` (within +-2 m), or anywhere within the int32 range.
inline mfp_vec3 position(FuzzedDataProvider &d, const mfp_vec3 &near) {
    if (d.ConsumeIntegralInRange<int>(0, 15) == 0) return {any_fixed(d), any_fixed(d), any_fixed(d)};
    return {saturate(int64_t(near.x) + fixed_in(d, -2, 2)), saturate(int64_t(near.y) + fixed_in(d, -2, 2)),
            saturate(int64_t(near.z) + fixed_in(d, -2, 2))};
}

// A rotation: the identity, a unit-ish quaternion, or four arbitrary components.
inline mfp_quat rotation(FuzzedDataProvider &d) {
    switch (d.ConsumeIntegralInRange<int>(0, 7)) {
        case 0: return {0, 0, 0, MFP_FIXED_ONE};
        case 1: return {any_fixed(d), any_fixed(d), any_fixed(d), any_fixed(d)};
        default: {
            // Components in [-1, 1], scaled so the length is near 1 (the library accepts within 10%).
            mfp_quat q = {fixed_in(d, -1, 1), fixed_in(d, -1, 1), fixed_in(d, -1, 1), fixed_in(d, -1, 1)};
            const double n = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z + double(q.w) * q.w);
            if (n < 1) return {0, 0, 0, MFP_FIXED_ONE};
            const double s = MFP_FIXED_ONE / n;
            return {mfp_fixed(q.x * s), mfp_fixed(q.y * s), mfp_fixed(q.z * s), mfp_fixed(q.w * s)};
        }
    }
}

// One field of a definition changed: to a value in a plausible range, or any int32.
inline void tweak(FuzzedDataProvider &d, mfp_fixed *field, double lo, double hi) {
    *field = d.ConsumeIntegralInRange<int>(0, 7) == 0 ? any_fixed(d) : fixed_in(d, lo, hi);
}

inline void limb_def(FuzzedDataProvider &d, mfp_limb_def *def, int32_t limb) {
    mfp_limb_def_default(def, limb);
    const int changes = d.ConsumeIntegralInRange<int>(0, 6);
    for (int i = 0; i < changes; ++i) {
        switch (d.ConsumeIntegralInRange<int>(0, 27)) {
            case 0: def->plant_foot = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            case 1: tweak(d, &def->disable_plant_distance, -0.1, 1); break;
            case 2: tweak(d, &def->disable_plant_angle, -10, 200); break;
            case 3: def->forward = {fixed_in(d, -1, 1), fixed_in(d, -1, 1), fixed_in(d, -1, 1)}; break;
            case 4: def->up = {fixed_in(d, -1, 1), fixed_in(d, -1, 1), fixed_in(d, -1, 1)}; break;
            case 5: def->ik_hint_offset = {fixed_in(d, -1, 1), fixed_in(d, -1, 1), fixed_in(d, -1, 1)}; break;
            case 6: tweak(d, &def->foot_offset_distance, -0.1, 2); break;
            case 7: tweak(d, &def->foot_length, -0.1, 0.5); break;
            case 8: tweak(d, &def->foot_half_width, -0.1, 0.2); break;
            case 9: tweak(d, &def->foot_height, -0.1, 0.3); break;
            case 10: tweak(d, &def->foot_rotation_limit, -5, 95); break;
            case 11: tweak(d, &def->transition_time, -0.1, 1); break;
            case 12: tweak(d, &def->extra_ray_distance, -0.1, 2); break;
            case 13: def->auto_extra_ray_distance = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            case 14: tweak(d, &def->foot_ground_threshold, -0.1, 1); break;
            case 15: tweak(d, &def->extra_ray_distance_min, -0.1, 1); break;
            case 16: tweak(d, &def->extra_ray_distance_max, -0.1, 3); break;
            case 17: def->debug_rays = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            case 18: def->solve_leg = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            case 19: tweak(d, &def->leg_soften, -0.2, 1.2); break;
            case 20: def->limb = d.ConsumeIntegralInRange<int32_t>(-1, 5); break;
            case 21: tweak(d, &def->foot_radius, -0.02, 0.15); break;
            case 22: tweak(d, &def->height_smoothing_time, -0.1, 1); break;
            case 23: tweak(d, &def->rotation_smoothing_time, -0.1, 1); break;
            case 24: def->sole_on_slope = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            case 25: tweak(d, &def->disable_plant_speed, -0.5, 5); break;
            case 26: def->transition_curve = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            default: def->struct_size += d.ConsumeIntegralInRange<int32_t>(-8, 8); break;
        }
    }
}

inline void pelvis_def(FuzzedDataProvider &d, mfp_pelvis_def *def) {
    mfp_pelvis_def_default(def);
    const int changes = d.ConsumeIntegralInRange<int>(0, 4);
    for (int i = 0; i < changes; ++i) {
        switch (d.ConsumeIntegralInRange<int>(0, 5)) {
            case 0: def->adjust_vertically = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            case 1: def->damp = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            case 2: tweak(d, &def->max_leg_length, -0.1, 2); break;
            case 3: tweak(d, &def->min_leg_length, -0.1, 1.5); break;
            case 4: tweak(d, &def->adjust_speed, -0.5, 5); break;
            default: def->struct_size += d.ConsumeIntegralInRange<int32_t>(-8, 8); break;
        }
    }
}

// A frame: a root walking near the origin and legs hanging under it, every value open to the
// fuzzer; dt usually 1/60 s.
inline void frame_input(FuzzedDataProvider &d, mfp_frame_input *in) {
    std::memset(in, 0, sizeof *in);
    in->struct_size = d.ConsumeIntegralInRange<int>(0, 31) == 0 ? d.ConsumeIntegral<uint32_t>() : sizeof *in;
    in->dt = d.ConsumeBool() ? MFP_FIXED_ONE / 60 : d.ConsumeIntegralInRange<int>(0, 7) == 0 ? any_fixed(d)
                                                                                              : fixed_in(d, 0, 1.2);
    in->root_position = position(d, mfp_vec3{0, MFP_FIXED_ONE, 0});
    in->root_rotation = rotation(d);
    for (mfp_limb_pose &pose : in->limbs) {
        pose.hip_position = position(d, in->root_position);
        pose.knee_position = position(d, pose.hip_position);
        pose.foot_position = position(d, pose.knee_position);
        pose.foot_rotation = rotation(d);
    }
}

}  // namespace fuzz

#endif

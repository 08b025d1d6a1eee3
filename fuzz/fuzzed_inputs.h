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

// A struct_size (mfp.h, "Conventions"): mostly sizeof; else one of the sizes the library accepts
// (from the 2.0 size up to its sizeof, in multiples of 4) or one it must refuse: just below the
// 2.0 size, just past sizeof, not a multiple of 4, 0, or any value at all.
inline uint32_t struct_size(FuzzedDataProvider &d, uint32_t size_2_0, uint32_t size) {
    if (d.ConsumeIntegralInRange<int>(0, 7) != 0) return size;
    switch (d.ConsumeIntegralInRange<int>(0, 6)) {
        case 0: return size_2_0 + 4 * d.ConsumeIntegralInRange<uint32_t>(0, (size - size_2_0) / 4);
        case 1: return size_2_0 - 4 * d.ConsumeIntegralInRange<uint32_t>(1, 4);
        case 2: return size + 4 * d.ConsumeIntegralInRange<uint32_t>(1, 4);
        case 3: return d.ConsumeIntegralInRange<uint32_t>(size_2_0 - 8, size + 8) | 1;
        case 4: return size_2_0 + d.ConsumeIntegralInRange<uint32_t>(1, 3);
        case 5: return 0;
        default: return d.ConsumeIntegral<uint32_t>();
    }
}
inline bool size_accepted(uint32_t struct_size, uint32_t size_2_0, uint32_t size) {
    return struct_size >= size_2_0 && struct_size <= size && struct_size % 4 == 0;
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
            default: def->struct_size = struct_size(d, MFP_SIZE_2_0_LIMB_DEF, sizeof *def); break;
        }
    }
}

// A pelvis: half the time aligning the body (a plausible speed and limit); then a few fields
// changed, each 2.0 field around its documented range (mfp_pelvis_def) and now and then exactly
// at an end of it.
inline void pelvis_def(FuzzedDataProvider &d, mfp_pelvis_def *def) {
    mfp_pelvis_def_default(def);
    if (d.ConsumeBool()) {
        def->align_body = 1;
        def->align_speed = fixed_in(d, 0, 720);
        def->align_limit = fixed_in(d, 0, 90);
    }
    const int changes = d.ConsumeIntegralInRange<int>(0, 5);
    for (int i = 0; i < changes; ++i) {
        switch (d.ConsumeIntegralInRange<int>(0, 11)) {
            case 0: def->adjust_vertically = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            case 1: def->damp = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            case 2: tweak(d, &def->max_leg_length, -0.1, 2); break;
            case 3: tweak(d, &def->min_leg_length, -0.1, 1.5); break;
            case 4: tweak(d, &def->adjust_speed, -0.5, 5); break;
            case 5: tweak(d, &def->max_offset, -0.1, 1); break;
            case 6: tweak(d, &def->damp_time, -0.1, 1); break;
            case 7: def->align_body = d.ConsumeIntegralInRange<int32_t>(-1, 2); break;
            case 8: tweak(d, &def->align_speed, -10, 4000); break;
            case 9: tweak(d, &def->align_limit, -5, 100); break;
            case 10: {  // an end of a 2.0 range, or one raw unit past it
                static const mfp_fixed kEnds[] = {0, MFP_MAX_LENGTH * MFP_FIXED_ONE, 3600 * MFP_FIXED_ONE, 90 * MFP_FIXED_ONE};
                const mfp_fixed end = kEnds[d.ConsumeIntegralInRange<int>(0, 3)] + d.ConsumeIntegralInRange<int32_t>(-1, 1);
                mfp_fixed *fields[] = {&def->max_offset, &def->damp_time, &def->align_speed, &def->align_limit};
                *fields[d.ConsumeIntegralInRange<int>(0, 3)] = end;
                break;
            }
            default: def->struct_size = struct_size(d, MFP_SIZE_2_0_PELVIS_DEF, sizeof *def); break;
        }
    }
}

// A frame: a root walking near the origin and legs hanging under it, every value open to the
// fuzzer; dt usually 1/60 s.
inline void frame_input(FuzzedDataProvider &d, mfp_frame_input *in) {
    std::memset(in, 0, sizeof *in);
    in->struct_size = struct_size(d, MFP_SIZE_2_0_FRAME_INPUT, sizeof *in);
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

// A frame of a character standing on four limbs around `root` (feet 0.4 m behind it, hands 0.4 m
// ahead, 0.15 m to each side, ankles 0.85 m under the hips), every joint jittered a little, so
// that tame hits (HostileRaycast::tame) ground every limb and the contacts' plane tilts the body.
inline void stance_input(FuzzedDataProvider &d, mfp_frame_input *in, const mfp_vec3 &root) {
    std::memset(in, 0, sizeof *in);
    in->struct_size = sizeof *in;
    in->dt = d.ConsumeBool() ? MFP_FIXED_ONE / 60 : fixed_in(d, 0.005, 0.25);
    in->root_position = root;
    in->root_rotation = {0, 0, 0, MFP_FIXED_ONE};
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        const mfp_vec3 hip = {root.x + fixed_in(d, l % 2 ? -0.17 : 0.13, l % 2 ? -0.13 : 0.17), root.y,
                              root.z + fixed_in(d, l < 2 ? -0.45 : 0.35, l < 2 ? -0.35 : 0.45)};
        mfp_limb_pose &p = in->limbs[l];
        p.hip_position = hip;
        p.foot_position = {hip.x + fixed_in(d, -0.1, 0.1), hip.y - fixed_in(d, 0.75, 0.95), hip.z + fixed_in(d, -0.2, 0.2)};
        p.knee_position = {hip.x, (hip.y + p.foot_position.y) / 2, (hip.z + p.foot_position.z) / 2 + MFP_FIXED_ONE / 10};
        p.foot_rotation = {0, 0, 0, MFP_FIXED_ONE};
    }
}

}  // namespace fuzz

#endif

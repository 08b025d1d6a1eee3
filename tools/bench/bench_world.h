// What the benchmarks step: bipeds walking in place on flat ground (a 64-frame gait cycle of the
// FK pose, so plants start and release), with a trivial raycast callback or the reference ground.
#ifndef MFP_BENCH_WORLD_H
#define MFP_BENCH_WORLD_H

#include <cmath>
#include <cstring>
#include <vector>

#include "mfp.h"

namespace bench {

constexpr int kCycle = 64;  // frames in the gait cycle

// The plane y = 0 for rays straight down, as cheaply as a callback can answer: what an engine's
// cached ground query would cost, so the step itself is what is timed.
inline int32_t flat_callback(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *calls) {
    ++*static_cast<long *>(calls);
    for (int32_t i = 0; i < count; ++i) {
        const mfp_ray &r = rays[i];
        mfp_hit &h = hits[i];
        h.hit = r.origin.y >= 0 && r.origin.y <= r.max_distance;
        h.distance = r.origin.y;
        h.point = {r.origin.x, 0, r.origin.z};
        h.normal = {0, MFP_FIXED_ONE, 0};
    }
    return 0;
}

// Frame `frame` of the cycle for a biped at x = offset: each foot lifts 8 cm for half the cycle
// and swings 0.3 m; the root bobs.
inline mfp_frame_input gait_frame(int frame, double offset) {
    mfp_frame_input in;
    std::memset(&in, 0, sizeof in);
    in.struct_size = sizeof in;
    in.dt = MFP_FIXED_ONE / 60;
    const double phase = 2 * M_PI * frame / kCycle;
    in.root_position = {mfp_fixed_from_double(offset), mfp_fixed_from_double(0.95 + 0.02 * std::sin(2 * phase)), 0};
    in.root_rotation.w = MFP_FIXED_ONE;
    for (int side = 0; side < 2; ++side) {
        mfp_limb_pose &p = in.limbs[side];
        const double s = side ? phase + M_PI : phase, x = offset + (side ? 0.1 : -0.1);
        const double lift = std::max(0.0, std::sin(s)) * 0.08, z = 0.15 * std::cos(s);
        p.foot_position = {mfp_fixed_from_double(x), mfp_fixed_from_double(0.09 + lift), mfp_fixed_from_double(z)};
        p.foot_rotation.w = MFP_FIXED_ONE;
        p.knee_position = {mfp_fixed_from_double(x), mfp_fixed_from_double(0.5 + lift / 2), mfp_fixed_from_double(z / 2 + 0.05)};
        p.hip_position = {mfp_fixed_from_double(x), mfp_fixed_from_double(0.95), 0};
    }
    return in;
}

inline std::vector<mfp_frame_input> gait_cycle(double offset = 0) {
    std::vector<mfp_frame_input> frames;
    for (int f = 0; f < kCycle; ++f) frames.push_back(gait_frame(f, offset));
    return frames;
}

// A biped (two feet at their defaults), optionally solving its legs.
inline mfp_character *create_biped(mfp_context *ctx, bool solve_leg) {
    mfp_limb_def limbs[2];
    for (int i = 0; i < 2; ++i) {
        mfp_limb_def_default(&limbs[i], i);
        limbs[i].solve_leg = solve_leg ? 1 : 0;
    }
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.limbs = limbs;
    def.limb_count = 2;
    mfp_character *ch = nullptr;
    mfp_character_create(ctx, &def, &ch);
    return ch;
}

inline mfp_context *create_context(mfp_raycast_fn fn, void *user, const mfp_allocator *allocator = nullptr) {
    mfp_context_def def;
    mfp_context_def_default(&def);
    def.raycast = fn;
    def.raycast_user = user;
    def.allocator = allocator;
    mfp_context *ctx = nullptr;
    mfp_context_create(&def, &ctx);
    return ctx;
}

}  // namespace bench

#endif

// The long soak: a biped with planting, the pelvis and the leg solve on, stepped for a million
// frames through a periodic gait in place (bench_world.h's cycle) on the reference ground. After a
// warm-up the whole system must be exactly periodic: every cycle's outputs and state hashes equal
// the previous cycle's, bit for bit, so nothing drifts (weights, plants, pelvis, held targets).
// Every frame's weights stay within 0..1 and the pelvis offset within the leg's length.
//
//   mfp-soak [FRAMES]     default 1,000,000; exit 0 when it held
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "../../tools/bench/bench_world.h"
#include "../../tools/trace/trace_io.h"

namespace {

int fail(const char *what, long frame) {
    std::printf("mfp-soak: FAILED at frame %ld: %s\n", frame, what);
    return 1;
}

}  // namespace

int main(int argc, char **argv) {
    const long frames = argc > 1 ? std::atol(argv[1]) : 1000000;
    mfp_ground *ground = nullptr;
    mfp_ground_create(nullptr, &ground);
    mfp_ground_add_plane(ground, mfp_vec3{0, 0, 0}, mfp_vec3{0, MFP_FIXED_ONE, 0}, 0);
    mfp_context *ctx = bench::create_context(mfp_ground_raycast, ground);
    mfp_character *ch = bench::create_biped(ctx, true);
    mfp_pelvis_def pelvis;
    mfp_pelvis_def_default(&pelvis);
    // Shorter than the gait's widest stride (hip 0.95 m over an ankle 0.1 m up and 0.15 m ahead), so
    // the pelvis lowers and rises again every step.
    pelvis.adjust_vertically = 1, pelvis.damp = 1, pelvis.max_leg_length = mfp_fixed_from_double(0.86);
    mfp_set_pelvis_def(ch, &pelvis);

    const std::vector<mfp_frame_input> cycle = bench::gait_cycle();
    std::vector<uint64_t> previous(bench::kCycle, 0), current(bench::kCycle, 0);
    const long warm_up = 16 * bench::kCycle;
    long planted = 0, plant_starts = 0;
    mfp_fixed pelvis_low = 0, pelvis_high = 0;
    int32_t was_planted[2] = {0, 0};
    mfp_frame_output out;
    for (long f = 0; f < frames; ++f) {
        std::memset(&out, 0, sizeof out);
        out.struct_size = sizeof out;
        if (mfp_step(ch, &cycle[size_t(f % bench::kCycle)], &out) != MFP_OK) return fail("step failed", f);
        for (int l = 0; l < 2; ++l) {
            const mfp_limb_output &o = out.limbs[l];
            if (o.ik_weight < 0 || o.ik_weight > MFP_FIXED_ONE) return fail("ik_weight outside 0..1", f);
            if (o.plant_weight < 0 || o.plant_weight > MFP_FIXED_ONE) return fail("plant_weight outside 0..1", f);
            const int32_t now_planted = (o.flags & MFP_FLAG_PLANTED) != 0;
            planted += now_planted, plant_starts += now_planted && !was_planted[l], was_planted[l] = now_planted;
        }
        const mfp_fixed y = out.pelvis_offset.y;
        if (y < -pelvis.max_leg_length || y > pelvis.max_leg_length) return fail("pelvis offset beyond the leg", f);
        pelvis_low = y < pelvis_low ? y : pelvis_low, pelvis_high = y > pelvis_high ? y : pelvis_high;
        uint64_t state = 0;
        mfp_state_hash(ch, &state);
        const size_t phase = size_t(f % bench::kCycle);
        current[phase] = trace_output_hash(&out) ^ (state * 0x9E3779B97F4A7C15ull);
        if (phase == bench::kCycle - 1) {
            if (f >= warm_up && current != previous) return fail("a cycle differs from the one before: drift", f);
            previous.swap(current);
        }
    }
    mfp_context_destroy(ctx);
    mfp_ground_destroy(ground);
    // It must have exercised what it claims to: plants made and released every cycle, a moving pelvis.
    if (plant_starts < frames / bench::kCycle) return fail("feet did not plant every cycle", frames);
    if (pelvis_low == pelvis_high) return fail("the pelvis never moved", frames);
    std::printf("mfp-soak: %ld frames, exactly periodic after %ld (no drift); %ld plants, %.0f%% of limb-frames "
                "planted; weights in 0..1; pelvis within %.1f..%.1f mm\n", frames, warm_up, plant_starts,
                100.0 * planted / (2.0 * frames), pelvis_low * 1000.0 / 65536, pelvis_high * 1000.0 / 65536);
    return 0;
}

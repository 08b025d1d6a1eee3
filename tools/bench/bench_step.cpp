// mfp_step on a walking biped: limb-steps per second with a trivial callback, with the reference
// ground, and with the leg solve.
#include <benchmark/benchmark.h>

#include "bench_world.h"

namespace {

void step_biped(benchmark::State &state, mfp_context *ctx, bool solve_leg) {
    mfp_character *ch = bench::create_biped(ctx, solve_leg);
    const std::vector<mfp_frame_input> cycle = bench::gait_cycle();
    mfp_frame_output out;
    std::memset(&out, 0, sizeof out);
    out.struct_size = sizeof out;
    int frame = 0;
    for (auto _ : state) {
        if (mfp_step(ch, &cycle[frame], &out) != MFP_OK) state.SkipWithError("step failed");
        benchmark::DoNotOptimize(out);
        frame = (frame + 1) % bench::kCycle;
    }
    state.counters["limb_steps"] = benchmark::Counter(double(state.iterations()) * 2, benchmark::Counter::kIsRate);
    mfp_context_destroy(ctx);
}

void BM_step_trivial_callback(benchmark::State &state) {
    long calls = 0;
    step_biped(state, bench::create_context(bench::flat_callback, &calls), false);
}
BENCHMARK(BM_step_trivial_callback);

void BM_step_reference_ground(benchmark::State &state) {
    mfp_ground *ground = nullptr;
    mfp_ground_create(nullptr, &ground);
    mfp_ground_add_plane(ground, mfp_vec3{0, 0, 0}, mfp_vec3{0, MFP_FIXED_ONE, 0}, 0);
    step_biped(state, bench::create_context(mfp_ground_raycast, ground), false);
    mfp_ground_destroy(ground);
}
BENCHMARK(BM_step_reference_ground);

void BM_step_leg_solve(benchmark::State &state) {
    long calls = 0;
    step_biped(state, bench::create_context(bench::flat_callback, &calls), true);
}
BENCHMARK(BM_step_leg_solve);

}  // namespace

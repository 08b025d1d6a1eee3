// mfp_step_many over crowds of walking bipeds (1 to 10,000): time per character, and the raycast
// callback count per step (one, whatever the crowd's size).
#include <benchmark/benchmark.h>

#include "bench_world.h"

namespace {

void BM_step_many(benchmark::State &state) {
    const int count = int(state.range(0));
    long calls = 0;
    mfp_context *ctx = bench::create_context(bench::flat_callback, &calls);
    mfp_context_reserve(ctx, count);
    std::vector<mfp_character *> chars;
    // A hundred walkers' gait cycles (each at its own place), shared by the crowd as an engine
    // shares animation clips: 1.6 MB, where one cycle per character was 156 MB at 10,000 and
    // timed the benchmark's own cache misses.
    constexpr int kWalkers = 100;
    std::vector<std::vector<mfp_frame_input>> cycles;
    for (int i = 0; i < count; ++i) {
        chars.push_back(bench::create_biped(ctx, false));
        if (i < kWalkers) cycles.push_back(bench::gait_cycle(0.5 * i));
    }
    std::vector<mfp_frame_input> inputs(static_cast<size_t>(count));
    std::vector<mfp_frame_output> outputs(static_cast<size_t>(count), mfp_frame_output{});
    for (mfp_frame_output &o : outputs) o.struct_size = sizeof o;
    int frame = 0;
    long steps = 0;
    for (auto _ : state) {
        // The engine's side of a frame, filling the poses, is timed too: 244 bytes a character.
        for (int i = 0; i < count; ++i)
            inputs[size_t(i)] = cycles[size_t(i % kWalkers)][size_t((frame + i) % bench::kCycle)];
        if (mfp_step_many(ctx, chars.data(), inputs.data(), outputs.data(), count) != MFP_OK)
            state.SkipWithError("step_many failed");
        benchmark::DoNotOptimize(outputs.data());
        frame = (frame + 1) % bench::kCycle, ++steps;
    }
    state.counters["per_character_ns"] =
        benchmark::Counter(double(state.iterations()) * count, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["callbacks_per_step"] = double(calls) / double(steps > 0 ? steps : 1);
    mfp_context_destroy(ctx);
}
BENCHMARK(BM_step_many)->Arg(1)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace

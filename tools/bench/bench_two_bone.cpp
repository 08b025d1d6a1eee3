// mfp_solve_two_bone on its own: nanoseconds per solve over a set of reachable, bent chains.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "mfp.h"

namespace {

std::vector<mfp_two_bone_input> chains() {
    std::vector<mfp_two_bone_input> out;
    for (int i = 0; i < 256; ++i) {
        const double a = i * 0.1, reach = 0.5 + 0.4 * std::fabs(std::sin(a));
        mfp_two_bone_input in{};
        in.hip = {0, mfp_fixed_from_double(1.0), 0};
        in.knee = {0, mfp_fixed_from_double(0.55), mfp_fixed_from_double(0.08)};
        in.ankle = {0, mfp_fixed_from_double(0.1), 0};
        in.target = {mfp_fixed_from_double(0.2 * std::cos(a)), mfp_fixed_from_double(1.0 - reach), mfp_fixed_from_double(0.1 * std::sin(a))};
        in.hint = {0, mfp_fixed_from_double(0.5), mfp_fixed_from_double(1.0)};
        in.soften = i % 2 ? MFP_FIXED_ONE / 2 : 0;
        out.push_back(in);
    }
    return out;
}

void BM_solve_two_bone(benchmark::State &state) {
    const std::vector<mfp_two_bone_input> inputs = chains();
    mfp_two_bone_output out;
    size_t i = 0;
    for (auto _ : state) {
        if (mfp_solve_two_bone(&inputs[i], &out) != MFP_OK) state.SkipWithError("solve failed");
        benchmark::DoNotOptimize(out);
        i = (i + 1) & 255;
    }
}
BENCHMARK(BM_solve_two_bone);

}  // namespace

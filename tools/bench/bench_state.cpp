// Rollback's per-frame costs: mfp_save_state, mfp_load_state (of the character's own state, as a
// rollback loads it: the same definitions) and mfp_state_hash, for a biped (two feet at their
// defaults) and a quadruped (four limbs at theirs), each walked some frames so that its plants
// and weights are not the initial ones. BM_memcpy_state copies a biped's state size of bytes:
// the yardstick (a save cannot be cheaper than writing its bytes). Each reports ns per call, and
// the fastest repetition ("_min") beside the usual aggregates.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "bench_world.h"

namespace {

constexpr int kWalkedFrames = 100;  // past the first plants and releases

// A quadruped's pose: the biped's gait for the feet (limbs 0, 1) and again, half a cycle later and
// 0.8 m ahead, for the hands (limbs 2, 3).
mfp_frame_input quadruped_frame(int frame) {
    mfp_frame_input in = bench::gait_frame(frame, 0);
    const mfp_frame_input front = bench::gait_frame(frame + bench::kCycle / 2, 0);
    for (int side = 0; side < 2; ++side) {
        mfp_limb_pose p = front.limbs[side];
        p.foot_position.z += MFP_FIXED_ONE * 4 / 5;
        p.knee_position.z += MFP_FIXED_ONE * 4 / 5;
        p.hip_position.z += MFP_FIXED_ONE * 4 / 5;
        in.limbs[2 + side] = p;
    }
    return in;
}

mfp_character *create_quadruped(mfp_context *ctx) {
    mfp_limb_def limbs[MFP_LIMB_COUNT];
    for (int i = 0; i < MFP_LIMB_COUNT; ++i) mfp_limb_def_default(&limbs[i], i);
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.limbs = limbs;
    def.limb_count = MFP_LIMB_COUNT;
    mfp_character *ch = nullptr;
    mfp_character_create(ctx, &def, &ch);
    return ch;
}

// A context with one character of `limbs` limbs (2 or 4), walked kWalkedFrames frames.
struct Walked {
    long calls = 0;
    mfp_context *ctx;
    mfp_character *ch;
    explicit Walked(int limbs) : ctx(bench::create_context(bench::flat_callback, &calls)) {
        ch = limbs == 2 ? bench::create_biped(ctx, false) : create_quadruped(ctx);
        mfp_frame_output out;
        std::memset(&out, 0, sizeof out);
        out.struct_size = sizeof out;
        for (int f = 0; f < kWalkedFrames; ++f) {
            const mfp_frame_input in = limbs == 2 ? bench::gait_frame(f, 0) : quadruped_frame(f);
            mfp_step(ch, &in, &out);
        }
    }
    ~Walked() { mfp_context_destroy(ctx); }
    size_t save(uint8_t *buffer) const {
        size_t written = 0;
        mfp_save_state(ch, buffer, MFP_STATE_MAX_SIZE, &written);
        return written;
    }
};

// Times call(character, buffer, size) on a walked character of `limbs` limbs, buffer holding
// its saved state of size bytes; call returns an mfp_status.
template <class Call>
void time_calls(benchmark::State &state, int limbs, Call call) {
    Walked w(limbs);
    uint8_t buffer[MFP_STATE_MAX_SIZE];
    const size_t size = w.save(buffer);
    for (auto _ : state) {
        if (call(w.ch, buffer, size) != MFP_OK) state.SkipWithError("call failed");
        benchmark::DoNotOptimize(buffer);
        benchmark::ClobberMemory();
    }
    state.counters["bytes"] = double(size);
    state.counters["ns_per_call"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

mfp_status save_state(mfp_character *ch, uint8_t *buffer, size_t) {
    size_t written = 0;
    return mfp_save_state(ch, buffer, MFP_STATE_MAX_SIZE, &written);
}
mfp_status load_state(mfp_character *ch, uint8_t *buffer, size_t size) { return mfp_load_state(ch, buffer, size); }
mfp_status state_hash(mfp_character *ch, uint8_t *, size_t) {
    uint64_t hash = 0;
    const mfp_status status = mfp_state_hash(ch, &hash);
    benchmark::DoNotOptimize(hash);
    return status;
}
// The yardstick: the state's bytes copied to another buffer.
mfp_status memcpy_state(mfp_character *, uint8_t *buffer, size_t size) {
    uint8_t copy[MFP_STATE_MAX_SIZE];
    std::memcpy(copy, buffer, size);
    benchmark::DoNotOptimize(copy);
    return MFP_OK;
}

void BM_memcpy_state(benchmark::State &state) { time_calls(state, 2, memcpy_state); }
void BM_save_state(benchmark::State &state) { time_calls(state, 2, save_state); }
void BM_load_state(benchmark::State &state) { time_calls(state, 2, load_state); }
void BM_state_hash(benchmark::State &state) { time_calls(state, 2, state_hash); }
void BM_save_state_quadruped(benchmark::State &state) { time_calls(state, 4, save_state); }
void BM_load_state_quadruped(benchmark::State &state) { time_calls(state, 4, load_state); }
void BM_state_hash_quadruped(benchmark::State &state) { time_calls(state, 4, state_hash); }

double fastest(const std::vector<double> &v) { return v.empty() ? 0 : *std::min_element(v.begin(), v.end()); }

#define STATE_BENCHMARK(name) BENCHMARK(name)->ComputeStatistics("min", fastest)
STATE_BENCHMARK(BM_memcpy_state);
STATE_BENCHMARK(BM_save_state);
STATE_BENCHMARK(BM_load_state);
STATE_BENCHMARK(BM_state_hash);
STATE_BENCHMARK(BM_save_state_quadruped);
STATE_BENCHMARK(BM_load_state_quadruped);
STATE_BENCHMARK(BM_state_hash_quadruped);

}  // namespace

// The float baseline: the same walking biped and two-bone chains through the float GLM oracle
// (tests/oracle: mfp's algorithm step for step in glm::vec3/glm::quat), what a user's float code
// would cost. bench_main.cpp prints each fixed-point figure over its float twin.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench_world.h"
#include "oracle/oracle.h"

namespace {

// The flat callback's float twin: the plane y = 0 for rays straight down.
struct FlatRaycast {
    void operator()(const oracle::Ray<float> *rays, oracle::Hit<float> *hits, int count) const {
        for (int i = 0; i < count; ++i) {
            const oracle::Ray<float> &r = rays[i];
            oracle::Hit<float> &h = hits[i];
            h.hit = r.origin.y >= 0 && r.origin.y <= r.max_distance;
            h.distance = r.origin.y;
            h.point = glm::vec3(r.origin.x, 0, r.origin.z);
            h.normal = glm::vec3(0, 1, 0);
        }
    }
};

// The reference ground's float twin: a general ray-plane intersection against the same plane
// (through the origin, normal +y), as a float engine's query of one plane would do it.
struct PlaneRaycast {
    glm::vec3 point{0, 0, 0}, normal{0, 1, 0};
    void operator()(const oracle::Ray<float> *rays, oracle::Hit<float> *hits, int count) const {
        for (int i = 0; i < count; ++i) {
            const oracle::Ray<float> &r = rays[i];
            oracle::Hit<float> &h = hits[i];
            const float facing = glm::dot(r.direction, normal);
            const float t = facing < 0 ? glm::dot(point - r.origin, normal) / facing : -1;
            h.hit = t >= 0 && t <= r.max_distance;
            h.distance = h.hit ? t : 0;
            h.point = r.origin + r.direction * h.distance;
            h.normal = normal;
        }
    }
};

template <class Raycast>
void float_step_biped(benchmark::State &state, bool solve_leg, const Raycast &raycast) {
    mfp_limb_def limbs[2];
    for (int i = 0; i < 2; ++i) mfp_limb_def_default(&limbs[i], i), limbs[i].solve_leg = solve_leg ? 1 : 0;
    mfp_pelvis_def pelvis;
    mfp_pelvis_def_default(&pelvis);
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.limbs = limbs, def.limb_count = 2, def.pelvis = &pelvis;
    oracle::Character<float> ch(def);
    std::vector<oracle::Input<float>> cycle;
    for (const mfp_frame_input &in : bench::gait_cycle()) cycle.push_back(oracle::to_input<float>(in));
    oracle::Output<float> out;
    int frame = 0;
    for (auto _ : state) {
        ch.step(cycle[size_t(frame)], raycast, &out);
        benchmark::DoNotOptimize(out);
        frame = (frame + 1) % bench::kCycle;
    }
    state.counters["limb_steps"] = benchmark::Counter(double(state.iterations()) * 2, benchmark::Counter::kIsRate);
}

void BM_float_step_trivial_callback(benchmark::State &state) { float_step_biped(state, false, FlatRaycast()); }
BENCHMARK(BM_float_step_trivial_callback);

void BM_float_step_reference_ground(benchmark::State &state) { float_step_biped(state, false, PlaneRaycast()); }
BENCHMARK(BM_float_step_reference_ground);

void BM_float_step_leg_solve(benchmark::State &state) { float_step_biped(state, true, FlatRaycast()); }
BENCHMARK(BM_float_step_leg_solve);

// The float twin frame to frame, as a float library would write it (the target's yardstick), or
// (by_turns) with the library's own formulation of the deltas (core/two_bone.cpp).
template <bool by_turns>
void float_solve_two_bone(benchmark::State &state) {
    std::vector<oracle::TwoBoneInput<float>> inputs;
    for (int i = 0; i < 256; ++i) {
        const float a = i * 0.1f, reach = 0.5f + 0.4f * std::fabs(std::sin(a));
        inputs.push_back({glm::vec3(0, 1, 0), glm::vec3(0, 0.55f, 0.08f), glm::vec3(0, 0.1f, 0),
                          glm::vec3(0.2f * std::cos(a), 1 - reach, 0.1f * std::sin(a)), glm::vec3(0, 0.5f, 1),
                          i % 2 ? 0.5f : 0.0f});
    }
    oracle::TwoBoneOutput<float> out;
    size_t i = 0;
    for (auto _ : state) {
        oracle::solve_two_bone<float, by_turns>(inputs[i], &out);
        benchmark::DoNotOptimize(out);
        i = (i + 1) & 255;
    }
}

void BM_float_solve_two_bone(benchmark::State &state) { float_solve_two_bone<false>(state); }
BENCHMARK(BM_float_solve_two_bone);

void BM_float_solve_two_bone_by_turns(benchmark::State &state) { float_solve_two_bone<true>(state); }
BENCHMARK(BM_float_solve_two_bone_by_turns);

}  // namespace

// mfp_step_many_parallel over the walking biped crowd of bench_many.cpp (trivial callback), on 1
// and 2 threads of a small thread pool, against mfp_step_many (threads 0); the two-phase parallel
// forms with the engine casting on the same threads. Throughput is
// items_per_second (characters per second, wall-clock time: the work runs on several threads).
// BM_step_many_apart is the yardstick (what the machine gives 2 threads that share nothing),
// BM_step_parallel_serial_part what stays on the calling thread.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "bench_world.h"

namespace {

// Waiting for another thread: pause first (the other is about to be done), then yield.
inline void relax(int spin) {
    if (spin >= 2000) return std::this_thread::yield();
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// A parallel-for over std::thread workers, the calling thread working too: each call gives
// thread t the t-th of `threads` equal ranges of [0, count), so a character's data stays on one
// core from pass to pass and frame to frame (as a static or affinity partitioner keeps it), then
// waits for the workers. Workers keep looking for a while between calls (a step makes three in
// quick succession) before they sleep.
class Pool {
public:
    explicit Pool(int threads) : threads_(threads) {
        for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
    }
    ~Pool() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
            generation_.fetch_add(1, std::memory_order_release);
        }
        wake_.notify_all();
        for (std::thread &w : workers_) w.join();
    }
    Pool(const Pool &) = delete;
    Pool &operator=(const Pool &) = delete;

    // excerpt: parallel_for
    // An mfp_parallel_for_fn, user the Pool: returns once every range has run.
    static int32_t parallel_for(mfp_job_fn run, void *job, int32_t count, void *user) {
        static_cast<Pool *>(user)->run(run, job, count);
        return 0;
    }

    // Wakes the workers for their ranges of [0, count), runs its own, then waits for theirs.
    void run(mfp_job_fn fn, void *job, int32_t count) {
        fn_ = fn, job_ = job, count_ = count;
        busy_.store(int(workers_.size()), std::memory_order_relaxed);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            generation_.fetch_add(1, std::memory_order_release);  // what wakes them
        }
        if (!workers_.empty()) wake_.notify_all();
        run_range(0);
        for (int spin = 0; busy_.load(std::memory_order_acquire) != 0; ++spin) relax(spin);
    }
    // excerpt end

private:
    void run_range(int t) {
        const int32_t first = int32_t(int64_t(count_) * t / threads_);
        const int32_t end = int32_t(int64_t(count_) * (t + 1) / threads_);
        if (end > first) fn_(job_, first, end - first);
    }
    void work(int t) {
        uint64_t seen = 0;
        for (;;) {
            uint64_t now = generation_.load(std::memory_order_acquire);
            for (int spin = 0; now == seen && spin < 6000; ++spin) {
                relax(spin);
                now = generation_.load(std::memory_order_acquire);
            }
            if (now == seen) {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
                now = generation_.load(std::memory_order_acquire);
            }
            seen = now;
            if (stop_) return;
            run_range(t);
            busy_.fetch_sub(1, std::memory_order_release);
        }
    }

    const int threads_;
    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::atomic<uint64_t> generation_{0};  // one more per call (and at the end)
    bool stop_ = false;
    // The call in progress (written before generation_ moves on, read after).
    mfp_job_fn fn_ = nullptr;
    void *job_ = nullptr;
    int32_t count_ = 0;
    std::atomic<int> busy_{0};  // workers still in the call
};

// The crowd of bench_many.cpp: bipeds sharing a hundred gait cycles, each at its own phase.
struct Crowd {
    static constexpr int kWalkers = 100;
    long calls = 0;
    mfp_context *ctx = nullptr;
    std::vector<mfp_character *> chars;
    std::vector<std::vector<mfp_frame_input>> cycles;
    std::vector<mfp_frame_input> inputs;
    std::vector<mfp_frame_output> outputs;
    int frame = 0;

    // The clips first, as an engine loads them before it spawns characters: made between the
    // first hundred characters, they spread those over 1.6 MB, and the thread that steps them
    // ran 5% slower.
    explicit Crowd(int count) : inputs(size_t(count)), outputs(size_t(count), mfp_frame_output{}) {
        for (int i = 0; i < kWalkers; ++i) cycles.push_back(bench::gait_cycle(0.5 * i));
        ctx = bench::create_context(bench::flat_callback, &calls);
        mfp_context_reserve(ctx, count);
        chars.reserve(size_t(count));
        for (int i = 0; i < count; ++i) chars.push_back(bench::create_biped(ctx, false));
        for (mfp_frame_output &o : outputs) o.struct_size = sizeof o;
    }
    ~Crowd() { mfp_context_destroy(ctx); }
    int32_t count() const { return int32_t(chars.size()); }

    // The engine's animation job, filling characters [first, first + n) of this frame's poses.
    static void fill(void *crowd, int32_t first, int32_t n) {
        Crowd &c = *static_cast<Crowd *>(crowd);
        for (int32_t i = first; i < first + n; ++i)
            c.inputs[size_t(i)] = c.cycles[size_t(i % kWalkers)][size_t((c.frame + i) % bench::kCycle)];
    }
};

// threads 0: mfp_step_many; 1 or 2: mfp_step_many_parallel on a pool of that many threads, which
// fills the poses too (an engine's animation job runs on its job system as well).
void BM_step_parallel(benchmark::State &state) {
    const int threads = int(state.range(1));
    Crowd crowd(int(state.range(0)));
    Pool pool(std::max(threads, 1));
    long steps = 0;
    for (auto _ : state) {
        mfp_status s;
        if (threads == 0) {
            Crowd::fill(&crowd, 0, crowd.count());
            s = mfp_step_many(crowd.ctx, crowd.chars.data(), crowd.inputs.data(), crowd.outputs.data(), crowd.count());
        } else {
            pool.run(&Crowd::fill, &crowd, crowd.count());
            // excerpt: step
            s = mfp_step_many_parallel(crowd.ctx, crowd.chars.data(), crowd.inputs.data(), crowd.outputs.data(),
                                       crowd.count(), &Pool::parallel_for, &pool);
            // excerpt end
        }
        if (s != MFP_OK) state.SkipWithError("step failed");
        benchmark::DoNotOptimize(crowd.outputs.data());
        crowd.frame = (crowd.frame + 1) % bench::kCycle, ++steps;
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * crowd.count());
    state.counters["callbacks_per_step"] = double(crowd.calls) / double(steps > 0 ? steps : 1);
}
BENCHMARK(BM_step_parallel)
    ->ArgNames({"characters", "threads"})
    ->ArgsProduct({{1, 100, 1000, 10000}, {0, 1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

// The two-phase forms with the engine casting the rays itself, on its job system: between
// mfp_step_begin_parallel and mfp_step_end_parallel each thread casts the rays of the characters
// it built (the pool gives a thread the same characters in every call, and a ray's `character`
// says whose it is), so rays and hits stay in the cache of the core that uses them. threads 0:
// mfp_step_begin and mfp_step_end, the cast between them on the calling thread.
struct CastJob {
    const mfp_ray *rays;
    mfp_hit *hits;
    int32_t ray_count;
};

// excerpt: cast_characters
// The engine's ray-cast job over characters [first, first + n): the step's rays are in
// character order.
void cast_characters(void *job, int32_t first, int32_t n) {
    const CastJob &j = *static_cast<const CastJob *>(job);
    const auto before = [](const mfp_ray &r, int32_t character) { return r.character < character; };
    const mfp_ray *begin = std::lower_bound(j.rays, j.rays + j.ray_count, first, before);
    const mfp_ray *end = std::lower_bound(begin, j.rays + j.ray_count, first + n, before);
    static thread_local long casts;
    bench::flat_callback(begin, j.hits + (begin - j.rays), int32_t(end - begin), &casts);
}
// excerpt end

void BM_step_two_phase_parallel(benchmark::State &state) {
    const int threads = int(state.range(1));
    Crowd crowd(int(state.range(0)));
    Pool pool(std::max(threads, 1));
    std::vector<mfp_ray> rays(size_t(crowd.count()) * MFP_LIMB_COUNT * 6);
    std::vector<mfp_hit> hits(rays.size(), mfp_hit{});
    const int32_t capacity = int32_t(rays.size());
    for (auto _ : state) {
        int32_t ray_count = 0;
        mfp_status s;
        if (threads == 0) {
            Crowd::fill(&crowd, 0, crowd.count());
            s = mfp_step_begin(crowd.ctx, crowd.chars.data(), crowd.inputs.data(), crowd.count(), rays.data(), capacity,
                               &ray_count);
            if (s == MFP_OK) bench::flat_callback(rays.data(), hits.data(), ray_count, &crowd.calls);
            if (s == MFP_OK) s = mfp_step_end(crowd.ctx, hits.data(), ray_count, crowd.outputs.data());
        } else {
            pool.run(&Crowd::fill, &crowd, crowd.count());
            // excerpt: two_phase
            s = mfp_step_begin_parallel(crowd.ctx, crowd.chars.data(), crowd.inputs.data(), crowd.count(),
                                        rays.data(), capacity, &ray_count, &Pool::parallel_for, &pool);
            CastJob cast = {rays.data(), hits.data(), ray_count};
            if (s == MFP_OK) pool.run(&cast_characters, &cast, crowd.count());
            if (s == MFP_OK)
                s = mfp_step_end_parallel(crowd.ctx, hits.data(), ray_count, crowd.outputs.data(), &Pool::parallel_for,
                                          &pool);
            // excerpt end
        }
        if (s != MFP_OK) state.SkipWithError("step failed");
        benchmark::DoNotOptimize(crowd.outputs.data());
        crowd.frame = (crowd.frame + 1) % bench::kCycle;
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * crowd.count());
}
BENCHMARK(BM_step_two_phase_parallel)
    ->ArgNames({"characters", "threads"})
    ->ArgsProduct({{1, 100, 1000, 10000}, {0, 1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

// The yardstick: `threads` crowds of `characters`, each on its own context, stepped by
// mfp_step_many on threads of their own at once (nothing shared): the throughput this machine
// gives that many threads at the moment, for the ratios of BM_step_parallel to be read against.
void BM_step_many_apart(benchmark::State &state) {
    const int threads = int(state.range(1));
    std::vector<std::unique_ptr<Crowd>> crowds;
    for (int t = 0; t < threads; ++t) crowds.push_back(std::make_unique<Crowd>(int(state.range(0))));
    Pool pool(threads);
    const auto step_own = [](void *all, int32_t first, int32_t n) {
        for (int32_t t = first; t < first + n; ++t) {
            Crowd &c = *(*static_cast<std::vector<std::unique_ptr<Crowd>> *>(all))[size_t(t)];
            Crowd::fill(&c, 0, c.count());
            mfp_step_many(c.ctx, c.chars.data(), c.inputs.data(), c.outputs.data(), c.count());
            c.frame = (c.frame + 1) % bench::kCycle;
        }
    };
    for (auto _ : state) pool.run(step_own, &crowds, threads);
    state.SetItemsProcessed(int64_t(state.iterations()) * threads * state.range(0));
}
BENCHMARK(BM_step_many_apart)
    ->ArgNames({"characters", "threads"})
    ->ArgsProduct({{1000, 10000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

// What stays on the calling thread of a step (and bounds the speed-up): the trivial callback over
// a step's rays and the pool's three hand-offs (of passes that do nothing, on the threads given).
// Not included: reading the first pass's verdicts and ray counts, two int32_t per character.
void BM_step_parallel_serial_part(benchmark::State &state) {
    Crowd crowd(int(state.range(0)));
    Pool pool(int(state.range(1)));
    for (; crowd.frame < bench::kCycle / 2; ++crowd.frame) {  // into the gait: feet planted, as timed above
        Crowd::fill(&crowd, 0, crowd.count());
        mfp_step_many(crowd.ctx, crowd.chars.data(), crowd.inputs.data(), crowd.outputs.data(), crowd.count());
    }
    std::vector<mfp_ray> rays(size_t(crowd.count()) * 12);
    std::vector<mfp_hit> hits(rays.size());
    int32_t ray_count = 0;
    mfp_step_begin(crowd.ctx, crowd.chars.data(), crowd.inputs.data(), crowd.count(), rays.data(),
                   int32_t(rays.size()), &ray_count);
    mfp_step_cancel(crowd.ctx);
    for (auto _ : state) {
        bench::flat_callback(rays.data(), hits.data(), ray_count, &crowd.calls);
        for (int pass = 0; pass < 3; ++pass) pool.run([](void *, int32_t, int32_t) {}, nullptr, crowd.count());
        benchmark::DoNotOptimize(hits.data());
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * crowd.count());
    state.counters["rays_per_step"] = ray_count;
}
BENCHMARK(BM_step_parallel_serial_part)
    ->ArgNames({"characters", "threads"})
    ->ArgsProduct({{1000, 10000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace

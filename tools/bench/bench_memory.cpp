// Bytes of memory per biped, measured through a counting allocator: everything the library
// allocates for a context holding n bipeds (characters, their scratch), divided by n; and what
// a biped keeps between steps (the character alone: its handle, state and definitions), with the
// context's scratch reserved for all n first.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "bench_world.h"

namespace {

struct Counting {
    size_t live = 0, peak = 0;
};
void *counting_alloc(size_t size, size_t align, void *user) {
    Counting *c = static_cast<Counting *>(user);
    c->live += size;
    if (c->live > c->peak) c->peak = c->live;
    return std::aligned_alloc(align, (size + align - 1) / align * align);
}
void counting_free(void *p, size_t size, void *user) {
    static_cast<Counting *>(user)->live -= size;
    std::free(p);
}

void BM_memory_per_biped(benchmark::State &state) {
    const int count = int(state.range(0));
    size_t empty = 0, full = 0, reserved = 0, kept = 0;
    for (auto _ : state) {
        Counting c;
        const mfp_allocator allocator = {counting_alloc, counting_free, &c};
        long calls = 0;
        mfp_context *ctx = bench::create_context(bench::flat_callback, &calls, &allocator);
        empty = c.live;
        for (int i = 0; i < count; ++i) bench::create_biped(ctx, false);
        full = c.live;
        mfp_context_destroy(ctx);

        Counting k;
        const mfp_allocator keeping = {counting_alloc, counting_free, &k};
        ctx = bench::create_context(bench::flat_callback, &calls, &keeping);
        if (mfp_context_reserve(ctx, count) != MFP_OK) state.SkipWithError("reserve failed");
        reserved = k.live;
        for (int i = 0; i < count; ++i) bench::create_biped(ctx, false);
        kept = k.live - reserved;
        mfp_context_destroy(ctx);
    }
    state.counters["bytes_per_biped"] = double(full - empty) / count;
    state.counters["kept_bytes_per_biped"] = double(kept) / count;
    state.counters["context_bytes"] = double(empty);
}
BENCHMARK(BM_memory_per_biped)->Arg(1)->Arg(100)->Iterations(3);

}  // namespace

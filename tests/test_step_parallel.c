/* The parallel forms of stepping (mfp.h: mfp_step_many_parallel, mfp_step_begin_parallel,
   mfp_step_end_parallel): bit-identical to the serial forms for every split of the work, in any
   order, on real threads; a parallel-for that fails, skips, repeats or overruns work changes
   nothing but the time taken; bad arguments get the serial forms' statuses.

   The crowd is tests/support's walkers (2, 3 and 4 limbs, planting, solve_leg, soften, debug
   rays, automatic extra rays, the pelvis on every other one) with align_body on every third, over
   the crowd's flat stretch, slope and step. Each split steps its own twin of it, frame after
   frame, and every output, state hash, debug ray and ray count is held to a twin stepped by the
   serial form. The comparison is shown to be able to fail: a 1 cm change in one pose, a character
   stepped twice and one left out are each seen.

   The threaded splits run on POSIX threads (winpthreads on Windows). The WebAssembly build is
   single-threaded: there they run their ranges in the same random order on the calling thread. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#if !defined(__EMSCRIPTEN__)
#include <pthread.h>
#define HAVE_THREADS 1
#endif

#include "mfp.h"
#include "test_crowd.h"
#include "test_scene.h"

#define CROWD 23 /* prime: no chunk size above 1 divides it */
#define FRAMES 150
#define MAX_RAYS (MAX_CROWD * MFP_LIMB_COUNT * 6)
#define MAX_RANGES 64
#define THREADS 3

/* ------------------------------------------------------------ parallel-fors */

/* How a test's parallel-for hands out a pass. */
enum split_kind {
    SPLIT_CHUNKS,        /* ranges of `chunk` items, in order, on the calling thread */
    SPLIT_THREADS,       /* random ranges in a random order, taken by THREADS threads */
    SPLIT_FAILS,         /* runs nothing, returns 1 */
    SPLIT_HALF_FAILS,    /* runs the first half, returns 1 */
    SPLIT_SKIPS,         /* chunks of 3, every third one left out, returns 0 */
    SPLIT_TWICE,         /* the whole range, twice, returns 0 */
    SPLIT_OVERLAPS,      /* [0, n/2 + 3) and [n/2 - 3, n), returns 0 */
    SPLIT_OUT_OF_BOUNDS, /* ranges past either end, negative counts, then [1, n - 1); returns 0 */
    SPLIT_THREADS_TWICE  /* THREADS threads each run the whole range at once */
};

typedef struct splitter {
    int kind;
    int32_t chunk;   /* SPLIT_CHUNKS */
    uint32_t seed;   /* SPLIT_THREADS: the xorshift state, moved on by every call */
    int calls;       /* parallel-for calls */
} splitter;

static uint32_t next_random(uint32_t *s) {
    *s ^= *s << 13, *s ^= *s >> 17, *s ^= *s << 5;
    return *s;
}

typedef struct range {
    int32_t first, count;
} range;

/* The ranges a thread takes, in order, from a shared list. The threads meet at a gate before
   they start, and take ranges by relaxed atomic increments (GNU builtins: the C99 tests have no
   <stdatomic.h>), so nothing orders one thread's ranges before another's and ThreadSanitizer
   sees every pair of them as concurrent. */
typedef struct range_queue {
    mfp_job_fn run;
    void *job;
    const range *ranges;
    int count, next;
    int whole;   /* SPLIT_THREADS_TWICE: every thread runs [0, whole) instead */
    int arrived; /* threads at the gate */
} range_queue;

static void *drain(void *queue) {
    range_queue *q = queue;
    __atomic_fetch_add(&q->arrived, 1, __ATOMIC_RELAXED);
    while (__atomic_load_n(&q->arrived, __ATOMIC_RELAXED) < THREADS) continue;
    if (q->whole > 0) {
        q->run(q->job, 0, q->whole);
        return NULL;
    }
    for (int r; (r = __atomic_fetch_add(&q->next, 1, __ATOMIC_RELAXED)) < q->count;)
        q->run(q->job, q->ranges[r].first, q->ranges[r].count);
    return NULL;
}

/* THREADS threads drain q at once (one after the other without threads). */
static void drain_on_threads(range_queue *q) {
#if HAVE_THREADS
    pthread_t threads[THREADS];
    for (int t = 0; t < THREADS; ++t) assert_int_equal(pthread_create(&threads[t], NULL, drain, q), 0);
    for (int t = 0; t < THREADS; ++t) assert_int_equal(pthread_join(threads[t], NULL), 0);
#else
    q->arrived = THREADS - 1;  /* no gate to wait at */
    for (int t = 0; t < THREADS; ++t) drain(q);
#endif
}

/* [0, count) cut at random into at most MAX_RANGES ranges, shuffled. */
static int random_ranges(uint32_t *seed, int32_t count, range *out) {
    int n = 0;
    for (int32_t first = 0; first < count; ++n) {
        const int32_t left = count - first, most = left / 3 > 0 ? left / 3 : 1;
        const int32_t size = n == MAX_RANGES - 1 ? left : 1 + (int32_t)(next_random(seed) % (uint32_t)most);
        out[n].first = first, out[n].count = size;
        first += size;
    }
    for (int i = n - 1; i > 0; --i) {
        const int j = (int)(next_random(seed) % (uint32_t)(i + 1));
        const range t = out[i];
        out[i] = out[j], out[j] = t;
    }
    return n;
}

/* Runs [first, first + count) in chunks of `chunk`, leaving out every `skip`-th chunk (0: none). */
static void run_chunks(mfp_job_fn run, void *job, int32_t first, int32_t count, int32_t chunk, int skip) {
    int k = 0;
    for (int32_t at = first; at < first + count; at += chunk, ++k) {
        if (skip > 0 && k % skip == skip - 1) continue;
        run(job, at, first + count - at < chunk ? first + count - at : chunk);
    }
}

/* The mfp_parallel_for_fn of every test, user a splitter. */
static int32_t split(mfp_job_fn run, void *job, int32_t count, void *user) {
    splitter *s = user;
    ++s->calls;
    range ranges[MAX_RANGES];
    range_queue q = {.run = run, .job = job, .ranges = ranges};
    switch (s->kind) {
        case SPLIT_CHUNKS: run_chunks(run, job, 0, count, s->chunk, 0); return 0;
        case SPLIT_THREADS:
            q.count = random_ranges(&s->seed, count, ranges);
            drain_on_threads(&q);
            return 0;
        case SPLIT_FAILS: return 1;
        case SPLIT_HALF_FAILS: run_chunks(run, job, 0, count / 2, 2, 0); return 1;
        case SPLIT_SKIPS: run_chunks(run, job, 0, count, 3, 3); return 0;
        case SPLIT_TWICE: run(job, 0, count), run(job, 0, count); return 0;
        case SPLIT_OVERLAPS:
            run(job, 0, count / 2 + 3 < count ? count / 2 + 3 : count);
            run(job, count / 2 - 3 > 0 ? count / 2 - 3 : 0, count - (count / 2 - 3 > 0 ? count / 2 - 3 : 0));
            return 0;
        case SPLIT_OUT_OF_BOUNDS:
            run(job, -3, 5), run(job, count - 2, 10), run(job, 0, -1), run(job, INT32_MAX, 1);
            run(job, INT32_MIN, INT32_MAX), run(job, count, 1), run(job, 1, INT32_MAX);
            if (count > 2) run(job, 1, count - 2);
            return 0;
        default:
            q.whole = count;
            drain_on_threads(&q);
            return 0;
    }
}

static splitter chunks_of(int32_t chunk) {
    splitter s = {SPLIT_CHUNKS, chunk, 0, 0};
    return s;
}
static splitter of_kind(int kind, uint32_t seed) {
    splitter s = {kind, 1, seed, 0};
    return s;
}

/* -------------------------------------------------------------- the crowds */

static mfp_frame_input g_inputs[MAX_CROWD];
static mfp_ray g_rays[2][MAX_RAYS];
static mfp_hit g_hits[MAX_RAYS];

/* count walkers, with align_body on every four-limbed one (every third, from the third) and on
   every other three-limbed one. */
static void varied_crowd(crowd *c, int count) {
    crowd_open(c, count, NULL);
    for (int i = 0; i < count; ++i) {
        if (i % 3 != 2 && i % 6 != 1) continue;
        mfp_pelvis_def p;
        p.struct_size = sizeof p;
        assert_int_equal(mfp_get_pelvis_def(c->chars[i], &p), MFP_OK);
        p.align_body = 1;
        assert_int_equal(mfp_set_pelvis_def(c->chars[i], &p), MFP_OK);
    }
}

/* Two alike crowds of CROWD, to step one way and the other; and their end. */
static void open_twins(crowd *a, crowd *b) {
    varied_crowd(a, CROWD);
    varied_crowd(b, CROWD);
}
static void close_twins(crowd *a, crowd *b) {
    mfp_context_destroy(a->ctx);
    mfp_context_destroy(b->ctx);
}

static void frame_inputs(int count, int frame) {
    for (int i = 0; i < count; ++i) g_inputs[i] = walker(i, frame);
}

/* What the scenario exercised, so that equality means something. */
typedef struct exercised {
    int planted, grounded, reached, body_turned, pelvis_moved, debug_rays;
} exercised;

static void note(exercised *e, const crowd *c, const mfp_frame_output *out) {
    for (int i = 0; i < c->count; ++i) {
        for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
            e->planted += (out[i].limbs[l].flags & MFP_FLAG_PLANTED) != 0;
            e->grounded += (out[i].limbs[l].flags & MFP_FLAG_GROUNDED) != 0;
            e->reached += (out[i].limbs[l].flags & MFP_FLAG_REACHED) != 0;
        }
        e->body_turned += out[i].body_rotation.w != MFP_FIXED_ONE;
        e->pelvis_moved += out[i].pelvis_offset.y != 0;
        int32_t n = 0;
        assert_int_equal(mfp_get_debug_rays(c->chars[i], NULL, 0, &n), MFP_OK);
        e->debug_rays += n;
    }
}

static void assert_exercised(const exercised *e) {
    assert_true(e->planted > 0 && e->grounded > 0 && e->reached > 0);
    assert_true(e->body_turned > 0 && e->pelvis_moved > 0 && e->debug_rays > 0);
}

/* The first difference between two crowds stepped alike (outputs, state hashes, debug rays), or
   NULL. */
static const char *difference(const crowd *a, const mfp_frame_output *out_a, const crowd *b,
                              const mfp_frame_output *out_b) {
    static char what[96];
    for (int i = 0; i < a->count; ++i) {
        uint64_t ha = 0, hb = 1;
        assert_int_equal(mfp_state_hash(a->chars[i], &ha), MFP_OK);
        assert_int_equal(mfp_state_hash(b->chars[i], &hb), MFP_OK);
        mfp_debug_ray ra[24], rb[24];
        int32_t na = -1, nb = -2;
        assert_int_equal(mfp_get_debug_rays(a->chars[i], ra, 24, &na), MFP_OK);
        assert_int_equal(mfp_get_debug_rays(b->chars[i], rb, 24, &nb), MFP_OK);
        const char *kind = memcmp(&out_a[i], &out_b[i], sizeof out_a[i]) ? "output"
                           : ha != hb                                    ? "state hash"
                           : na != nb || memcmp(ra, rb, sizeof ra[0] * (size_t)na) ? "debug rays"
                                                                                    : NULL;
        if (kind) return snprintf(what, sizeof what, "character %d's %s", i, kind), what;
    }
    return NULL;
}

static void assert_same(const crowd *a, const mfp_frame_output *out_a, const crowd *b, const mfp_frame_output *out_b,
                        const char *how, int frame) {
    const char *d = difference(a, out_a, b, out_b);
    if (d) fail_msg("%s, frame %d: %s differs from the serial form's", how, frame, d);
}

static void blank_outputs(mfp_frame_output *out, int count) {
    for (int i = 0; i < count; ++i) out[i] = test_output();
}

/* FRAMES frames of a twin crowd by mfp_step_many_parallel on s against mfp_step_many. */
static void parallel_equals_serial(splitter s, const char *how) {
    static crowd serial, parallel;
    static mfp_frame_output a[MAX_CROWD], b[MAX_CROWD];
    open_twins(&serial, &parallel);
    exercised e = {0};
    for (int frame = 0; frame < FRAMES; ++frame) {
        frame_inputs(CROWD, frame);
        blank_outputs(a, CROWD), blank_outputs(b, CROWD);
        assert_int_equal(mfp_step_many(serial.ctx, serial.chars, g_inputs, a, CROWD), MFP_OK);
        const int calls = s.calls, casts = parallel.world.calls;
        assert_int_equal(mfp_step_many_parallel(parallel.ctx, parallel.chars, g_inputs, b, CROWD, split, &s), MFP_OK);
        assert_int_equal(s.calls, calls + 3);                    /* one call per pass */
        assert_int_equal(parallel.world.calls, casts + 1);       /* and one raycast call */
        assert_int_equal(parallel.world.last_count, serial.world.last_count);
        assert_same(&serial, a, &parallel, b, how, frame);
        note(&e, &serial, a);
    }
    assert_exercised(&e);
    close_twins(&serial, &parallel);
}

/* ------------------------------------------------------------------- tests */

static void every_split_equals_the_serial_form(void **state) {
    (void)state;
    const int32_t chunks[5] = {1, 2, 3, 7, CROWD};
    for (int k = 0; k < 5; ++k) {
        char how[32];
        snprintf(how, sizeof how, "chunks of %d", chunks[k]);
        parallel_equals_serial(chunks_of(chunks[k]), how);
    }
}

static void random_order_on_threads_equals_the_serial_form(void **state) {
    (void)state;
    const uint32_t seeds[2] = {0x9E3779B9u, 20251224u};
    for (int k = 0; k < 2; ++k) {
        print_message("random ranges and order, seed %u, on %d threads\n", seeds[k], THREADS);
        parallel_equals_serial(of_kind(SPLIT_THREADS, seeds[k]), "random order on threads");
    }
}

/* A parallel-for that does not run the work as it must costs time, not results. */
static void a_parallel_for_that_fails_or_errs_changes_nothing_but_time(void **state) {
    (void)state;
    static const struct {
        int kind;
        const char *how;
    } kinds[] = {{SPLIT_FAILS, "runs nothing, returns 1"},    {SPLIT_HALF_FAILS, "runs half, returns 1"},
                 {SPLIT_SKIPS, "skips every third range"},    {SPLIT_TWICE, "runs everything twice"},
                 {SPLIT_OVERLAPS, "runs overlapping ranges"}, {SPLIT_OUT_OF_BOUNDS, "hands out ranges out of bounds"},
                 {SPLIT_THREADS_TWICE, "runs everything on each of three threads at once"}};
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; ++k) parallel_equals_serial(of_kind(kinds[k].kind, 7), kinds[k].how);
}

/* One two-phase step of c: begin (serial or parallel on s), the world's hits, end (either). */
static mfp_status two_phase_step(crowd *c, int parallel_begin, int parallel_end, splitter *s, mfp_ray *rays,
                                 int32_t *ray_count, mfp_frame_output *out) {
    mfp_status st = parallel_begin
                        ? mfp_step_begin_parallel(c->ctx, c->chars, g_inputs, c->count, rays, MAX_RAYS, ray_count, split, s)
                        : mfp_step_begin(c->ctx, c->chars, g_inputs, c->count, rays, MAX_RAYS, ray_count);
    if (st != MFP_OK) return st;
    memset(g_hits, 0, sizeof g_hits);
    assert_int_equal(test_world_raycast(rays, g_hits, *ray_count, &c->world), 0);
    return parallel_end ? mfp_step_end_parallel(c->ctx, g_hits, *ray_count, out, split, s)
                        : mfp_step_end(c->ctx, g_hits, *ray_count, out);
}

static void two_phases_in_parallel_equal_two_phases_serially(void **state) {
    (void)state;
    static crowd serial, parallel;
    static mfp_frame_output a[MAX_CROWD], b[MAX_CROWD];
    /* Both halves parallel, then each alone with the other half serial. */
    for (int mix = 0; mix < 3; ++mix) {
        open_twins(&serial, &parallel);
        splitter s = of_kind(SPLIT_THREADS, 0xC0FFEEu + (uint32_t)mix);
        const int pb = mix != 2, pe = mix != 1;
        exercised e = {0};
        for (int frame = 0; frame < FRAMES; ++frame) {
            frame_inputs(CROWD, frame);
            blank_outputs(a, CROWD), blank_outputs(b, CROWD);
            int32_t na = -1, nb = -2;
            assert_int_equal(two_phase_step(&serial, 0, 0, NULL, g_rays[0], &na, a), MFP_OK);
            const int calls = s.calls;
            assert_int_equal(two_phase_step(&parallel, pb, pe, &s, g_rays[1], &nb, b), MFP_OK);
            assert_int_equal(s.calls, calls + 2 * pb + 2 * pe);  /* two passes each */
            assert_int_equal(na, nb);
            assert_memory_equal(g_rays[0], g_rays[1], sizeof g_rays[0][0] * (size_t)na);
            assert_same(&serial, a, &parallel, b, "two phases", frame);
            note(&e, &serial, a);
        }
        assert_exercised(&e);
        /* Closed: both step on, and take a new step. */
        assert_int_equal(mfp_step_many_parallel(parallel.ctx, parallel.chars, g_inputs, b, CROWD, split, &s), MFP_OK);
        close_twins(&serial, &parallel);
    }
}

/* A buffer too small: the number needed, no step open, and nothing written; then cancel after a
   parallel begin leaves the crowd as a twin that never began. */
static void a_parallel_begin_too_small_or_cancelled_changes_nothing(void **state) {
    (void)state;
    static crowd c, twin;
    static mfp_frame_output a[MAX_CROWD], b[MAX_CROWD];
    open_twins(&c, &twin);
    splitter s = chunks_of(4);
    for (int frame = 0; frame < 40; ++frame) {
        frame_inputs(CROWD, frame);
        int32_t needed = -1, serial_needed = -2;
        memset(g_rays[0], 0xA5, sizeof g_rays[0]);
        memcpy(g_rays[1], g_rays[0], sizeof g_rays[0]);
        assert_int_equal(mfp_step_begin_parallel(c.ctx, c.chars, g_inputs, CROWD, g_rays[0], 5, &needed, split, &s),
                         MFP_ERR_BUFFER_TOO_SMALL);
        assert_int_equal(mfp_step_begin(twin.ctx, twin.chars, g_inputs, CROWD, NULL, 0, &serial_needed),
                         MFP_ERR_BUFFER_TOO_SMALL);
        assert_int_equal(needed, serial_needed);
        assert_memory_equal(g_rays[0], g_rays[1], sizeof g_rays[0]);
        assert_int_equal(mfp_step_begin_parallel(c.ctx, c.chars, g_inputs, CROWD, g_rays[0], MAX_RAYS, &needed, split,
                                                 &s),
                         MFP_OK);
        mfp_step_cancel(c.ctx);
        blank_outputs(a, CROWD), blank_outputs(b, CROWD);
        assert_int_equal(mfp_step_many_parallel(c.ctx, c.chars, g_inputs, a, CROWD, split, &s), MFP_OK);
        assert_int_equal(mfp_step_many(twin.ctx, twin.chars, g_inputs, b, CROWD), MFP_OK);
        assert_same(&twin, b, &c, a, "after a refused and a cancelled begin", frame);
    }
    close_twins(&c, &twin);
}

/* The comparison can fail: a pose 1 cm off, a character stepped twice, and one left out in frame
   20 are each told apart from the serial form, and not before. */
static void the_comparison_sees_a_different_pose_a_repeat_and_a_skip(void **state) {
    (void)state;
    static crowd serial, other;
    static mfp_frame_output a[MAX_CROWD], b[MAX_CROWD];
    for (int change = 0; change < 3; ++change) {
        open_twins(&serial, &other);
        for (int frame = 0; frame <= 20; ++frame) {
            frame_inputs(CROWD, frame);
            blank_outputs(a, CROWD), blank_outputs(b, CROWD);
            assert_int_equal(mfp_step_many(serial.ctx, serial.chars, g_inputs, a, CROWD), MFP_OK);
            const int changed = frame == 20;
            if (changed && change == 0) g_inputs[5].limbs[0].foot_position.y += fx(0.01);
            if (changed && change == 2) {  /* all but character 5 */
                assert_int_equal(mfp_step_many(other.ctx, other.chars, g_inputs, b, 5), MFP_OK);
                assert_int_equal(mfp_step_many(other.ctx, &other.chars[6], &g_inputs[6], &b[6], CROWD - 6), MFP_OK);
            } else {
                assert_int_equal(mfp_step_many(other.ctx, other.chars, g_inputs, b, CROWD), MFP_OK);
            }
            if (changed && change == 1)  /* character 5 once more */
                assert_int_equal(mfp_step_many(other.ctx, &other.chars[5], &g_inputs[5], &b[5], 1), MFP_OK);
            const char *d = difference(&serial, a, &other, b);
            if (changed) assert_non_null(d);
            else assert_null(d);
        }
        close_twins(&serial, &other);
    }
}

/* ------------------------------------------------------------ hits arrive */

/* The callback's promise (mfp.h, mfp_raycast_fn): every hit arrives cleared to a miss. This
   callback counts the hits that do not, then answers as told. */
enum answer { ANSWER_WELL, SCRIBBLE_AND_FAIL, SCRIBBLE_THEN_ANSWER, ANSWERS };
typedef struct checking_world {
    test_world world;
    int answer;
    int calls, uncleared;
} checking_world;

static int32_t checking_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    checking_world *w = user;
    static const mfp_hit miss;
    ++w->calls;
    for (int32_t i = 0; i < count; ++i) w->uncleared += memcmp(&hits[i], &miss, sizeof miss) != 0;
    if (w->answer != ANSWER_WELL) memset(hits, 0xA5, sizeof *hits * (size_t)count);
    if (w->answer == SCRIBBLE_AND_FAIL) return 1;
    /* The world writes the hits it finds; scribbled ones it misses stay as they are. */
    for (int32_t i = 0; i < count; ++i) {
        mfp_hit h = miss;
        test_world_raycast(&rays[i], &h, 1, &w->world);
        if (h.hit || w->answer == ANSWER_WELL) hits[i] = h;
    }
    return 0;
}

/* Hits arrive as misses whatever the step before left in them (a callback that failed after
   scribbling, one that left scribbles in the hits it answered), through mfp_step, mfp_step_many
   and mfp_step_many_parallel in turn, and after the context's hits grow with new characters. */
static void every_hit_arrives_cleared_to_a_miss(void **state) {
    (void)state;
    static checking_world w;
    static crowd c;
    static mfp_frame_output out[MAX_CROWD];
    crowd_world(&w.world);
    mfp_context_def def;
    mfp_context_def_default(&def);
    def.raycast = checking_raycast, def.raycast_user = &w;
    assert_int_equal(mfp_context_create(&def, &c.ctx), MFP_OK);
    crowd_populate(&c, 3);
    splitter s = of_kind(SPLIT_THREADS, 0xA11CEu);
    const int32_t all[4] = {0, 1, 2, 3};
    int answered[ANSWERS] = {0}, failed = 0;
    for (int frame = 0; frame < 120; ++frame) {
        if (frame % 30 == 29) { /* more rays than the hits had room for */
            c.chars[c.count] = test_character(c.ctx, all, 4, crowd_tuning);
            assert_non_null(c.chars[c.count++]);
        }
        frame_inputs(c.count, frame);
        blank_outputs(out, c.count);
        w.answer = frame % 5 == 2 ? SCRIBBLE_AND_FAIL : frame % 7 == 3 ? SCRIBBLE_THEN_ANSWER : ANSWER_WELL;
        const int form = frame % 3;
        const mfp_status st = form == 0   ? mfp_step(c.chars[0], g_inputs, out)
                              : form == 1 ? mfp_step_many(c.ctx, c.chars, g_inputs, out, c.count)
                                          : mfp_step_many_parallel(c.ctx, c.chars, g_inputs, out, c.count, split, &s);
        assert_int_equal(st, w.answer == SCRIBBLE_AND_FAIL ? MFP_ERR_CALLBACK : MFP_OK);
        ++answered[w.answer], failed += st != MFP_OK;
    }
    assert_int_equal(w.calls, 120);
    assert_int_equal(w.uncleared, 0);
    for (int a = 0; a < ANSWERS; ++a) assert_true(answered[a] >= 10);
    assert_true(c.count == 7 && failed >= 10);
    mfp_context_destroy(c.ctx);
}

/* ---------------------------------------------------------------- statuses */

/* A bad call, made on a crowd by the serial form (parallel 0) or the parallel one. */
typedef mfp_status (*bad_call)(crowd *c, int parallel, splitter *s);

static mfp_frame_output g_out[MAX_CROWD];
static mfp_status many_with(crowd *c, int p, splitter *s, mfp_character **chars, const mfp_frame_input *in,
                            mfp_frame_output *out, int32_t n) {
    return p ? mfp_step_many_parallel(c->ctx, chars, in, out, n, split, s) : mfp_step_many(c->ctx, chars, in, out, n);
}
static mfp_status many_null_chars(crowd *c, int p, splitter *s) { return many_with(c, p, s, NULL, g_inputs, g_out, 3); }
static mfp_status many_negative(crowd *c, int p, splitter *s) { return many_with(c, p, s, c->chars, g_inputs, g_out, -1); }
static mfp_status many_listed_twice(crowd *c, int p, splitter *s) {
    mfp_character *twice[3] = {c->chars[0], c->chars[1], c->chars[0]};
    return many_with(c, p, s, twice, g_inputs, g_out, 3);
}
/* More characters than the context has (every one listed twice and more), with a bad input among
   them or not: the passes' arrays have room for no more than the context's characters. */
static mfp_status longer_than_the_context(crowd *c, int p, splitter *s, int bad_input) {
    static mfp_character *again[MAX_CROWD];
    for (int i = 0; i < MAX_CROWD; ++i) again[i] = c->chars[i % 4], g_inputs[i] = walker(i % 4, 1);
    if (bad_input) g_inputs[MAX_CROWD - 1].dt = -1;
    return many_with(c, p, s, again, g_inputs, g_out, MAX_CROWD);
}
static mfp_status many_longer_than_the_context(crowd *c, int p, splitter *s) { return longer_than_the_context(c, p, s, 0); }
static mfp_status many_longer_with_a_bad_input(crowd *c, int p, splitter *s) { return longer_than_the_context(c, p, s, 1); }
static mfp_status many_bad_dt(crowd *c, int p, splitter *s) {
    g_inputs[2].dt = 0;
    return many_with(c, p, s, c->chars, g_inputs, g_out, 3);
}
static mfp_status many_bad_output(crowd *c, int p, splitter *s) {
    g_out[1].struct_size = 2;
    return many_with(c, p, s, c->chars, g_inputs, g_out, 3);
}
static mfp_status many_failing_callback(crowd *c, int p, splitter *s) {
    c->world.fail = 5;
    const mfp_status st = many_with(c, p, s, c->chars, g_inputs, g_out, 3);
    c->world.fail = 0;
    return st;
}
static mfp_status begin_with(crowd *c, int p, splitter *s, const mfp_frame_input *in, int32_t n, int32_t capacity,
                             int32_t *ray_count) {
    return p ? mfp_step_begin_parallel(c->ctx, c->chars, in, n, g_rays[0], capacity, ray_count, split, s)
             : mfp_step_begin(c->ctx, c->chars, in, n, g_rays[0], capacity, ray_count);
}
static mfp_status begin_no_count(crowd *c, int p, splitter *s) { return begin_with(c, p, s, g_inputs, 3, MAX_RAYS, NULL); }
static mfp_status begin_negative_capacity(crowd *c, int p, splitter *s) {
    int32_t n = 0;
    return begin_with(c, p, s, g_inputs, 3, -1, &n);
}
static mfp_status begin_bad_rotation(crowd *c, int p, splitter *s) {
    int32_t n = 0;
    g_inputs[1].root_rotation.w = 0;
    return begin_with(c, p, s, g_inputs, 3, MAX_RAYS, &n);
}
/* The step left open by a sound begin of three, then ended (or begun again) wrongly: the step is
   still open afterwards (mfp.h: a wrong hit count, NULL outputs or a wrong struct_size among them
   leave it so), as a further begin, which changes nothing, tells. */
static mfp_status with_open_step(crowd *c, int p, splitter *s, int32_t hit_count, mfp_frame_output *out) {
    int32_t n = 0;
    assert_int_equal(mfp_step_begin(c->ctx, c->chars, g_inputs, 3, g_rays[0], MAX_RAYS, &n), MFP_OK);
    memset(g_hits, 0, sizeof g_hits);
    mfp_status st;
    if (hit_count < 0) st = begin_with(c, p, s, g_inputs, 3, MAX_RAYS, &n);  /* a second begin */
    else st = p ? mfp_step_end_parallel(c->ctx, g_hits, n + hit_count, out, split, s)
                : mfp_step_end(c->ctx, g_hits, n + hit_count, out);
    int32_t again = 0;
    assert_int_equal(mfp_step_begin(c->ctx, c->chars, g_inputs, 3, g_rays[1], MAX_RAYS, &again), MFP_ERR_IN_STEP);
    mfp_step_cancel(c->ctx);
    return st;
}
static mfp_status begin_while_open(crowd *c, int p, splitter *s) { return with_open_step(c, p, s, -1, g_out); }
static mfp_status end_wrong_count(crowd *c, int p, splitter *s) { return with_open_step(c, p, s, 1, g_out); }
static mfp_status end_null_outputs(crowd *c, int p, splitter *s) { return with_open_step(c, p, s, 0, NULL); }
static mfp_status end_bad_output(crowd *c, int p, splitter *s) {
    g_out[2].struct_size = 2;
    return with_open_step(c, p, s, 0, g_out);
}
static mfp_status end_nothing_open(crowd *c, int p, splitter *s) {
    return p ? mfp_step_end_parallel(c->ctx, g_hits, 0, g_out, split, s) : mfp_step_end(c->ctx, g_hits, 0, g_out);
}
static mfp_status many_while_open(crowd *c, int p, splitter *s) {
    int32_t n = 0;
    assert_int_equal(mfp_step_begin(c->ctx, &c->chars[3], g_inputs, 1, g_rays[0], MAX_RAYS, &n), MFP_OK);
    const mfp_status st = many_with(c, p, s, c->chars, g_inputs, g_out, 3);
    mfp_step_cancel(c->ctx);
    return st;
}

/* Each bad call gives the serial form's status (itself checked), calls the parallel-for no more
   than the checks need, and leaves every character as it was. */
static void bad_arguments_get_the_serial_statuses(void **state) {
    (void)state;
    static const struct {
        bad_call call;
        mfp_status want;
        /* the parallel-for's calls: none for a bad context, count, array or open step, or an
           end with the wrong hits or no outputs; the first pass's (which checks each character,
           input and output, or at the end each output) for the rest; phase one's two before a
           callback */
        int passes;
    } cases[] = {{many_null_chars, MFP_ERR_NULL, 0},         {many_negative, MFP_ERR_RANGE, 0},
                 {many_listed_twice, MFP_ERR_INVALID_ARG, 1}, {many_bad_dt, MFP_ERR_RANGE, 1},
                 {many_bad_output, MFP_ERR_STRUCT_SIZE, 1},  {many_failing_callback, MFP_ERR_CALLBACK, 2},
                 {many_while_open, MFP_ERR_IN_STEP, 0},      {begin_no_count, MFP_ERR_NULL, 0},
                 {begin_negative_capacity, MFP_ERR_RANGE, 1}, {begin_bad_rotation, MFP_ERR_INVALID_ARG, 1},
                 {begin_while_open, MFP_ERR_IN_STEP, 0},     {end_wrong_count, MFP_ERR_INVALID_ARG, 0},
                 {end_null_outputs, MFP_ERR_NULL, 0},        {end_nothing_open, MFP_ERR_INVALID_ARG, 0},
                 {end_bad_output, MFP_ERR_STRUCT_SIZE, 1},
                 {many_longer_than_the_context, MFP_ERR_INVALID_ARG, 0},
                 {many_longer_with_a_bad_input, MFP_ERR_RANGE, 0}};
    static crowd c;
    varied_crowd(&c, 4);
    frame_inputs(4, 0);
    blank_outputs(g_out, 4);
    assert_int_equal(mfp_step_many(c.ctx, c.chars, g_inputs, g_out, 4), MFP_OK);
    uint64_t before[4], after;
    for (int i = 0; i < 4; ++i) before[i] = hash_of(c.chars[i]);
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        mfp_status got[2];
        for (int p = 0; p < 2; ++p) {
            splitter s = chunks_of(1);
            frame_inputs(4, 1);
            blank_outputs(g_out, 4);
            got[p] = cases[k].call(&c, p, &s);
            assert_int_equal(s.calls, p ? cases[k].passes : 0);
            for (int i = 0; i < 4; ++i) after = hash_of(c.chars[i]), assert_true(after == before[i]);
        }
        if (got[0] != cases[k].want || got[1] != got[0])
            fail_msg("case %d: serial %s, parallel %s, want %s", (int)k, mfp_status_name(got[0]), mfp_status_name(got[1]),
                     mfp_status_name(cases[k].want));
    }
    mfp_context_destroy(c.ctx);
}

/* A bad batch as one of the test below makes it: up to three defects, each at a random place. */
enum defect {
    NULL_CHARACTER,    /* MFP_ERR_NULL */
    LISTED_TWICE,      /* MFP_ERR_INVALID_ARG */
    FOREIGN_CHARACTER, /* MFP_ERR_INVALID_ARG: another context's */
    ZERO_DT,           /* MFP_ERR_RANGE */
    ZERO_ROTATION,     /* MFP_ERR_INVALID_ARG */
    FOOT_FAR_OFF,      /* MFP_ERR_RANGE */
    INPUT_SIZE,        /* MFP_ERR_STRUCT_SIZE: not the first input's */
    OUTPUT_SIZE,       /* MFP_ERR_STRUCT_SIZE */
    NO_OUTPUTS,        /* MFP_ERR_NULL: the outputs array */
    DEFECTS
};

typedef struct bad_batch {
    mfp_character *chars[2][CROWD]; /* for the serial crowd and its parallel twin */
    mfp_frame_input inputs[CROWD];
    mfp_frame_output outputs[CROWD];
    int no_outputs;
} bad_batch;

static void spoil(bad_batch *b, int defect, int at, int other, mfp_character *foreign) {
    switch (defect) {
        case NULL_CHARACTER: b->chars[0][at] = b->chars[1][at] = NULL; break;
        case LISTED_TWICE: b->chars[0][at] = b->chars[0][other], b->chars[1][at] = b->chars[1][other]; break;
        case FOREIGN_CHARACTER: b->chars[0][at] = b->chars[1][at] = foreign; break;
        case ZERO_DT: b->inputs[at].dt = 0; break;
        case ZERO_ROTATION: memset(&b->inputs[at].root_rotation, 0, sizeof b->inputs[at].root_rotation); break;
        case FOOT_FAR_OFF: b->inputs[at].limbs[0].foot_position.x = fx(MFP_MAX_LIMB_REACH + 5); break;
        /* The first's far past any array: the others are not where it says. */
        case INPUT_SIZE: b->inputs[at].struct_size = at > 0 ? 4 : 0x40000000u; break;
        case OUTPUT_SIZE: b->outputs[at].struct_size = at > 0 ? 2 : 0x40000000u; break;
        default: b->no_outputs = 1; break;
    }
}

/* Batches with up to three defects in any mix and order, stepped by mfp_step_many and by
   mfp_step_many_parallel on threads in random order (whose first pass checks the items on
   several threads at once): the same status every time, nothing changed, and no character left
   held, so that the twins then step on alike. Likewise mfp_step_begin against its parallel form,
   with a capacity that may be negative, too small or missing its buffer. */
static void defects_in_any_mix_get_the_serial_status(void **state) {
    (void)state;
    static crowd serial, parallel, elsewhere;
    static bad_batch b;
    static mfp_frame_output out[2][MAX_CROWD];
    open_twins(&serial, &parallel);
    varied_crowd(&elsewhere, 1);
    splitter s = of_kind(SPLIT_THREADS, 0x5EEDu);
    uint32_t seed = 20261224u;
    int seen[16] = {0}, defects_seen[DEFECTS] = {0};
    for (int trial = 0; trial < 600; ++trial) {
        const int frame = trial % 64;
        frame_inputs(CROWD, frame);
        memcpy(b.inputs, g_inputs, sizeof b.inputs);
        blank_outputs(b.outputs, CROWD);
        b.no_outputs = 0;
        memcpy(b.chars[0], serial.chars, sizeof b.chars[0]);
        memcpy(b.chars[1], parallel.chars, sizeof b.chars[1]);
        const int defects = 1 + (int)(next_random(&seed) % 3);
        for (int d = 0; d < defects; ++d) {
            const int defect = (int)(next_random(&seed) % DEFECTS);
            const int at = (int)(next_random(&seed) % CROWD), other = (int)(next_random(&seed) % CROWD);
            spoil(&b, defect, at, other, elsewhere.chars[0]);
            ++defects_seen[defect];
        }
        uint64_t before[CROWD];
        for (int i = 0; i < CROWD; ++i) before[i] = hash_of(serial.chars[i]);
        mfp_status got[2];
        const int begin = trial % 4 == 3;
        int32_t counted[2] = {-7, -7};
        const int32_t capacities[4] = {-1, 0, 5, MAX_RAYS};
        const int32_t capacity = capacities[next_random(&seed) % 4];
        mfp_ray *rays = next_random(&seed) % 8 == 0 ? NULL : g_rays[0];
        for (int p = 0; p < 2; ++p) {
            crowd *c = p ? &parallel : &serial;
            if (begin) {
                got[p] = p ? mfp_step_begin_parallel(c->ctx, b.chars[p], b.inputs, CROWD, rays, capacity, &counted[p],
                                                     split, &s)
                           : mfp_step_begin(c->ctx, b.chars[p], b.inputs, CROWD, rays, capacity, &counted[p]);
                if (got[p] == MFP_OK) mfp_step_cancel(c->ctx);
            } else {
                got[p] = many_with(c, p, &s, b.chars[p], b.inputs, b.no_outputs ? NULL : b.outputs, CROWD);
            }
        }
        if (got[0] != got[1])
            fail_msg("trial %d (%s): serial %s, parallel %s", trial, begin ? "begin" : "many",
                     mfp_status_name(got[0]), mfp_status_name(got[1]));
        assert_int_equal(counted[0], counted[1]);
        ++seen[-got[0] & 15];
        if (!begin) assert_int_not_equal(got[0], MFP_OK); /* every defect of a step is seen */
        for (int i = 0; i < CROWD; ++i) {
            assert_true(hash_of(serial.chars[i]) == before[i]);
            assert_true(hash_of(parallel.chars[i]) == before[i]);
        }
        /* Nothing is left held: a sound step of every character goes through, alike. */
        blank_outputs(out[0], CROWD), blank_outputs(out[1], CROWD);
        assert_int_equal(mfp_step_many(serial.ctx, serial.chars, g_inputs, out[0], CROWD), MFP_OK);
        assert_int_equal(mfp_step_many_parallel(parallel.ctx, parallel.chars, g_inputs, out[1], CROWD, split, &s), MFP_OK);
        assert_same(&serial, out[0], &parallel, out[1], "after a bad batch", trial);
    }
    for (int d = 0; d < DEFECTS; ++d) assert_true(defects_seen[d] > 20);
    const mfp_status statuses[5] = {MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE,
                                    MFP_ERR_BUFFER_TOO_SMALL};
    for (int k = 0; k < 5; ++k) assert_true(seen[-statuses[k]] > 5);
    close_twins(&serial, &parallel);
    mfp_context_destroy(elsewhere.ctx);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_split_equals_the_serial_form),
        cmocka_unit_test(random_order_on_threads_equals_the_serial_form),
        cmocka_unit_test(a_parallel_for_that_fails_or_errs_changes_nothing_but_time),
        cmocka_unit_test(two_phases_in_parallel_equal_two_phases_serially),
        cmocka_unit_test(a_parallel_begin_too_small_or_cancelled_changes_nothing),
        cmocka_unit_test(the_comparison_sees_a_different_pose_a_repeat_and_a_skip),
        cmocka_unit_test(bad_arguments_get_the_serial_statuses),
        cmocka_unit_test(defects_in_any_mix_get_the_serial_status),
        cmocka_unit_test(every_hit_arrives_cleared_to_a_miss),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

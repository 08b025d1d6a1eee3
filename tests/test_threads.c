/* No global mutable state (docs/DESIGN.md, "No global state"): separate contexts on separate threads
 * at once give exactly what they give one after another.
 *
 * A "course run" builds its own reference ground (a plane, a slope box, a
 * cross-sloped ramp of triangles, a step box and a small box on layer 3),
 * its own context on mfp_ground_raycast and three characters (a biped with
 * solve_leg, pelvis and debug rays; a quadruped with damped pelvis and
 * automatic extra ray; a three-limbed one that ignores layer 3), and walks
 * them along the course for FRAMES frames with inputs that change every
 * frame (position, heading, gait phase, dt), switching limbs and plant
 * blending on and off, stepping by mfp_step and by mfp_step_many in
 * different orders. Every mfp_frame_output of every frame is kept whole,
 * with a hash of the debug rays and of every ray and hit the callback saw.
 *
 * The runs are done serially first, then on THREADS threads at once (all
 * released together by a barrier, ground and context creation included),
 * twice with the variants rotated between threads, and compared byte for
 * byte. Then two threads on different contexts run with callbacks that
 * meet inside each call: both steps are in flight, their rays written,
 * while either callback casts. The comparison is shown to be able to fail:
 * the variants give different outputs, the scenario plants, grounds, solves
 * and moves the pelvis, and a single flipped byte is found.
 *
 * Worker threads never call cmocka (its failures longjmp); they record the
 * first failing call, which the main thread asserts on.
 *
 * Under qemu-user 7.2 (Debian 12) with aarch64 and i386 guests,
 * pthread_create never returns (it spins before allocating the stack; a
 * two-line program shows it). So a forked child first tries one thread: if
 * it hangs for 5 s, the threaded tests are skipped with a message (the
 * serial one still runs); if it fails, they fail. */
#define _POSIX_C_SOURCE 200809L

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if !defined(_WIN32)
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#include "mfp.h"

#define FRAMES 500
#define CHARS 3
#define THREADS 4
#define VARIANTS THREADS
#define DEBUG_RAY_CAP 24

static const double kPi = 3.14159265358979323846;

/* ------------------------------------------------------------- utilities */

static mfp_fixed fx(double v) { return mfp_fixed_from_double(v); }
static mfp_vec3 v3(double x, double y, double z) {
    mfp_vec3 r = {fx(x), fx(y), fx(z)};
    return r;
}

typedef struct dquat {
    double x, y, z, w;
} dquat;
static dquat dq_axis(double ax, double ay, double az, double degrees) {
    double n = sqrt(ax * ax + ay * ay + az * az), h = degrees * kPi / 360.0, s = sin(h) / n;
    dquat q = {ax * s, ay * s, az * s, cos(h)};
    return q;
}
static dquat dq_mul(dquat a, dquat b) {
    dquat r = {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
               a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
    return r;
}
static mfp_quat to_q(dquat q) {
    mfp_quat r = {fx(q.x), fx(q.y), fx(q.z), fx(q.w)};
    return r;
}

/* FNV-1a, 64 bits. */
static uint64_t fnv(uint64_t h, const void *p, size_t n) {
    const unsigned char *b = (const unsigned char *)p;
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    return h;
}
#define FNV_SEED 14695981039346656037ull

/* ------------------------------------------- callbacks that meet each other */

/* Two threads meet here: the first to come waits for the second. Once one
   has left for good (its run is over, or it failed), nobody waits. A wait
   longer than 20 s marks the meeting broken rather than hanging the test. */
typedef struct rendezvous {
    pthread_mutex_t mutex;
    pthread_cond_t cond;
    int waiting;
    unsigned long generation;
    int left;
    int broken;
    long meetings;
} rendezvous;

static void rendezvous_init(rendezvous *r) {
    memset(r, 0, sizeof *r);
    pthread_mutex_init(&r->mutex, NULL);
    pthread_cond_init(&r->cond, NULL);
}
static void rendezvous_destroy(rendezvous *r) {
    pthread_cond_destroy(&r->cond);
    pthread_mutex_destroy(&r->mutex);
}
static void rendezvous_meet(rendezvous *r) {
    pthread_mutex_lock(&r->mutex);
    if (!r->left && !r->broken) {
        const unsigned long gen = r->generation;
        if (++r->waiting == 2) {
            r->waiting = 0;
            r->generation++;
            r->meetings++;
            pthread_cond_broadcast(&r->cond);
        } else {
            struct timespec deadline;
            clock_gettime(CLOCK_REALTIME, &deadline);
            deadline.tv_sec += 20;
            while (gen == r->generation && !r->left && !r->broken) {
                if (pthread_cond_timedwait(&r->cond, &r->mutex, &deadline) == ETIMEDOUT) {
                    r->broken = 1;
                    pthread_cond_broadcast(&r->cond);
                }
            }
        }
    }
    pthread_mutex_unlock(&r->mutex);
}
static void rendezvous_leave(rendezvous *r) {
    pthread_mutex_lock(&r->mutex);
    r->left = 1;
    pthread_cond_broadcast(&r->cond);
    pthread_mutex_unlock(&r->mutex);
}

typedef struct cast_user {
    mfp_ground *ground;
    rendezvous *rv; /* NULL: cast straight away */
    long calls, rays;
    uint64_t hash; /* every ray and hit seen */
} cast_user;

static int32_t cast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    cast_user *u = (cast_user *)user;
    if (u->rv) rendezvous_meet(u->rv); /* both steps in flight, both sets of rays written */
    const int32_t r = mfp_ground_raycast(rays, hits, count, u->ground);
    if (u->rv) rendezvous_meet(u->rv); /* both cast; neither step has gone on */
    u->calls++;
    u->rays += count;
    u->hash = fnv(u->hash, rays, sizeof *rays * (size_t)count);
    u->hash = fnv(u->hash, hits, sizeof *hits * (size_t)count);
    return r;
}

/* ------------------------------------------------------------ the course */

static const mfp_quat kIdentity = {0, 0, 0, MFP_FIXED_ONE};

/* Slope: a box tilted 10 degrees about x, its top rising with z. */
#define SLOPE_DEG 10.0
static const double kSlopeCenter[3] = {0, -0.3, 3.5}, kSlopeHalf[3] = {2, 0.5, 2};

static mfp_status build_ground(mfp_ground *g) {
    mfp_status s = mfp_ground_add_plane(g, v3(0, 0, 0), v3(0, 1, 0), 0);
    if (s == MFP_OK)
        s = mfp_ground_add_box(g, v3(kSlopeCenter[0], kSlopeCenter[1], kSlopeCenter[2]),
                               v3(kSlopeHalf[0], kSlopeHalf[1], kSlopeHalf[2]), to_q(dq_axis(1, 0, 0, -SLOPE_DEG)), 0);
    /* A ramp sloping across the walk: y = 0.1 (x + 2) for z in 6.5..9. */
    const mfp_vec3 ramp[4] = {v3(-2, 0, 6.5), v3(2, 0.4, 6.5), v3(2, 0.4, 9), v3(-2, 0, 9)};
    const int32_t idx[6] = {0, 1, 2, 0, 2, 3};
    if (s == MFP_OK) s = mfp_ground_add_triangles(g, ramp, 4, idx, 6, 1);
    /* A step 0.2 high for z in 9.5..11.5. */
    if (s == MFP_OK) s = mfp_ground_add_box(g, v3(0, 0.1, 10.5), v3(2, 0.1, 1), kIdentity, 2);
    /* A low box on layer 3, which character 2 does not see. */
    if (s == MFP_OK) s = mfp_ground_add_box(g, v3(0.6, 0.15, 1.0), v3(0.4, 0.15, 0.4), kIdentity, 3);
    return s;
}

/* The animation's idea of the ground height: near enough for rays to hit. */
static double terrain(double x, double z) {
    const double a = SLOPE_DEG * kPi / 180.0;
    const double top_y = kSlopeCenter[1] + kSlopeHalf[1] * cos(a), top_z = kSlopeCenter[2] - kSlopeHalf[1] * sin(a);
    double h = 0;
    if (fabs(z - top_z) < kSlopeHalf[2] * cos(a)) h = fmax(0, top_y + tan(a) * (z - top_z));
    if (z >= 6.5 && z < 9) h = 0.1 * (x + 2);
    if (z >= 9.5 && z < 11.5) h = 0.2;
    return h;
}

static const int32_t kLimbIds[CHARS][4] = {
    {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT},
    {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_LEFT_HAND, MFP_LIMB_RIGHT_HAND},
    {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_LEFT_HAND},
};
static const int kLimbCount[CHARS] = {2, 4, 3};

static void limb_def_for(int c, int32_t limb, mfp_limb_def *d) {
    mfp_limb_def_default(d, limb);
    const int foot = limb == MFP_LIMB_LEFT_FOOT || limb == MFP_LIMB_RIGHT_FOOT;
    d->extra_ray_distance = fx(0.05);
    switch (c) {
    case 0: /* biped: leg solve, soft reach, debug rays on the left foot */
        d->solve_leg = 1;
        d->leg_soften = fx(0.3);
        d->debug_rays = limb == MFP_LIMB_LEFT_FOOT;
        break;
    case 1: /* quadruped: legs solved, automatic extra ray, one hand never plants */
        d->solve_leg = foot;
        d->auto_extra_ray_distance = 1;
        d->extra_ray_distance_min = fx(0.02);
        d->extra_ray_distance_max = fx(0.6);
        d->plant_foot = limb != MFP_LIMB_RIGHT_HAND;
        d->transition_time = fx(0.1);
        break;
    default: /* three limbs: one leg solved, a hand with a tilted up vector */
        d->solve_leg = limb == MFP_LIMB_LEFT_FOOT;
        if (!foot) d->up = v3(0, 1, 0.2);
        d->disable_plant_distance = fx(0.2);
        d->foot_rotation_limit = fx(30);
        break;
    }
}

/* Character c of variant v at frame f: walking along +z at its own lane,
   speed and phase, heading swaying; dt varies too. */
static mfp_frame_input frame_input(int v, int c, int f) {
    mfp_frame_input in;
    memset(&in, 0, sizeof in);
    in.struct_size = sizeof in;
    in.dt = fx(f % 5 == 4 ? 1.0 / 45.0 : 1.0 / 60.0);
    const double t = f / 60.0;
    const double z = -1.5 + fmod((1.2 + 0.1 * c) * t + 0.9 * v + 0.6 * c, 13.0);
    const double x = -0.8 + 0.8 * c + 0.05 * v;
    const double yaw = 6 * sin(1.3 * t + v + c) + 3 * v;
    const dquat qyaw = dq_axis(0, 1, 0, yaw);
    const double ry = terrain(x, z) + 0.95;
    in.root_position = v3(x, ry, z);
    in.root_rotation = to_q(qyaw);
    for (int l = 0; l < 4; ++l) {
        const double phase = 2 * kPi * 1.1 * t + kPi * (l % 2) + (l >= 2 ? kPi / 2 : 0) + 0.3 * v;
        const double side = l % 2 ? 0.12 : -0.12;
        const double base_z = c == 1 ? (l >= 2 ? z + 0.5 : z - 0.35) : (l >= 2 ? z + 0.3 : z);
        const double fz = base_z + 0.28 * cos(phase), fxp = x + side;
        const double lift = sin(phase) < 0 ? -0.22 * sin(phase) : 0; /* swing: the foot moves ahead */
        const double fy = terrain(fxp, fz) + 0.1 + lift;
        const double hy = (l >= 2 && c != 1) ? ry + 0.4 : ry;
        mfp_limb_pose *p = &in.limbs[l];
        p->foot_position = v3(fxp, fy, fz);
        p->foot_rotation = to_q(dq_mul(qyaw, dq_axis(1, 0, 0, -90 * lift + 4 * sin(phase))));
        p->hip_position = v3(fxp, hy, base_z);
        p->knee_position = v3(fxp, (fy + hy) / 2, (fz + base_z) / 2 + 0.08);
    }
    return in;
}

static mfp_frame_output empty_output(void) {
    mfp_frame_output o;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    return o;
}

/* --------------------------------------------------------------- one run */

typedef struct record {
    mfp_frame_output out[FRAMES][CHARS];
    uint64_t debug_hash[FRAMES]; /* character 0's debug rays */
    uint64_t cast_hash;          /* every ray and hit of the run */
    long calls, rays;
    mfp_status status; /* MFP_OK, or the first failure: */
    int fail_frame;
    const char *fail_what;
} record;

typedef struct job {
    int variant;
    rendezvous *rv;           /* NULL: no meeting in the callback */
    pthread_barrier_t *start; /* NULL: start at once */
    record *rec;
} job;

#define TRY(call, what)                   \
    do {                                  \
        mfp_status s_ = (call);           \
        if (s_ != MFP_OK) {               \
            rec->status = s_;             \
            rec->fail_frame = f;          \
            rec->fail_what = (what);      \
            goto done;                    \
        }                                 \
    } while (0)

static void run_course(const job *j) {
    record *rec = j->rec;
    memset(rec, 0, sizeof *rec);
    if (j->start) pthread_barrier_wait(j->start);
    int f = -1;
    mfp_ground *ground = NULL;
    mfp_context *ctx = NULL;
    mfp_character *ch[CHARS] = {NULL, NULL, NULL};
    cast_user user;
    memset(&user, 0, sizeof user);
    user.rv = j->rv;
    user.hash = FNV_SEED;

    TRY(mfp_ground_create(NULL, &ground), "mfp_ground_create");
    TRY(build_ground(ground), "build_ground");
    user.ground = ground;
    mfp_context_def cd;
    mfp_context_def_default(&cd);
    cd.raycast = cast;
    cd.raycast_user = &user;
    TRY(mfp_context_create(&cd, &ctx), "mfp_context_create");
    for (int c = 0; c < CHARS; ++c) {
        mfp_limb_def limbs[4];
        for (int k = 0; k < kLimbCount[c]; ++k) limb_def_for(c, kLimbIds[c][k], &limbs[k]);
        mfp_pelvis_def pelvis;
        mfp_pelvis_def_default(&pelvis);
        pelvis.adjust_vertically = c != 2;
        pelvis.damp = c == 1;
        pelvis.max_leg_length = fx(0.85);
        pelvis.adjust_speed = fx(0.8);
        mfp_character_def def;
        mfp_character_def_default(&def);
        def.limb_count = kLimbCount[c];
        def.limbs = limbs;
        def.pelvis = &pelvis;
        if (c == 2) def.layer_mask = ~(1u << 3);
        TRY(mfp_character_create(ctx, &def, &ch[c]), "mfp_character_create");
    }

    for (f = 0; f < FRAMES; ++f) {
        /* Run-time switches, the same in every run. */
        if (f == 150) TRY(mfp_set_limb_active(ch[1], MFP_LIMB_RIGHT_HAND, 0), "mfp_set_limb_active");
        if (f == 260) TRY(mfp_set_limb_active(ch[1], MFP_LIMB_RIGHT_HAND, 1), "mfp_set_limb_active");
        if (f == 200) TRY(mfp_disable_plant(ch[0], MFP_LIMB_LEFT_FOOT, fx(2)), "mfp_disable_plant");
        if (f == 320) TRY(mfp_enable_plant(ch[0], MFP_LIMB_LEFT_FOOT, fx(4)), "mfp_enable_plant");
        if (f == 350) {
            mfp_pelvis_def p;
            mfp_pelvis_def_default(&p);
            p.adjust_vertically = 1;
            p.max_leg_length = fx(0.8);
            TRY(mfp_set_pelvis_def(ch[2], &p), "mfp_set_pelvis_def");
        }

        mfp_frame_input in[CHARS];
        mfp_frame_output *out = rec->out[f];
        for (int c = 0; c < CHARS; ++c) {
            in[c] = frame_input(j->variant, c, f);
            out[c] = empty_output();
        }
        switch (f % 4) {
        case 0: /* one by one */
            for (int c = 0; c < CHARS; ++c) TRY(mfp_step(ch[c], &in[c], &out[c]), "mfp_step");
            break;
        case 1: /* all in one batch */
            TRY(mfp_step_many(ctx, ch, in, out, CHARS), "mfp_step_many");
            break;
        case 2: { /* a batch of two, out of order, and one alone */
            mfp_character *const sub[2] = {ch[2], ch[0]};
            const mfp_frame_input sub_in[2] = {in[2], in[0]};
            mfp_frame_output sub_out[2] = {empty_output(), empty_output()};
            TRY(mfp_step_many(ctx, sub, sub_in, sub_out, 2), "mfp_step_many");
            out[2] = sub_out[0];
            out[0] = sub_out[1];
            TRY(mfp_step(ch[1], &in[1], &out[1]), "mfp_step");
            break;
        }
        default: { /* all, reversed */
            mfp_character *const rev[CHARS] = {ch[2], ch[1], ch[0]};
            const mfp_frame_input rev_in[CHARS] = {in[2], in[1], in[0]};
            mfp_frame_output rev_out[CHARS] = {empty_output(), empty_output(), empty_output()};
            TRY(mfp_step_many(ctx, rev, rev_in, rev_out, CHARS), "mfp_step_many");
            for (int c = 0; c < CHARS; ++c) out[c] = rev_out[CHARS - 1 - c];
            break;
        }
        }
        mfp_debug_ray dr[DEBUG_RAY_CAP];
        int32_t n = 0;
        TRY(mfp_get_debug_rays(ch[0], dr, DEBUG_RAY_CAP, &n), "mfp_get_debug_rays");
        rec->debug_hash[f] = fnv(FNV_SEED, dr, sizeof dr[0] * (size_t)n);
    }
    f = FRAMES;
done:
    if (j->rv) rendezvous_leave(j->rv);
    rec->calls = user.calls;
    rec->rays = user.rays;
    rec->cast_hash = user.hash;
    mfp_context_destroy(ctx); /* and its characters */
    mfp_ground_destroy(ground);
}

static void *run_course_thread(void *arg) {
    run_course((const job *)arg);
    return NULL;
}

/* ----------------------------------------------------------- comparisons */

static void assert_run_ok(const record *r, const char *label) {
    if (r->status != MFP_OK) {
        print_error("%s: %s failed with %s at frame %d\n", label, r->fail_what, mfp_status_name(r->status),
                    r->fail_frame);
        fail();
    }
}

/* 0 when equal; else 1 and where the first difference is. */
static int first_difference(const record *a, const record *b, int *frame, int *character, size_t *byte) {
    for (int f = 0; f < FRAMES; ++f)
        for (int c = 0; c < CHARS; ++c)
            if (memcmp(&a->out[f][c], &b->out[f][c], sizeof a->out[f][c]) != 0) {
                const unsigned char *pa = (const unsigned char *)&a->out[f][c];
                const unsigned char *pb = (const unsigned char *)&b->out[f][c];
                size_t i = 0;
                while (pa[i] == pb[i]) ++i;
                *frame = f;
                *character = c;
                *byte = i;
                return 1;
            }
    return 0;
}

static void assert_same_run(const record *got, const record *want, const char *label) {
    assert_run_ok(got, label);
    int f = 0, c = 0;
    size_t byte = 0;
    if (first_difference(got, want, &f, &c, &byte)) {
        print_error("%s: frame %d character %d differs from the serial run at byte %zu of mfp_frame_output\n",
                    label, f, c, byte);
        fail();
    }
    for (f = 0; f < FRAMES; ++f)
        if (got->debug_hash[f] != want->debug_hash[f]) {
            print_error("%s: debug rays of frame %d differ from the serial run\n", label, f);
            fail();
        }
    if (got->calls != want->calls || got->rays != want->rays || got->cast_hash != want->cast_hash) {
        print_error("%s: the callback saw %ld calls / %ld rays (hash %016llx), serially %ld / %ld (%016llx)\n",
                    label, got->calls, got->rays, (unsigned long long)got->cast_hash, want->calls, want->rays,
                    (unsigned long long)want->cast_hash);
        fail();
    }
    /* Belt and braces: the whole record, byte for byte. */
    assert_memory_equal(got->out, want->out, sizeof got->out);
}

static record *new_record(void) {
    record *r = (record *)calloc(1, sizeof(record));
    assert_non_null(r);
    return r;
}

/* The serial reference runs, made once by the group setup. */
static record *serial[VARIANTS];

static int make_serial(void **state) {
    (void)state;
    for (int v = 0; v < VARIANTS; ++v) {
        serial[v] = (record *)calloc(1, sizeof(record));
        if (!serial[v]) return -1;
        job j = {v, NULL, NULL, serial[v]};
        run_course(&j);
    }
    return 0;
}

static int free_serial(void **state) {
    (void)state;
    for (int v = 0; v < VARIANTS; ++v) free(serial[v]);
    return 0;
}

/* --------------------------------------------------- can we have threads? */

static void *probe_thread(void *arg) { return arg; }

/* 1: a thread can be created and joined; 0: pthread_create hangs (killed
   after 5 s); -1: it fails. Asked once, in a child process. */
static int threads_available(void) {
    static int known = -2;
    if (known != -2) return known;
    /* Set by make test-valgrind: a child forked under valgrind cannot always create a thread, while
       the traced process itself can. */
    if (getenv("MFP_THREADS_WORK")) return known = 1;
#if defined(_WIN32)
    /* No fork, and no qemu-user either: winpthreads' threads are Windows threads. */
    (void)probe_thread;
    return known = 1;
#else
    fflush(NULL);
    const pid_t pid = fork();
    if (pid == 0) {
        pthread_t t;
        if (pthread_create(&t, NULL, probe_thread, NULL) != 0) _exit(2);
        _exit(pthread_join(t, NULL) == 0 ? 0 : 3);
    }
    if (pid < 0) return known = 1; /* cannot tell: go ahead */
    for (int i = 0; i < 500; ++i) {
        int st = 0;
        if (waitpid(pid, &st, WNOHANG) == pid) return known = WIFEXITED(st) && WEXITSTATUS(st) == 0 ? 1 : -1;
        const struct timespec ten_ms = {0, 10 * 1000 * 1000};
        nanosleep(&ten_ms, NULL);
    }
    kill(pid, SIGKILL);
    waitpid(pid, NULL, 0);
    return known = 0;
#endif
}

static void require_threads(void) {
    const int t = threads_available();
    if (t == 0) {
        print_message("pthread_create hangs here (qemu-user?): threaded tests skipped\n");
        skip();
    }
    if (t < 0) fail_msg("pthread_create or pthread_join failed in a child process");
}

/* ----------------------------------------------------------------- tests */

/* The reference itself: every run succeeds, exercises what it should, is
   repeatable, differs between variants, and a one-byte change is seen. */
static void serial_runs_are_meaningful(void **state) {
    (void)state;
    for (int v = 0; v < VARIANTS; ++v) {
        const record *r = serial[v];
        assert_run_ok(r, "serial");
        /* FRAMES/4 frames each of 3, 1, 2 and 1 callback calls. */
        assert_int_equal(r->calls, (long)(FRAMES / 4) * 7);
        long grounded = 0, planted = 0, plants = 0, reached = 0, toe = 0, side = 0, full = 0, pelvis = 0, debug = 0;
        long across = 0, along = 0; /* contacts on the cross ramp, on the slope */
        for (int f = 0; f < FRAMES; ++f) {
            for (int c = 0; c < CHARS; ++c) {
                const mfp_frame_output *o = &r->out[f][c];
                pelvis += o->pelvis_offset.y != 0;
                for (int l = 0; l < 4; ++l) {
                    const mfp_limb_output *lo = &o->limbs[l];
                    grounded += (lo->flags & MFP_FLAG_GROUNDED) != 0;
                    planted += (lo->flags & MFP_FLAG_PLANTED) != 0;
                    plants += f > 0 && (lo->flags & MFP_FLAG_PLANTED) && !(r->out[f - 1][c].limbs[l].flags & MFP_FLAG_PLANTED);
                    reached += (lo->flags & MFP_FLAG_REACHED) != 0;
                    toe += (lo->flags & MFP_FLAG_TOE_HIT) != 0;
                    side += (lo->flags & MFP_FLAG_SIDE_HIT) != 0;
                    full += lo->ik_weight == MFP_FIXED_ONE;
                    across += lo->contact_normal.x != 0;
                    along += lo->contact_normal.z != 0;
                }
            }
            debug += r->debug_hash[f] != fnv(FNV_SEED, "", 0);
        }
        const long limb_frames = (long)FRAMES * (2 + 4 + 3);
        assert_true(grounded > limb_frames / 3);
        assert_true(planted > limb_frames / 4);
        assert_true(plants > 50); /* touch-downs, each after a release */
        assert_true(reached > FRAMES);
        assert_true(toe > 0 && side > 0 && full > 0);
        assert_true(pelvis > FRAMES / 2);
        assert_true(across > FRAMES && along > FRAMES);
        assert_int_equal(debug, FRAMES);
        /* Outputs move from frame to frame. */
        assert_memory_not_equal(&r->out[100][0], &r->out[101][0], sizeof r->out[0][0]);
        assert_memory_not_equal(&r->out[100][1], &r->out[400][1], sizeof r->out[0][0]);
    }
    /* Every pair of variants differs (per character), so a run that picked
       up another thread's data could not pass as its own. */
    for (int a = 0; a < VARIANTS; ++a)
        for (int b = a + 1; b < VARIANTS; ++b) {
            for (int c = 0; c < CHARS; ++c) {
                int same_frames = 0;
                for (int f = 0; f < FRAMES; ++f)
                    same_frames += memcmp(&serial[a]->out[f][c], &serial[b]->out[f][c], sizeof(mfp_frame_output)) == 0;
                assert_true(same_frames < FRAMES / 10);
            }
            assert_true(serial[a]->cast_hash != serial[b]->cast_hash);
        }
    /* Repeatable in one thread, on fresh objects. */
    record *again = new_record();
    job j = {2, NULL, NULL, again};
    run_course(&j);
    assert_same_run(again, serial[2], "serial again");
    /* The comparison sees a single changed byte, and where. */
    unsigned char *p = (unsigned char *)&again->out[321][1].limbs[MFP_LIMB_LEFT_HAND].ik_rotation;
    p[1] ^= 0x01;
    int f = 0, c = 0;
    size_t byte = 0;
    assert_int_equal(first_difference(again, serial[2], &f, &c, &byte), 1);
    assert_int_equal(f, 321);
    assert_int_equal(c, 1);
    assert_int_equal(byte, offsetof(mfp_frame_output, limbs) + MFP_LIMB_LEFT_HAND * sizeof(mfp_limb_output) +
                               offsetof(mfp_limb_output, ik_rotation) + 1);
    free(again);
}

/* THREADS contexts on THREADS threads at once, twice, variants rotated. */
static void concurrent_contexts_match_serial(void **state) {
    (void)state;
    require_threads();
    for (int round = 0; round < 2; ++round) {
        pthread_barrier_t start;
        assert_int_equal(pthread_barrier_init(&start, NULL, THREADS), 0);
        pthread_t threads[THREADS];
        job jobs[THREADS];
        for (int t = 0; t < THREADS; ++t) {
            jobs[t].variant = (t + round) % VARIANTS;
            jobs[t].rv = NULL;
            jobs[t].start = &start;
            jobs[t].rec = new_record();
            assert_int_equal(pthread_create(&threads[t], NULL, run_course_thread, &jobs[t]), 0);
        }
        for (int t = 0; t < THREADS; ++t) assert_int_equal(pthread_join(threads[t], NULL), 0);
        pthread_barrier_destroy(&start);
        for (int t = 0; t < THREADS; ++t) {
            char label[64];
            snprintf(label, sizeof label, "round %d, thread %d (variant %d)", round, t, jobs[t].variant);
            assert_same_run(jobs[t].rec, serial[jobs[t].variant], label);
            free(jobs[t].rec);
        }
    }
}

/* Two threads on two contexts whose callbacks meet inside every call: each
   cast happens while the other context's step is also half done. */
static void interleaved_callbacks_match_serial(void **state) {
    (void)state;
    require_threads();
    rendezvous rv;
    rendezvous_init(&rv);
    pthread_t threads[2];
    job jobs[2] = {{0, &rv, NULL, new_record()}, {3, &rv, NULL, new_record()}};
    for (int t = 0; t < 2; ++t) assert_int_equal(pthread_create(&threads[t], NULL, run_course_thread, &jobs[t]), 0);
    for (int t = 0; t < 2; ++t) assert_int_equal(pthread_join(threads[t], NULL), 0);
    assert_false(rv.broken);
    /* Two meetings per call, every call of both runs. */
    assert_int_equal(rv.meetings, 2 * serial[0]->calls);
    rendezvous_destroy(&rv);
    assert_same_run(jobs[0].rec, serial[0], "interleaved, variant 0");
    assert_same_run(jobs[1].rec, serial[3], "interleaved, variant 3");
    free(jobs[0].rec);
    free(jobs[1].rec);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(serial_runs_are_meaningful),
        cmocka_unit_test(concurrent_contexts_match_serial),
        cmocka_unit_test(interleaved_callbacks_match_serial),
    };
    return cmocka_run_group_tests(tests, make_serial, free_serial);
}

/* Bad input at the C boundary (mfp.h conventions, DESIGN.md §5).
 *
 * Every public function validates its arguments and returns the status code
 * the header documents; nothing aborts; and a call that fails changes
 * nothing. The cases are tables. Each failing call is checked three ways:
 *
 * - the status is the documented one (expected codes come from the header's
 *   comments, not from running the library);
 * - output structs handed to the failing call are byte-identical afterwards
 *   (they are filled with 0xA5 first), and so is every *out pointer;
 * - the object is unchanged: it reads back identical through every getter,
 *   and stepping it afterwards gives bit-identical outputs (and getters) to
 *   a twin character, created from the same definition in the same context,
 *   that never saw the bad call.
 *
 * Mismatches are counted and printed with the case name rather than stopping
 * at the first, then each test asserts that there were none, so every case
 * can fail and one run lists them all.
 *
 * The reference ground (mfp_ground_*) has its own test function; define
 * MFP_TEST_NO_GROUND to build without it. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "mfp.h"

/* ------------------------------------------------------------ utilities */

#define ONE MFP_FIXED_ONE
#define FXD(d) ((mfp_fixed)((d) * 65536.0 + ((d) >= 0 ? 0.5 : -0.5)))
#define MAXLEN ((mfp_fixed)MFP_MAX_LENGTH * ONE)
#define MAXCOORD ((mfp_fixed)MFP_MAX_COORDINATE * ONE)
#define REACH ((mfp_fixed)MFP_MAX_LIMB_REACH * ONE)
#define NELEM(a) ((int)(sizeof(a) / sizeof((a)[0])))

static int g_failures;
static int g_cases;

static void failf(const char *fmt, ...) {
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    print_message("  MISMATCH: %s\n", buf);
    ++g_failures;
}

#define CHECK(cond, ...)                                                                                    \
    do {                                                                                                    \
        if (!(cond)) failf(__VA_ARGS__);                                                                    \
    } while (0)

static void expect_status(const char *name, mfp_status got, mfp_status want) {
    if (got != want) failf("%s: status %s (%d), documented %s (%d)", name, mfp_status_name(got), (int)got,
                           mfp_status_name(want), (int)want);
}

static void begin_test(void) {
    g_failures = 0;
    g_cases = 0;
}

static void end_test(const char *group) {
    print_message("  [%s] %d cases, %d mismatches\n", group, g_cases, g_failures);
    assert_int_equal(g_failures, 0);
}

static mfp_vec3 v3(mfp_fixed x, mfp_fixed y, mfp_fixed z) {
    mfp_vec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static mfp_quat q4(mfp_fixed x, mfp_fixed y, mfp_fixed z, mfp_fixed w) {
    mfp_quat q;
    q.x = x;
    q.y = y;
    q.z = z;
    q.w = w;
    return q;
}

static const mfp_quat kIdentity = {0, 0, 0, ONE};

/* ------------------------------------------------- a counting allocator */

#define CA_MAX_LIVE 256

typedef struct count_alloc {
    int allocs, frees, refused, bad_frees;
    long fail_after; /* allocations that still succeed; -1: never fail */
    int live_n;
    struct {
        void *user_ptr, *raw;
        size_t size;
    } live[CA_MAX_LIVE];
} count_alloc;

static void ca_init(count_alloc *c) {
    memset(c, 0, sizeof *c);
    c->fail_after = -1;
}

static void *ca_alloc(size_t size, size_t align, void *user) {
    count_alloc *c = (count_alloc *)user;
    if (c->fail_after == 0 || c->live_n == CA_MAX_LIVE) {
        ++c->refused;
        return NULL;
    }
    if (c->fail_after > 0) --c->fail_after;
    if (align < sizeof(void *)) align = sizeof(void *);
    unsigned char *raw = (unsigned char *)malloc(size + align);
    if (!raw) return NULL;
    uintptr_t p = ((uintptr_t)raw + align - 1) & ~(uintptr_t)(align - 1);
    memset((void *)p, 0xCD, size);
    c->live[c->live_n].user_ptr = (void *)p;
    c->live[c->live_n].raw = raw;
    c->live[c->live_n].size = size;
    ++c->live_n;
    ++c->allocs;
    return (void *)p;
}

static void ca_free(void *ptr, size_t size, void *user) {
    count_alloc *c = (count_alloc *)user;
    for (int i = 0; i < c->live_n; ++i) {
        if (c->live[i].user_ptr == ptr) {
            if (c->live[i].size != size) ++c->bad_frees;
            free(c->live[i].raw);
            c->live[i] = c->live[--c->live_n];
            ++c->frees;
            return;
        }
    }
    ++c->bad_frees; /* not ours, or freed twice */
}

static void ca_check_clean(const char *name, const count_alloc *c) {
    CHECK(c->live_n == 0, "%s: %d allocation(s) leaked", name, c->live_n);
    CHECK(c->allocs == c->frees, "%s: %d allocs but %d frees", name, c->allocs, c->frees);
    CHECK(c->bad_frees == 0, "%s: %d frees of unknown pointers or with the wrong size", name, c->bad_frees);
}

static void ca_release_all(count_alloc *c) {
    for (int i = 0; i < c->live_n; ++i) free(c->live[i].raw);
    c->live_n = 0;
}

/* -------------------------------------------------- the raycast callback */

/* What the test callback answers. */
enum {
    CB_GROUND,  /* a plane at y = kGroundY, normal up */
    CB_MISS,    /* every ray misses */
    CB_FAIL,    /* returns fail_code (non-zero) after scribbling on the hits */
    CB_SYNTH,   /* a consistent hit halfway along every ray, then broken by `hostile` */
};

enum {
    H_NONE,           /* a valid hit: the control */
    H_HIT_7,          /* hit = 7 */
    H_HIT_MINUS_1,    /* hit = -1 */
    H_DIST_NEG,       /* distance -0.1 m, point consistent (behind the origin) */
    H_DIST_NEG_RAW,   /* distance -1 raw */
    H_DIST_PAST,      /* distance max_distance + 0.1 m, point consistent */
    H_DIST_PAST_RAW,  /* distance max_distance + 1 raw, point consistent */
    H_POINT_SIDE,     /* point 2 cm off the ray sideways */
    H_POINT_ALONG,    /* point 2 cm further along the ray than distance says */
    H_NORMAL_ZERO,    /* zero normal */
    H_NORMAL_AWAY,    /* normal = ray direction */
    H_NORMAL_AWAY_BIG,/* normal = 50 * ray direction */
    H_COUNT
};

static const char *const kHostileNames[H_COUNT] = {
    "valid hit (control)", "hit = 7", "hit = -1", "distance -0.1 m", "distance -1 raw",
    "distance max + 0.1 m", "distance max + 1 raw", "point 2 cm beside the ray",
    "point 2 cm along the ray from distance", "zero normal", "normal facing away",
    "normal facing away, long"};

typedef struct cb_ctl {
    int mode;
    int hostile;
    int32_t fail_code;
    int calls;
} cb_ctl;

static const mfp_fixed kGroundY = 3277; /* 0.05 m */

static mfp_vec3 along(mfp_vec3 o, mfp_vec3 d, mfp_fixed t) {
    return v3((mfp_fixed)(o.x + (int64_t)d.x * t / ONE), (mfp_fixed)(o.y + (int64_t)d.y * t / ONE),
              (mfp_fixed)(o.z + (int64_t)d.z * t / ONE));
}

static int32_t test_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    cb_ctl *cb = (cb_ctl *)user;
    ++cb->calls;
    for (int32_t i = 0; i < count; ++i) {
        const mfp_ray *r = &rays[i];
        mfp_hit *h = &hits[i];
        memset(h, 0, sizeof *h);
        switch (cb->mode) {
            case CB_GROUND:
                if (r->direction.y < 0 && r->origin.y >= kGroundY) {
                    int64_t t = ((int64_t)(r->origin.y - kGroundY) * ONE) / -(int64_t)r->direction.y;
                    if (t <= r->max_distance) {
                        h->hit = 1;
                        h->distance = (mfp_fixed)t;
                        h->point = along(r->origin, r->direction, (mfp_fixed)t);
                        h->point.y = kGroundY;
                        h->normal = v3(0, ONE, 0);
                    }
                }
                break;
            case CB_MISS: break;
            case CB_FAIL:
                memset(h, 0x5A, sizeof *h);
                break;
            case CB_SYNTH: {
                mfp_fixed t = r->max_distance / 2;
                h->hit = 1;
                h->distance = t;
                h->point = along(r->origin, r->direction, t);
                h->normal = v3(-r->direction.x * 3, -r->direction.y * 3, -r->direction.z * 3);
                switch (cb->hostile) {
                    case H_NONE: break;
                    case H_HIT_7: h->hit = 7; break;
                    case H_HIT_MINUS_1: h->hit = -1; break;
                    case H_DIST_NEG:
                        h->distance = -FXD(0.1);
                        h->point = along(r->origin, r->direction, h->distance);
                        break;
                    case H_DIST_NEG_RAW:
                        h->distance = -1;
                        h->point = r->origin;
                        break;
                    case H_DIST_PAST:
                        h->distance = r->max_distance + FXD(0.1);
                        h->point = along(r->origin, r->direction, h->distance);
                        break;
                    case H_DIST_PAST_RAW:
                        h->distance = r->max_distance + 1;
                        h->point = along(r->origin, r->direction, h->distance);
                        break;
                    case H_POINT_SIDE: /* the rays go along -up = -y here */
                        h->point.x += FXD(0.02);
                        break;
                    case H_POINT_ALONG: h->point = along(r->origin, r->direction, t + FXD(0.02)); break;
                    case H_NORMAL_ZERO: h->normal = v3(0, 0, 0); break;
                    case H_NORMAL_AWAY: h->normal = r->direction; break;
                    case H_NORMAL_AWAY_BIG:
                        h->normal = v3(r->direction.x * 50, r->direction.y * 50, r->direction.z * 50);
                        break;
                    default: break;
                }
                break;
            }
            default: break;
        }
    }
    return cb->mode == CB_FAIL ? cb->fail_code : 0;
}

/* ------------------------------------------- the base character and input */

/* Present limbs: left foot, right foot, right hand. The left hand is absent. */
static const int32_t kPresent[3] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_RIGHT_HAND};
#define ABSENT_LIMB MFP_LIMB_LEFT_HAND

static void base_limb_def(mfp_limb_def *d, int32_t limb) {
    mfp_limb_def_default(d, limb);
    if (limb == MFP_LIMB_LEFT_FOOT || limb == MFP_LIMB_RIGHT_HAND) d->debug_rays = 1;
    if (limb == MFP_LIMB_RIGHT_FOOT) d->plant_foot = 0;
    if (limb == MFP_LIMB_RIGHT_HAND) d->transition_time = FXD(0.1);
}

static void base_limb_defs(mfp_limb_def out[3]) {
    for (int i = 0; i < 3; ++i) base_limb_def(&out[i], kPresent[i]);
}

static void base_input(mfp_frame_input *in, int k) {
    memset(in, 0, sizeof *in);
    in->struct_size = sizeof(mfp_frame_input);
    in->dt = ONE / 60;
    const mfp_fixed z = k * FXD(0.03);
    in->root_position = v3(0, ONE, z);
    in->root_rotation = kIdentity;
    for (int id = 0; id < MFP_LIMB_COUNT; ++id) {
        mfp_limb_pose *p = &in->limbs[id];
        const mfp_fixed x = (id & 1) ? FXD(0.1) : -FXD(0.1);
        if (id < 2) { /* feet */
            p->foot_position = v3(x, FXD(0.1) + k * 64, z + (id ? 0 : FXD(0.02)));
            p->knee_position = v3(x, FXD(0.5), z + FXD(0.05));
            p->hip_position = v3(x, FXD(0.9), z);
        } else { /* hands, near the ground too */
            p->foot_position = v3(4 * x, FXD(0.12), z + FXD(0.2));
            p->knee_position = v3(4 * x, FXD(0.5), z + FXD(0.2));
            p->hip_position = v3(3 * x, FXD(1.4), z);
        }
        /* a small yaw about y: not the identity, still unit */
        p->foot_rotation = q4(0, FXD(0.0499792), 0, FXD(0.9987503));
    }
}

static void fill_output(mfp_frame_output *o) {
    memset(o, 0xA5, sizeof *o);
    o->struct_size = sizeof(mfp_frame_output);
}

/* Everything the getters show. */
typedef struct snapshot {
    mfp_status limb_def_st[MFP_LIMB_COUNT];
    mfp_limb_def limb_def[MFP_LIMB_COUNT];
    mfp_status active_st[MFP_LIMB_COUNT];
    int32_t active[MFP_LIMB_COUNT];
    mfp_status blend_st[MFP_LIMB_COUNT];
    mfp_fixed blend[MFP_LIMB_COUNT];
    mfp_status pelvis_st;
    mfp_pelvis_def pelvis;
    mfp_status mask_st;
    uint32_t mask;
    mfp_status rays_st;
    int32_t ray_count;
    mfp_debug_ray rays[64];
} snapshot;

static void take_snapshot(const mfp_character *ch, snapshot *s) {
    memset(s, 0, sizeof *s);
    for (int id = 0; id < MFP_LIMB_COUNT; ++id) {
        mfp_limb_def_default(&s->limb_def[id], id);
        s->limb_def_st[id] = mfp_get_limb_def(ch, id, &s->limb_def[id]);
        s->active_st[id] = mfp_is_limb_active(ch, id, &s->active[id]);
        s->blend_st[id] = mfp_get_plant_blend_weight(ch, id, &s->blend[id]);
    }
    mfp_pelvis_def_default(&s->pelvis);
    s->pelvis_st = mfp_get_pelvis_def(ch, &s->pelvis);
    s->mask_st = mfp_get_layer_mask(ch, &s->mask);
    s->rays_st = mfp_get_debug_rays(ch, s->rays, NELEM(s->rays), &s->ray_count);
}

static void compare_snapshots(const char *name, const char *when, const snapshot *a, const snapshot *b) {
    if (memcmp(a, b, sizeof *a) == 0) return;
    for (int id = 0; id < MFP_LIMB_COUNT; ++id) {
        CHECK(a->limb_def_st[id] == b->limb_def_st[id] &&
                  memcmp(&a->limb_def[id], &b->limb_def[id], sizeof a->limb_def[id]) == 0,
              "%s: %s: mfp_get_limb_def(limb %d) differs", name, when, id);
        CHECK(a->active_st[id] == b->active_st[id] && a->active[id] == b->active[id],
              "%s: %s: mfp_is_limb_active(limb %d) differs", name, when, id);
        CHECK(a->blend_st[id] == b->blend_st[id] && a->blend[id] == b->blend[id],
              "%s: %s: mfp_get_plant_blend_weight(limb %d) differs", name, when, id);
    }
    CHECK(a->pelvis_st == b->pelvis_st && memcmp(&a->pelvis, &b->pelvis, sizeof a->pelvis) == 0,
          "%s: %s: mfp_get_pelvis_def differs", name, when);
    CHECK(a->mask_st == b->mask_st && a->mask == b->mask, "%s: %s: mfp_get_layer_mask differs", name, when);
    CHECK(a->rays_st == b->rays_st && a->ray_count == b->ray_count &&
              memcmp(a->rays, b->rays, sizeof a->rays) == 0,
          "%s: %s: mfp_get_debug_rays differs", name, when);
}

/* ---------------------------------------------------------------- twins */

typedef struct twin {
    count_alloc ca;
    mfp_allocator allocator;
    cb_ctl cb;
    mfp_context *ctx;
    mfp_character *a, *b; /* a gets the bad call, b never does */
    snapshot before;
} twin;

static mfp_context *make_context(count_alloc *ca, mfp_allocator *allocator, cb_ctl *cb) {
    ca_init(ca);
    allocator->alloc = ca_alloc;
    allocator->free = ca_free;
    allocator->user = ca;
    memset(cb, 0, sizeof *cb);
    cb->mode = CB_GROUND;
    mfp_context_def def;
    mfp_context_def_default(&def);
    def.raycast = test_raycast;
    def.raycast_user = cb;
    def.allocator = allocator;
    mfp_context *ctx = NULL;
    assert_int_equal(mfp_context_create(&def, &ctx), MFP_OK);
    assert_non_null(ctx);
    return ctx;
}

static mfp_character *make_base_character(mfp_context *ctx) {
    mfp_limb_def limbs[3];
    base_limb_defs(limbs);
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.limb_count = 3;
    def.limbs = limbs;
    mfp_character *ch = NULL;
    assert_int_equal(mfp_character_create(ctx, &def, &ch), MFP_OK);
    assert_non_null(ch);
    return ch;
}

/* Two identical characters with some history: a couple of steps on the
   ground, a plant blend weight half way, the right foot switched off, a
   layer mask. */
static void twin_setup(twin *t) {
    t->ctx = make_context(&t->ca, &t->allocator, &t->cb);
    t->a = make_base_character(t->ctx);
    t->b = make_base_character(t->ctx);
    mfp_character *both[2] = {t->a, t->b};
    for (int i = 0; i < 2; ++i) {
        mfp_character *ch = both[i];
        for (int k = 0; k < 2; ++k) {
            mfp_frame_input in;
            mfp_frame_output out;
            base_input(&in, k);
            fill_output(&out);
            assert_int_equal(mfp_step(ch, &in, &out), MFP_OK);
        }
        assert_int_equal(mfp_set_plant_blend_weight(ch, MFP_LIMB_LEFT_FOOT, ONE / 2), MFP_OK);
        assert_int_equal(mfp_set_plant_blend_weight(ch, MFP_LIMB_RIGHT_HAND, ONE / 4), MFP_OK);
        assert_int_equal(mfp_set_limb_active(ch, MFP_LIMB_RIGHT_FOOT, 0), MFP_OK);
        assert_int_equal(mfp_set_layer_mask(ch, 0x00FF00F3u), MFP_OK);
    }
    take_snapshot(t->a, &t->before);
}

/* After the bad call on a: a reads back as before, and a and b stay
   bit-identical over a few more steps. */
static void twin_verify(twin *t, const char *name) {
    snapshot sa, sb;
    take_snapshot(t->a, &sa);
    compare_snapshots(name, "after the failed call", &t->before, &sa);
    for (int k = 2; k < 6; ++k) {
        mfp_frame_input in;
        mfp_frame_output oa, ob;
        base_input(&in, k);
        fill_output(&oa);
        fill_output(&ob);
        t->cb.mode = CB_GROUND;
        mfp_status sta = mfp_step(t->a, &in, &oa);
        mfp_status stb = mfp_step(t->b, &in, &ob);
        if (sta != MFP_OK || stb != MFP_OK) {
            failf("%s: stepping the twins afterwards failed (%s, %s)", name, mfp_status_name(sta),
                  mfp_status_name(stb));
            return;
        }
        if (memcmp(&oa, &ob, sizeof oa) != 0) {
            failf("%s: step %d afterwards: mfp_frame_output differs from the twin's", name, k);
            return;
        }
        take_snapshot(t->a, &sa);
        take_snapshot(t->b, &sb);
        if (memcmp(&sa, &sb, sizeof sa) != 0) {
            compare_snapshots(name, "stepping afterwards, vs the twin", &sb, &sa);
            return;
        }
    }
    t->before = sa; /* for a further bad call on the same pair */
}

static void twin_teardown(twin *t, const char *name) {
    mfp_context_destroy(t->ctx);
    ca_check_clean(name, &t->ca);
    ca_release_all(&t->ca);
}

/* ------------------------------------------------- limb definition table */

typedef struct field_write {
    size_t off;
    int32_t val;
} field_write;

typedef struct field_case {
    const char *name;
    mfp_status want;
    int n;
    field_write w[3];
} field_case;

static void apply_writes(void *obj, const field_case *c) {
    for (int i = 0; i < c->n; ++i) memcpy((char *)obj + c->w[i].off, &c->w[i].val, sizeof(int32_t));
}

#define LOFF(f) offsetof(mfp_limb_def, f)
#define LW1(f, v) 1, {{LOFF(f), (int32_t)(v)}}
#define LV3(f, vx, vy, vz) 3, {{LOFF(f.x), (vx)}, {LOFF(f.y), (vy)}, {LOFF(f.z), (vz)}}

static const field_case kLimbCases[] = {
    {"limb_def struct_size 0", MFP_ERR_STRUCT_SIZE, LW1(struct_size, 0)},
    {"limb_def struct_size - 4", MFP_ERR_STRUCT_SIZE, LW1(struct_size, sizeof(mfp_limb_def) - 4)},
    {"limb_def struct_size + 4", MFP_ERR_STRUCT_SIZE, LW1(struct_size, sizeof(mfp_limb_def) + 4)},
    {"limb_def struct_size 0xFFFFFFFF", MFP_ERR_STRUCT_SIZE, LW1(struct_size, -1)},
    {"limb_def limb -1", MFP_ERR_INVALID_ARG, LW1(limb, -1)},
    {"limb_def limb 4", MFP_ERR_INVALID_ARG, LW1(limb, 4)},
    {"limb_def limb INT32_MIN", MFP_ERR_INVALID_ARG, LW1(limb, INT32_MIN)},
    {"limb_def plant_foot 2", MFP_ERR_INVALID_ARG, LW1(plant_foot, 2)},
    {"limb_def plant_foot -1", MFP_ERR_INVALID_ARG, LW1(plant_foot, -1)},
    {"limb_def auto_extra_ray_distance 2", MFP_ERR_INVALID_ARG, LW1(auto_extra_ray_distance, 2)},
    {"limb_def auto_extra_ray_distance -1", MFP_ERR_INVALID_ARG, LW1(auto_extra_ray_distance, -1)},
    {"limb_def debug_rays 2", MFP_ERR_INVALID_ARG, LW1(debug_rays, 2)},
    {"limb_def debug_rays INT32_MIN", MFP_ERR_INVALID_ARG, LW1(debug_rays, INT32_MIN)},
    {"limb_def solve_leg 2", MFP_ERR_INVALID_ARG, LW1(solve_leg, 2)},
    {"limb_def solve_leg -1", MFP_ERR_INVALID_ARG, LW1(solve_leg, -1)},
    {"limb_def forward zero", MFP_ERR_INVALID_ARG, LV3(forward, 0, 0, 0)},
    {"limb_def up zero", MFP_ERR_INVALID_ARG, LV3(up, 0, 0, 0)},
    {"limb_def disable_plant_distance -1 raw", MFP_ERR_RANGE, LW1(disable_plant_distance, -1)},
    {"limb_def disable_plant_distance max + 1 raw", MFP_ERR_RANGE, LW1(disable_plant_distance, MAXLEN + 1)},
    {"limb_def disable_plant_angle -1 raw", MFP_ERR_RANGE, LW1(disable_plant_angle, -1)},
    {"limb_def disable_plant_angle 180 + 1 raw", MFP_ERR_RANGE, LW1(disable_plant_angle, 180 * ONE + 1)},
    {"limb_def ik_hint_offset.x max + 1 raw", MFP_ERR_RANGE, LW1(ik_hint_offset.x, MAXLEN + 1)},
    {"limb_def ik_hint_offset.y -max - 1 raw", MFP_ERR_RANGE, LW1(ik_hint_offset.y, -MAXLEN - 1)},
    {"limb_def ik_hint_offset.z INT32_MIN", MFP_ERR_RANGE, LW1(ik_hint_offset.z, INT32_MIN)},
    {"limb_def foot_offset_distance -1 raw", MFP_ERR_RANGE, LW1(foot_offset_distance, -1)},
    {"limb_def foot_offset_distance max + 1 raw", MFP_ERR_RANGE, LW1(foot_offset_distance, MAXLEN + 1)},
    {"limb_def foot_length 0", MFP_ERR_RANGE, LW1(foot_length, 0)},
    {"limb_def foot_length -1 m", MFP_ERR_RANGE, LW1(foot_length, -ONE)},
    {"limb_def foot_length max + 1 raw", MFP_ERR_RANGE, LW1(foot_length, MAXLEN + 1)},
    {"limb_def foot_half_width 0", MFP_ERR_RANGE, LW1(foot_half_width, 0)},
    {"limb_def foot_half_width -1 raw", MFP_ERR_RANGE, LW1(foot_half_width, -1)},
    {"limb_def foot_half_width max + 1 raw", MFP_ERR_RANGE, LW1(foot_half_width, MAXLEN + 1)},
    {"limb_def foot_height -1 raw", MFP_ERR_RANGE, LW1(foot_height, -1)},
    {"limb_def foot_height max + 1 raw", MFP_ERR_RANGE, LW1(foot_height, MAXLEN + 1)},
    {"limb_def foot_rotation_limit -1 raw", MFP_ERR_RANGE, LW1(foot_rotation_limit, -1)},
    {"limb_def foot_rotation_limit 89 + 1 raw", MFP_ERR_RANGE, LW1(foot_rotation_limit, 89 * ONE + 1)},
    {"limb_def foot_rotation_limit 90", MFP_ERR_RANGE, LW1(foot_rotation_limit, 90 * ONE)},
    {"limb_def transition_time -1 raw", MFP_ERR_RANGE, LW1(transition_time, -1)},
    {"limb_def transition_time max + 1 raw", MFP_ERR_RANGE, LW1(transition_time, MAXLEN + 1)},
    {"limb_def extra_ray_distance -1 raw", MFP_ERR_RANGE, LW1(extra_ray_distance, -1)},
    {"limb_def extra_ray_distance max + 1 raw", MFP_ERR_RANGE, LW1(extra_ray_distance, MAXLEN + 1)},
    {"limb_def foot_ground_threshold -1 raw", MFP_ERR_RANGE, LW1(foot_ground_threshold, -1)},
    {"limb_def foot_ground_threshold max + 1 raw", MFP_ERR_RANGE, LW1(foot_ground_threshold, MAXLEN + 1)},
    {"limb_def extra_ray_distance_min -1 raw", MFP_ERR_RANGE, LW1(extra_ray_distance_min, -1)},
    {"limb_def extra_ray_distance_max -1 raw", MFP_ERR_RANGE, LW1(extra_ray_distance_max, -1)},
    {"limb_def extra_ray_distance_max max + 1 raw", MFP_ERR_RANGE, LW1(extra_ray_distance_max, MAXLEN + 1)},
    {"limb_def extra_ray_distance min > max (1.5 > 1)", MFP_ERR_RANGE,
     2, {{LOFF(extra_ray_distance_min), 3 * ONE / 2}, {LOFF(extra_ray_distance_max), ONE}}},
    {"limb_def extra_ray_distance min = max + 1 raw", MFP_ERR_RANGE,
     2, {{LOFF(extra_ray_distance_min), ONE + 1}, {LOFF(extra_ray_distance_max), ONE}}},
    {"limb_def leg_soften -1 raw", MFP_ERR_RANGE, LW1(leg_soften, -1)},
    {"limb_def leg_soften 1 + 1 raw", MFP_ERR_RANGE, LW1(leg_soften, ONE + 1)},
};

/* Valid edge values: each must be accepted (so the rejections above are of
   the boundary, not of something else). */
static const field_case kLimbAccepted[] = {
    {"limb_def disable_plant_distance max", MFP_OK, LW1(disable_plant_distance, MAXLEN)},
    {"limb_def disable_plant_angle 180", MFP_OK, LW1(disable_plant_angle, 180 * ONE)},
    {"limb_def ik_hint_offset -max", MFP_OK, LV3(ik_hint_offset, -MAXLEN, MAXLEN, -MAXLEN)},
    {"limb_def foot_length 1 raw", MFP_OK, LW1(foot_length, 1)},
    {"limb_def foot_rotation_limit 89", MFP_OK, LW1(foot_rotation_limit, 89 * ONE)},
    {"limb_def foot_rotation_limit 0", MFP_OK, LW1(foot_rotation_limit, 0)},
    {"limb_def transition_time 0", MFP_OK, LW1(transition_time, 0)},
    {"limb_def extra_ray_distance min = max", MFP_OK,
     2, {{LOFF(extra_ray_distance_min), ONE}, {LOFF(extra_ray_distance_max), ONE}}},
    {"limb_def leg_soften 1", MFP_OK, LW1(leg_soften, ONE)},
    {"limb_def up (0,0,1 raw)", MFP_OK, LV3(up, 0, 0, 1)},
};

#define POFF(f) offsetof(mfp_pelvis_def, f)
#define PW1(f, v) 1, {{POFF(f), (int32_t)(v)}}

static const field_case kPelvisCases[] = {
    {"pelvis_def struct_size 0", MFP_ERR_STRUCT_SIZE, PW1(struct_size, 0)},
    {"pelvis_def struct_size - 4", MFP_ERR_STRUCT_SIZE, PW1(struct_size, sizeof(mfp_pelvis_def) - 4)},
    {"pelvis_def struct_size + 4", MFP_ERR_STRUCT_SIZE, PW1(struct_size, sizeof(mfp_pelvis_def) + 4)},
    {"pelvis_def adjust_vertically 2", MFP_ERR_INVALID_ARG, PW1(adjust_vertically, 2)},
    {"pelvis_def adjust_vertically -1", MFP_ERR_INVALID_ARG, PW1(adjust_vertically, -1)},
    {"pelvis_def damp 2", MFP_ERR_INVALID_ARG, PW1(damp, 2)},
    {"pelvis_def damp INT32_MIN", MFP_ERR_INVALID_ARG, PW1(damp, INT32_MIN)},
    {"pelvis_def max_leg_length 0", MFP_ERR_RANGE, 2, {{POFF(max_leg_length), 0}, {POFF(min_leg_length), 0}}},
    {"pelvis_def max_leg_length -1 m", MFP_ERR_RANGE, 2, {{POFF(max_leg_length), -ONE}, {POFF(min_leg_length), 0}}},
    {"pelvis_def max_leg_length max + 1 raw", MFP_ERR_RANGE, PW1(max_leg_length, MAXLEN + 1)},
    {"pelvis_def min_leg_length -1 raw", MFP_ERR_RANGE, PW1(min_leg_length, -1)},
    {"pelvis_def min_leg_length > max_leg_length", MFP_ERR_RANGE,
     2, {{POFF(min_leg_length), ONE + 1}, {POFF(max_leg_length), ONE}}},
    {"pelvis_def adjust_speed -1 raw", MFP_ERR_RANGE, PW1(adjust_speed, -1)},
    {"pelvis_def adjust_speed max + 1 raw", MFP_ERR_RANGE, PW1(adjust_speed, MAXLEN + 1)},
};

static const field_case kPelvisAccepted[] = {
    {"pelvis_def max_leg_length max", MFP_OK, PW1(max_leg_length, MAXLEN)},
    {"pelvis_def min_leg_length = max_leg_length", MFP_OK,
     2, {{POFF(min_leg_length), ONE}, {POFF(max_leg_length), ONE}}},
    {"pelvis_def min_leg_length 0", MFP_OK, PW1(min_leg_length, 0)},
    {"pelvis_def adjust_speed 0", MFP_OK, PW1(adjust_speed, 0)},
    {"pelvis_def adjust_speed max", MFP_OK, PW1(adjust_speed, MAXLEN)},
};

/* mfp_set_limb_def and mfp_set_pelvis_def with each bad definition. */
static void test_set_defs(void **state) {
    (void)state;
    begin_test();
    char name[160];
    static const int32_t kTargets[2] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT}; /* active, inactive */
    for (int ti = 0; ti < 2; ++ti) {
        for (int i = 0; i < NELEM(kLimbCases); ++i) {
            twin t;
            twin_setup(&t);
            mfp_limb_def d;
            base_limb_def(&d, kTargets[ti]);
            apply_writes(&d, &kLimbCases[i]);
            mfp_limb_def copy = d;
            snprintf(name, sizeof name, "mfp_set_limb_def(limb %d): %s", (int)kTargets[ti], kLimbCases[i].name);
            ++g_cases;
            expect_status(name, mfp_set_limb_def(t.a, &d), kLimbCases[i].want);
            CHECK(memcmp(&copy, &d, sizeof d) == 0, "%s: the const input was modified", name);
            twin_verify(&t, name);
            twin_teardown(&t, name);
        }
    }
    {
        twin t;
        twin_setup(&t);
        mfp_limb_def d;
        base_limb_def(&d, ABSENT_LIMB);
        ++g_cases;
        expect_status("mfp_set_limb_def: valid def for the absent limb", mfp_set_limb_def(t.a, &d),
                      MFP_ERR_NO_LIMB);
        twin_verify(&t, "mfp_set_limb_def: valid def for the absent limb");
        ++g_cases;
        expect_status("mfp_set_limb_def: NULL def", mfp_set_limb_def(t.a, NULL), MFP_ERR_NULL);
        twin_verify(&t, "mfp_set_limb_def: NULL def");
        base_limb_def(&d, MFP_LIMB_LEFT_FOOT);
        ++g_cases;
        expect_status("mfp_set_limb_def: NULL character", mfp_set_limb_def(NULL, &d), MFP_ERR_NULL);
        twin_verify(&t, "mfp_set_limb_def: NULL character");
        twin_teardown(&t, "mfp_set_limb_def misc");
    }
    for (int i = 0; i < NELEM(kLimbAccepted); ++i) {
        twin t;
        twin_setup(&t);
        mfp_limb_def d;
        base_limb_def(&d, MFP_LIMB_LEFT_FOOT);
        apply_writes(&d, &kLimbAccepted[i]);
        snprintf(name, sizeof name, "mfp_set_limb_def (accepted): %s", kLimbAccepted[i].name);
        ++g_cases;
        expect_status(name, mfp_set_limb_def(t.a, &d), MFP_OK);
        mfp_limb_def back;
        mfp_limb_def_default(&back, 0);
        expect_status(name, mfp_get_limb_def(t.a, MFP_LIMB_LEFT_FOOT, &back), MFP_OK);
        CHECK(memcmp(&back, &d, sizeof d) == 0, "%s: does not read back as set", name);
        twin_teardown(&t, name);
    }

    for (int i = 0; i < NELEM(kPelvisCases); ++i) {
        twin t;
        twin_setup(&t);
        mfp_pelvis_def d;
        mfp_pelvis_def_default(&d);
        d.adjust_speed = 2 * ONE; /* differs from the character's, so a partial write shows */
        d.min_leg_length = FXD(0.3);
        apply_writes(&d, &kPelvisCases[i]);
        snprintf(name, sizeof name, "mfp_set_pelvis_def: %s", kPelvisCases[i].name);
        ++g_cases;
        expect_status(name, mfp_set_pelvis_def(t.a, &d), kPelvisCases[i].want);
        twin_verify(&t, name);
        twin_teardown(&t, name);
    }
    {
        twin t;
        twin_setup(&t);
        mfp_pelvis_def d;
        mfp_pelvis_def_default(&d);
        ++g_cases;
        expect_status("mfp_set_pelvis_def: NULL def", mfp_set_pelvis_def(t.a, NULL), MFP_ERR_NULL);
        twin_verify(&t, "mfp_set_pelvis_def: NULL def");
        ++g_cases;
        expect_status("mfp_set_pelvis_def: NULL character", mfp_set_pelvis_def(NULL, &d), MFP_ERR_NULL);
        twin_verify(&t, "mfp_set_pelvis_def: NULL character");
        twin_teardown(&t, "mfp_set_pelvis_def misc");
    }
    for (int i = 0; i < NELEM(kPelvisAccepted); ++i) {
        twin t;
        twin_setup(&t);
        mfp_pelvis_def d;
        mfp_pelvis_def_default(&d);
        apply_writes(&d, &kPelvisAccepted[i]);
        snprintf(name, sizeof name, "mfp_set_pelvis_def (accepted): %s", kPelvisAccepted[i].name);
        ++g_cases;
        expect_status(name, mfp_set_pelvis_def(t.a, &d), MFP_OK);
        twin_teardown(&t, name);
    }
    end_test("set_limb_def / set_pelvis_def");
}

/* ---------------------------------------------------- character creation */

typedef struct create_env {
    count_alloc ca;
    mfp_allocator allocator;
    cb_ctl cb;
    mfp_context *ctx;
} create_env;

/* mfp_character_create must fail with want, leave *out alone and allocate
   nothing that stays allocated. */
static void expect_create_fails(create_env *e, const char *name, mfp_context *ctx, const mfp_character_def *def,
                                int null_out, mfp_status want) {
    mfp_character *out;
    memset(&out, 0xA5, sizeof out);
    mfp_character *const sentinel = out;
    const int live = e->ca.live_n;
    ++g_cases;
    expect_status(name, mfp_character_create(ctx, def, null_out ? NULL : &out), want);
    CHECK(out == sentinel, "%s: *out was written", name);
    CHECK(e->ca.live_n == live, "%s: %d allocation(s) left behind", name, e->ca.live_n - live);
}

static void test_character_create(void **state) {
    (void)state;
    begin_test();
    create_env e;
    e.ctx = make_context(&e.ca, &e.allocator, &e.cb);
    char name[160];
    mfp_limb_def limbs[5];
    mfp_character_def def;

    /* A bad limb definition, first or last in the array. */
    for (int slot = 0; slot < 3; slot += 2) {
        for (int i = 0; i < NELEM(kLimbCases); ++i) {
            base_limb_defs(limbs);
            apply_writes(&limbs[slot], &kLimbCases[i]);
            mfp_character_def_default(&def);
            def.limb_count = 3;
            def.limbs = limbs;
            snprintf(name, sizeof name, "mfp_character_create, limbs[%d]: %s", slot, kLimbCases[i].name);
            expect_create_fails(&e, name, e.ctx, &def, 0, kLimbCases[i].want);
        }
    }
    /* A bad pelvis definition. */
    for (int i = 0; i < NELEM(kPelvisCases); ++i) {
        mfp_pelvis_def p;
        mfp_pelvis_def_default(&p);
        apply_writes(&p, &kPelvisCases[i]);
        base_limb_defs(limbs);
        mfp_character_def_default(&def);
        def.limb_count = 3;
        def.limbs = limbs;
        def.pelvis = &p;
        snprintf(name, sizeof name, "mfp_character_create, pelvis: %s", kPelvisCases[i].name);
        expect_create_fails(&e, name, e.ctx, &def, 0, kPelvisCases[i].want);
    }

    /* The character definition itself. */
    struct {
        const char *name;
        int kind;
        mfp_status want;
    } const kDefCases[] = {
        {"struct_size 0", 0, MFP_ERR_STRUCT_SIZE},
        {"struct_size - 4", 1, MFP_ERR_STRUCT_SIZE},
        {"struct_size + 4", 2, MFP_ERR_STRUCT_SIZE},
        {"limb_count 0", 3, MFP_ERR_RANGE},
        {"limb_count 5", 4, MFP_ERR_RANGE},
        {"limb_count -1", 5, MFP_ERR_RANGE},
        {"limb_count INT32_MAX", 6, MFP_ERR_RANGE},
        {"limbs NULL", 7, MFP_ERR_NULL},
        {"duplicate ids {0, 0}", 8, MFP_ERR_INVALID_ARG},
        {"duplicate ids {0, 1, 3, 1}", 9, MFP_ERR_INVALID_ARG},
        {"duplicate ids {3, 3, 3}", 10, MFP_ERR_INVALID_ARG},
        {"NULL context", 11, MFP_ERR_NULL},
        {"NULL def", 12, MFP_ERR_NULL},
        {"NULL out", 13, MFP_ERR_NULL},
    };
    for (int i = 0; i < NELEM(kDefCases); ++i) {
        for (int k = 0; k < 5; ++k) base_limb_def(&limbs[k], k % 4);
        base_limb_defs(limbs);
        mfp_character_def_default(&def);
        def.limb_count = 3;
        def.limbs = limbs;
        mfp_context *ctx = e.ctx;
        const mfp_character_def *dp = &def;
        int null_out = 0;
        switch (kDefCases[i].kind) {
            case 0: def.struct_size = 0; break;
            case 1: def.struct_size = sizeof def - 4; break;
            case 2: def.struct_size = sizeof def + 4; break;
            case 3: def.limb_count = 0; break;
            case 4:
                for (int k = 0; k < 5; ++k) base_limb_def(&limbs[k], k % 4);
                def.limb_count = 5;
                break;
            case 5: def.limb_count = -1; break;
            case 6: def.limb_count = INT32_MAX; break;
            case 7: def.limbs = NULL; break;
            case 8:
                base_limb_def(&limbs[1], 0);
                def.limb_count = 2;
                break;
            case 9:
                base_limb_def(&limbs[3], 1);
                def.limb_count = 4;
                break;
            case 10:
                for (int k = 0; k < 3; ++k) base_limb_def(&limbs[k], 3);
                break;
            case 11: ctx = NULL; break;
            case 12: dp = NULL; break;
            case 13: null_out = 1; break;
            default: break;
        }
        snprintf(name, sizeof name, "mfp_character_create: %s", kDefCases[i].name);
        expect_create_fails(&e, name, ctx, dp, null_out, kDefCases[i].want);
    }

    /* Controls: the base definition, one limb, four limbs, NULL pelvis. */
    {
        mfp_character *ch = NULL;
        base_limb_defs(limbs);
        mfp_character_def_default(&def);
        def.limb_count = 1;
        def.limbs = limbs;
        ++g_cases;
        expect_status("mfp_character_create (accepted): one limb", mfp_character_create(e.ctx, &def, &ch), MFP_OK);
        for (int k = 0; k < 4; ++k) base_limb_def(&limbs[k], 3 - k);
        def.limb_count = 4;
        ++g_cases;
        expect_status("mfp_character_create (accepted): four limbs, reversed",
                      mfp_character_create(e.ctx, &def, &ch), MFP_OK);
    }
    mfp_context_destroy(e.ctx);
    ca_check_clean("mfp_character_create", &e.ca);
    ca_release_all(&e.ca);
    end_test("character_create (limb_def, pelvis_def, character_def)");
}

/* ------------------------------------------------------- context creation */

static void test_context_create(void **state) {
    (void)state;
    begin_test();
    static cb_ctl cb;
    count_alloc ca;
    mfp_allocator good, no_alloc, no_free;
    struct {
        const char *name;
        int kind;
        mfp_status want;
    } const kCases[] = {
        {"NULL def", 0, MFP_ERR_NULL},
        {"NULL out", 1, MFP_ERR_NULL},
        {"struct_size 0", 2, MFP_ERR_STRUCT_SIZE},
        {"struct_size - 4", 3, MFP_ERR_STRUCT_SIZE},
        {"struct_size + 8", 4, MFP_ERR_STRUCT_SIZE},
        {"NULL raycast", 5, MFP_ERR_NULL},
        {"allocator with NULL alloc", 6, MFP_ERR_NULL},
        {"allocator with NULL free", 7, MFP_ERR_NULL},
        {"allocator with NULL alloc and free", 8, MFP_ERR_NULL},
    };
    for (int i = 0; i < NELEM(kCases); ++i) {
        char name[128];
        snprintf(name, sizeof name, "mfp_context_create: %s", kCases[i].name);
        ca_init(&ca);
        good.alloc = ca_alloc;
        good.free = ca_free;
        good.user = &ca;
        no_alloc = good;
        no_alloc.alloc = NULL;
        no_free = good;
        no_free.free = NULL;
        mfp_allocator none = good;
        none.alloc = NULL;
        none.free = NULL;
        mfp_context_def def;
        mfp_context_def_default(&def);
        def.raycast = test_raycast;
        def.raycast_user = &cb;
        def.allocator = &good;
        const mfp_context_def *dp = &def;
        mfp_context *out;
        memset(&out, 0xA5, sizeof out);
        mfp_context *const sentinel = out;
        mfp_context **op = &out;
        switch (kCases[i].kind) {
            case 0: dp = NULL; break;
            case 1: op = NULL; break;
            case 2: def.struct_size = 0; break;
            case 3: def.struct_size = sizeof def - 4; break;
            case 4: def.struct_size = sizeof def + 8; break;
            case 5: def.raycast = NULL; break;
            case 6: def.allocator = &no_alloc; break;
            case 7: def.allocator = &no_free; break;
            case 8: def.allocator = &none; break;
            default: break;
        }
        ++g_cases;
        expect_status(name, mfp_context_create(dp, op), kCases[i].want);
        CHECK(out == sentinel, "%s: *out was written", name);
        CHECK(ca.live_n == 0, "%s: allocation left behind", name);
        ca_release_all(&ca);
    }
    end_test("context_create");
}

/* ---------------------------------------------------------- out of memory */

static void test_no_memory(void **state) {
    (void)state;
    begin_test();
    static cb_ctl cb;
    count_alloc ca;
    mfp_allocator a = {ca_alloc, ca_free, NULL};
    a.user = &ca;
    mfp_context_def def;
    mfp_context_def_default(&def);
    def.raycast = test_raycast;
    def.raycast_user = &cb;
    def.allocator = &a;

    /* mfp_context_create: refuse the first k allocations' successors. */
    int succeeded = 0;
    for (long k = 0; k < 16 && !succeeded; ++k) {
        char name[96];
        snprintf(name, sizeof name, "mfp_context_create, alloc fails after %ld", k);
        ca_init(&ca);
        ca.fail_after = k;
        mfp_context *ctx;
        memset(&ctx, 0xA5, sizeof ctx);
        mfp_context *const sentinel = ctx;
        mfp_status s = mfp_context_create(&def, &ctx);
        if (s == MFP_OK) {
            CHECK(k > 0, "%s: succeeded although every allocation failed", name);
            succeeded = 1;
            mfp_context_destroy(ctx);
        } else {
            ++g_cases;
            expect_status(name, s, MFP_ERR_NO_MEMORY);
            CHECK(ctx == sentinel, "%s: *out was written", name);
        }
        ca_check_clean(name, &ca);
        ca_release_all(&ca);
    }
    CHECK(succeeded, "mfp_context_create never succeeded");

    /* mfp_character_create in a context whose allocator then fails. */
    succeeded = 0;
    for (long k = 0; k < 16 && !succeeded; ++k) {
        char name[96];
        snprintf(name, sizeof name, "mfp_character_create, alloc fails after %ld", k);
        ca_init(&ca);
        mfp_context *ctx = NULL;
        assert_int_equal(mfp_context_create(&def, &ctx), MFP_OK);
        mfp_character *other = make_base_character(ctx);
        const int live = ca.live_n;
        ca.fail_after = k;
        mfp_limb_def limbs[3];
        base_limb_defs(limbs);
        mfp_character_def cdef;
        mfp_character_def_default(&cdef);
        cdef.limb_count = 3;
        cdef.limbs = limbs;
        mfp_character *ch;
        memset(&ch, 0xA5, sizeof ch);
        mfp_character *const sentinel = ch;
        mfp_status s = mfp_character_create(ctx, &cdef, &ch);
        if (s == MFP_OK) {
            CHECK(k > 0, "%s: succeeded although every allocation failed", name);
            succeeded = 1;
            mfp_character_destroy(ch);
        } else {
            ++g_cases;
            expect_status(name, s, MFP_ERR_NO_MEMORY);
            CHECK(ch == sentinel, "%s: *out was written", name);
            CHECK(ca.live_n == live, "%s: %d allocation(s) left behind", name, ca.live_n - live);
        }
        /* The context and its other character still work. */
        ca.fail_after = -1;
        mfp_frame_input in;
        mfp_frame_output out;
        base_input(&in, 0);
        fill_output(&out);
        expect_status(name, mfp_step(other, &in, &out), MFP_OK);
        mfp_character_destroy(other);
        mfp_context_destroy(ctx);
        ca_check_clean(name, &ca);
        ca_release_all(&ca);
    }
    CHECK(succeeded, "mfp_character_create never succeeded");
    end_test("no_memory (context, character)");
}

/* ------------------------------------------------------- run-time functions */

enum {
    OP_SET_ACTIVE,
    OP_IS_ACTIVE,
    OP_SET_MASK,
    OP_GET_MASK,
    OP_ENABLE_PLANT,
    OP_DISABLE_PLANT,
    OP_SET_BLEND,
    OP_GET_BLEND,
    OP_GET_LIMB_DEF,
    OP_GET_PELVIS_DEF,
};

static const char *const kOpNames[] = {
    "mfp_set_limb_active", "mfp_is_limb_active", "mfp_set_layer_mask", "mfp_get_layer_mask",
    "mfp_enable_plant", "mfp_disable_plant", "mfp_set_plant_blend_weight", "mfp_get_plant_blend_weight",
    "mfp_get_limb_def", "mfp_get_pelvis_def"};

/* out_size: 0 the right struct_size, else one of these wrong ones. */
enum { SZ_OK, SZ_ZERO, SZ_MINUS_4, SZ_PLUS_4, SZ_MAX };

typedef struct rt_case {
    const char *what;
    int op;
    int null_ch;
    int32_t limb;
    int32_t arg;
    int null_out;
    int out_size;
    mfp_status want;
} rt_case;

#define LF MFP_LIMB_LEFT_FOOT
#define RF MFP_LIMB_RIGHT_FOOT

static const rt_case kRuntimeCases[] = {
    {"NULL character", OP_SET_ACTIVE, 1, LF, 1, 0, 0, MFP_ERR_NULL},
    {"limb -1", OP_SET_ACTIVE, 0, -1, 1, 0, 0, MFP_ERR_INVALID_ARG},
    {"limb 4", OP_SET_ACTIVE, 0, 4, 1, 0, 0, MFP_ERR_INVALID_ARG},
    {"limb INT32_MIN", OP_SET_ACTIVE, 0, INT32_MIN, 0, 0, 0, MFP_ERR_INVALID_ARG},
    {"absent limb", OP_SET_ACTIVE, 0, ABSENT_LIMB, 1, 0, 0, MFP_ERR_NO_LIMB},
    {"active 2 on an active limb", OP_SET_ACTIVE, 0, LF, 2, 0, 0, MFP_ERR_INVALID_ARG},
    {"active -1 on an active limb", OP_SET_ACTIVE, 0, LF, -1, 0, 0, MFP_ERR_INVALID_ARG},
    {"active 2 on an inactive limb", OP_SET_ACTIVE, 0, RF, 2, 0, 0, MFP_ERR_INVALID_ARG},
    {"active -1 on an inactive limb", OP_SET_ACTIVE, 0, RF, -1, 0, 0, MFP_ERR_INVALID_ARG},

    {"NULL character", OP_IS_ACTIVE, 1, LF, 0, 0, 0, MFP_ERR_NULL},
    {"limb -1", OP_IS_ACTIVE, 0, -1, 0, 0, 0, MFP_ERR_INVALID_ARG},
    {"limb 4", OP_IS_ACTIVE, 0, 4, 0, 0, 0, MFP_ERR_INVALID_ARG},
    {"absent limb", OP_IS_ACTIVE, 0, ABSENT_LIMB, 0, 0, 0, MFP_ERR_NO_LIMB},
    {"NULL out", OP_IS_ACTIVE, 0, LF, 0, 1, 0, MFP_ERR_NULL},

    {"NULL character", OP_SET_MASK, 1, 0, 0x1234, 0, 0, MFP_ERR_NULL},

    {"NULL character", OP_GET_MASK, 1, 0, 0, 0, 0, MFP_ERR_NULL},
    {"NULL out", OP_GET_MASK, 0, 0, 0, 1, 0, MFP_ERR_NULL},

    {"NULL character", OP_ENABLE_PLANT, 1, LF, ONE, 0, 0, MFP_ERR_NULL},
    {"limb -1", OP_ENABLE_PLANT, 0, -1, ONE, 0, 0, MFP_ERR_INVALID_ARG},
    {"limb 4", OP_ENABLE_PLANT, 0, 4, ONE, 0, 0, MFP_ERR_INVALID_ARG},
    {"absent limb", OP_ENABLE_PLANT, 0, ABSENT_LIMB, ONE, 0, 0, MFP_ERR_NO_LIMB},
    {"blend_speed -1 raw", OP_ENABLE_PLANT, 0, LF, -1, 0, 0, MFP_ERR_RANGE},
    {"blend_speed -1 on the inactive limb", OP_ENABLE_PLANT, 0, RF, -ONE, 0, 0, MFP_ERR_RANGE},
    {"blend_speed INT32_MIN", OP_ENABLE_PLANT, 0, LF, INT32_MIN, 0, 0, MFP_ERR_RANGE},

    {"NULL character", OP_DISABLE_PLANT, 1, LF, ONE, 0, 0, MFP_ERR_NULL},
    {"limb -1", OP_DISABLE_PLANT, 0, -1, ONE, 0, 0, MFP_ERR_INVALID_ARG},
    {"limb 4", OP_DISABLE_PLANT, 0, 4, ONE, 0, 0, MFP_ERR_INVALID_ARG},
    {"absent limb", OP_DISABLE_PLANT, 0, ABSENT_LIMB, ONE, 0, 0, MFP_ERR_NO_LIMB},
    {"blend_speed -1 raw", OP_DISABLE_PLANT, 0, LF, -1, 0, 0, MFP_ERR_RANGE},
    {"blend_speed INT32_MIN", OP_DISABLE_PLANT, 0, MFP_LIMB_RIGHT_HAND, INT32_MIN, 0, 0, MFP_ERR_RANGE},

    {"NULL character", OP_SET_BLEND, 1, LF, ONE, 0, 0, MFP_ERR_NULL},
    {"limb -1", OP_SET_BLEND, 0, -1, ONE, 0, 0, MFP_ERR_INVALID_ARG},
    {"limb 4", OP_SET_BLEND, 0, 4, ONE, 0, 0, MFP_ERR_INVALID_ARG},
    {"absent limb", OP_SET_BLEND, 0, ABSENT_LIMB, ONE, 0, 0, MFP_ERR_NO_LIMB},
    {"weight -1 raw", OP_SET_BLEND, 0, LF, -1, 0, 0, MFP_ERR_RANGE},
    {"weight 1 + 1 raw", OP_SET_BLEND, 0, LF, ONE + 1, 0, 0, MFP_ERR_RANGE},
    {"weight INT32_MAX", OP_SET_BLEND, 0, MFP_LIMB_RIGHT_HAND, INT32_MAX, 0, 0, MFP_ERR_RANGE},
    {"weight INT32_MIN", OP_SET_BLEND, 0, RF, INT32_MIN, 0, 0, MFP_ERR_RANGE},

    {"NULL character", OP_GET_BLEND, 1, LF, 0, 0, 0, MFP_ERR_NULL},
    {"limb -1", OP_GET_BLEND, 0, -1, 0, 0, 0, MFP_ERR_INVALID_ARG},
    {"limb 4", OP_GET_BLEND, 0, 4, 0, 0, 0, MFP_ERR_INVALID_ARG},
    {"absent limb", OP_GET_BLEND, 0, ABSENT_LIMB, 0, 0, 0, MFP_ERR_NO_LIMB},
    {"NULL out", OP_GET_BLEND, 0, LF, 0, 1, 0, MFP_ERR_NULL},

    {"NULL character", OP_GET_LIMB_DEF, 1, LF, 0, 0, 0, MFP_ERR_NULL},
    {"limb -1", OP_GET_LIMB_DEF, 0, -1, 0, 0, 0, MFP_ERR_INVALID_ARG},
    {"limb 4", OP_GET_LIMB_DEF, 0, 4, 0, 0, 0, MFP_ERR_INVALID_ARG},
    {"absent limb", OP_GET_LIMB_DEF, 0, ABSENT_LIMB, 0, 0, 0, MFP_ERR_NO_LIMB},
    {"NULL out", OP_GET_LIMB_DEF, 0, LF, 0, 1, 0, MFP_ERR_NULL},
    {"out->struct_size 0", OP_GET_LIMB_DEF, 0, LF, 0, 0, SZ_ZERO, MFP_ERR_STRUCT_SIZE},
    {"out->struct_size - 4", OP_GET_LIMB_DEF, 0, LF, 0, 0, SZ_MINUS_4, MFP_ERR_STRUCT_SIZE},
    {"out->struct_size + 4", OP_GET_LIMB_DEF, 0, LF, 0, 0, SZ_PLUS_4, MFP_ERR_STRUCT_SIZE},
    {"out->struct_size 0xFFFFFFFF", OP_GET_LIMB_DEF, 0, LF, 0, 0, SZ_MAX, MFP_ERR_STRUCT_SIZE},

    {"NULL character", OP_GET_PELVIS_DEF, 1, 0, 0, 0, 0, MFP_ERR_NULL},
    {"NULL out", OP_GET_PELVIS_DEF, 0, 0, 0, 1, 0, MFP_ERR_NULL},
    {"out->struct_size 0", OP_GET_PELVIS_DEF, 0, 0, 0, 0, SZ_ZERO, MFP_ERR_STRUCT_SIZE},
    {"out->struct_size - 4", OP_GET_PELVIS_DEF, 0, 0, 0, 0, SZ_MINUS_4, MFP_ERR_STRUCT_SIZE},
    {"out->struct_size + 4", OP_GET_PELVIS_DEF, 0, 0, 0, 0, SZ_PLUS_4, MFP_ERR_STRUCT_SIZE},
    {"out->struct_size 0xFFFFFFFF", OP_GET_PELVIS_DEF, 0, 0, 0, 0, SZ_MAX, MFP_ERR_STRUCT_SIZE},
};

static uint32_t sized(int kind, size_t right) {
    switch (kind) {
        case SZ_ZERO: return 0;
        case SZ_MINUS_4: return (uint32_t)right - 4;
        case SZ_PLUS_4: return (uint32_t)right + 4;
        case SZ_MAX: return 0xFFFFFFFFu;
        default: return (uint32_t)right;
    }
}

/* Runs one case on ch; the out buffer (0xA5 but for struct_size) must come
   back byte-identical. */
static mfp_status run_rt_case(const char *name, const rt_case *c, mfp_character *ch) {
    mfp_character *target = c->null_ch ? NULL : ch;
    union {
        int32_t i;
        uint32_t u;
        mfp_fixed f;
        mfp_limb_def limb;
        mfp_pelvis_def pelvis;
        unsigned char bytes[256];
    } buf, orig;
    memset(&buf, 0xA5, sizeof buf);
    if (c->op == OP_GET_LIMB_DEF) buf.limb.struct_size = sized(c->out_size, sizeof(mfp_limb_def));
    if (c->op == OP_GET_PELVIS_DEF) buf.pelvis.struct_size = sized(c->out_size, sizeof(mfp_pelvis_def));
    orig = buf;
    mfp_status s = MFP_OK;
    switch (c->op) {
        case OP_SET_ACTIVE: s = mfp_set_limb_active(target, c->limb, c->arg); break;
        case OP_IS_ACTIVE: s = mfp_is_limb_active(target, c->limb, c->null_out ? NULL : &buf.i); break;
        case OP_SET_MASK: s = mfp_set_layer_mask(target, (uint32_t)c->arg); break;
        case OP_GET_MASK: s = mfp_get_layer_mask(target, c->null_out ? NULL : &buf.u); break;
        case OP_ENABLE_PLANT: s = mfp_enable_plant(target, c->limb, c->arg); break;
        case OP_DISABLE_PLANT: s = mfp_disable_plant(target, c->limb, c->arg); break;
        case OP_SET_BLEND: s = mfp_set_plant_blend_weight(target, c->limb, c->arg); break;
        case OP_GET_BLEND: s = mfp_get_plant_blend_weight(target, c->limb, c->null_out ? NULL : &buf.f); break;
        case OP_GET_LIMB_DEF: s = mfp_get_limb_def(target, c->limb, c->null_out ? NULL : &buf.limb); break;
        case OP_GET_PELVIS_DEF: s = mfp_get_pelvis_def(target, c->null_out ? NULL : &buf.pelvis); break;
        default: break;
    }
    CHECK(memcmp(&buf, &orig, sizeof buf) == 0, "%s: the out buffer was written", name);
    return s;
}

/* mfp_get_debug_rays. */
enum { CAP_NEEDED_MINUS_1 = -1000, CAP_NEEDED = -1001 };
typedef struct rays_case {
    const char *what;
    int null_ch, null_out, null_count;
    int32_t capacity;
    mfp_status want;
} rays_case;

static const rays_case kRaysCases[] = {
    {"NULL character", 1, 0, 0, 8, MFP_ERR_NULL},
    {"NULL count", 0, 0, 1, 64, MFP_ERR_NULL},
    {"NULL count, NULL out, capacity 0", 0, 1, 1, 0, MFP_ERR_NULL},
    {"capacity -1", 0, 0, 0, -1, MFP_ERR_RANGE},
    {"capacity INT32_MIN", 0, 0, 0, INT32_MIN, MFP_ERR_RANGE},
    {"capacity -1 with NULL out", 0, 1, 0, -1, MFP_ERR_RANGE},
    {"NULL out with capacity 1", 0, 1, 0, 1, MFP_ERR_NULL},
    {"NULL out with capacity 64", 0, 1, 0, 64, MFP_ERR_NULL},
    {"capacity count - 1", 0, 0, 0, CAP_NEEDED_MINUS_1, MFP_ERR_BUFFER_TOO_SMALL},
    {"capacity 0 with a buffer", 0, 0, 0, 0, MFP_ERR_BUFFER_TOO_SMALL},
    {"capacity 1", 0, 0, 0, 1, MFP_ERR_BUFFER_TOO_SMALL},
};

static void test_runtime(void **state) {
    (void)state;
    begin_test();
    char name[160];
    for (int i = 0; i < NELEM(kRuntimeCases); ++i) {
        const rt_case *c = &kRuntimeCases[i];
        twin t;
        twin_setup(&t);
        snprintf(name, sizeof name, "%s: %s", kOpNames[c->op], c->what);
        ++g_cases;
        expect_status(name, run_rt_case(name, c, t.a), c->want);
        twin_verify(&t, name);
        twin_teardown(&t, name);
    }

    /* Debug rays: the base character keeps the rays of two limbs. */
    for (int i = 0; i < NELEM(kRaysCases); ++i) {
        const rays_case *c = &kRaysCases[i];
        twin t;
        twin_setup(&t);
        int32_t needed = -1;
        assert_int_equal(mfp_get_debug_rays(t.a, NULL, 0, &needed), MFP_OK);
        assert_true(needed >= 2); /* else "capacity 1" would not be too small */
        int32_t capacity = c->capacity == CAP_NEEDED_MINUS_1 ? needed - 1 : c->capacity;
        mfp_debug_ray rays[64], orig_rays[64];
        memset(rays, 0xA5, sizeof rays);
        memcpy(orig_rays, rays, sizeof rays);
        int32_t count = (int32_t)0xA5A5A5A5;
        snprintf(name, sizeof name, "mfp_get_debug_rays: %s", c->what);
        ++g_cases;
        expect_status(name,
                      mfp_get_debug_rays(c->null_ch ? NULL : t.a, c->null_out ? NULL : rays, capacity,
                                         c->null_count ? NULL : &count),
                      c->want);
        CHECK(memcmp(rays, orig_rays, sizeof rays) == 0, "%s: rays were written", name);
        if (c->want == MFP_ERR_BUFFER_TOO_SMALL)
            CHECK(count == needed, "%s: *count is %d, not the %d rays there are", name, (int)count, (int)needed);
        else
            CHECK(count == (int32_t)0xA5A5A5A5, "%s: *count was written", name);
        twin_verify(&t, name);
        twin_teardown(&t, name);
    }
    /* Controls: the header bounds blend_speed below only (>= 0) and the
       weight to 0..1, both ends included. */
    {
        static const rt_case kOk[] = {
            {"blend_speed 0", OP_ENABLE_PLANT, 0, LF, 0, 0, 0, MFP_OK},
            {"blend_speed 100/s", OP_ENABLE_PLANT, 0, LF, 100 * ONE, 0, 0, MFP_OK},
            {"blend_speed INT32_MAX", OP_DISABLE_PLANT, 0, MFP_LIMB_RIGHT_HAND, INT32_MAX, 0, 0, MFP_OK},
            {"weight 0", OP_SET_BLEND, 0, LF, 0, 0, 0, MFP_OK},
            {"weight 1", OP_SET_BLEND, 0, LF, ONE, 0, 0, MFP_OK},
            {"active 1 on the inactive limb", OP_SET_ACTIVE, 0, RF, 1, 0, 0, MFP_OK},
        };
        twin t;
        twin_setup(&t);
        for (int i = 0; i < NELEM(kOk); ++i) {
            snprintf(name, sizeof name, "%s (accepted): %s", kOpNames[kOk[i].op], kOk[i].what);
            ++g_cases;
            mfp_status s = MFP_OK;
            switch (kOk[i].op) {
                case OP_ENABLE_PLANT: s = mfp_enable_plant(t.a, kOk[i].limb, kOk[i].arg); break;
                case OP_DISABLE_PLANT: s = mfp_disable_plant(t.a, kOk[i].limb, kOk[i].arg); break;
                case OP_SET_BLEND: s = mfp_set_plant_blend_weight(t.a, kOk[i].limb, kOk[i].arg); break;
                case OP_SET_ACTIVE: s = mfp_set_limb_active(t.a, kOk[i].limb, kOk[i].arg); break;
                default: break;
            }
            expect_status(name, s, MFP_OK);
        }
        twin_teardown(&t, "run-time controls");
    }
    /* Controls: asking, and an exact capacity. */
    {
        twin t;
        twin_setup(&t);
        int32_t needed = -1, count = -1;
        mfp_debug_ray rays[64];
        ++g_cases;
        expect_status("mfp_get_debug_rays (accepted): NULL out, capacity 0", mfp_get_debug_rays(t.a, NULL, 0, &needed),
                      MFP_OK);
        /* Two active limbs, planted on the ground: 3 rays from the FK foot and
           3 from the plant each. */
        CHECK(needed == 12, "mfp_get_debug_rays: %d rays, expected 12 (two planted limbs x 6)", (int)needed);
        ++g_cases;
        expect_status("mfp_get_debug_rays (accepted): capacity = count",
                      mfp_get_debug_rays(t.a, rays, needed, &count), MFP_OK);
        CHECK(count == needed, "mfp_get_debug_rays: count %d vs %d", (int)count, (int)needed);
        twin_teardown(&t, "mfp_get_debug_rays controls");
    }
    end_test("run-time functions and debug rays");
}

/* ---------------------------------------------------------------- stepping */

typedef void (*input_mut)(mfp_frame_input *in, int32_t limb, int which);

static void shift_input(mfp_frame_input *in, mfp_fixed dx, mfp_fixed dy, mfp_fixed dz) {
    in->root_position.x += dx;
    in->root_position.y += dy;
    in->root_position.z += dz;
    for (int id = 0; id < MFP_LIMB_COUNT; ++id) {
        mfp_vec3 *j[3] = {&in->limbs[id].foot_position, &in->limbs[id].knee_position, &in->limbs[id].hip_position};
        for (int k = 0; k < 3; ++k) {
            j[k]->x += dx;
            j[k]->y += dy;
            j[k]->z += dz;
        }
    }
}

static mfp_vec3 *joint(mfp_frame_input *in, int32_t limb, int which) {
    return which == 0 ? &in->limbs[limb].foot_position
                      : which == 1 ? &in->limbs[limb].knee_position : &in->limbs[limb].hip_position;
}

static void m_reach_px(mfp_frame_input *in, int32_t l, int w) { joint(in, l, w)->x = in->root_position.x + REACH + 1; }
static void m_reach_ny(mfp_frame_input *in, int32_t l, int w) { joint(in, l, w)->y = in->root_position.y - REACH - 1; }
static void m_reach_pz(mfp_frame_input *in, int32_t l, int w) { joint(in, l, w)->z = in->root_position.z + REACH + 1; }
static void m_coord_px(mfp_frame_input *in, int32_t l, int w) {
    shift_input(in, MAXCOORD - 10 * ONE, 0, 0); /* root at 16374 m: the joint is within reach */
    joint(in, l, w)->x = MAXCOORD + 1;
}
static void m_coord_nz(mfp_frame_input *in, int32_t l, int w) {
    shift_input(in, 0, 0, -(MAXCOORD - 10 * ONE));
    joint(in, l, w)->z = -MAXCOORD - 1;
}
static void m_int_min(mfp_frame_input *in, int32_t l, int w) { joint(in, l, w)->y = INT32_MIN; }

static const struct {
    const char *name;
    input_mut fn;
} kJointCases[] = {
    {"beyond reach of the root (+x, by 1 raw)", m_reach_px},
    {"beyond reach of the root (-y, by 1 raw)", m_reach_ny},
    {"beyond reach of the root (+z, by 1 raw)", m_reach_pz},
    {"beyond +MFP_MAX_COORDINATE in x, within reach", m_coord_px},
    {"beyond -MFP_MAX_COORDINATE in z, within reach", m_coord_nz},
    {"y = INT32_MIN", m_int_min},
};
static const char *const kJointNames[3] = {"foot_position", "knee_position", "hip_position"};

/* Rotations that are not within 10% of unit length: MFP_ERR_INVALID_ARG,
   like any value that is not a rotation. */
static const struct {
    const char *name;
    mfp_quat q;
    mfp_status want;
} kBadQuats[] = {
    {"zero", {0, 0, 0, 0}, MFP_ERR_INVALID_ARG},
    {"length 2", {0, 0, 0, 2 * ONE}, MFP_ERR_INVALID_ARG},
    {"length 0.5", {0, 0, ONE / 2, 0}, MFP_ERR_INVALID_ARG},
    {"length 1.15", {FXD(0.575), FXD(0.575), FXD(0.575), FXD(0.575)}, MFP_ERR_INVALID_ARG},
    {"length 0.85", {0, FXD(0.85), 0, 0}, MFP_ERR_INVALID_ARG},
    {"length 1 raw", {0, 0, 0, 1}, MFP_ERR_INVALID_ARG},
    {"INT32_MIN components", {INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN}, MFP_ERR_INVALID_ARG},
};

/* Frame inputs, frame outputs and arguments of mfp_step. */
typedef struct step_case {
    char name[160];
    mfp_frame_input in;
    int null_ch, null_in, null_out;
    uint32_t out_size;
    mfp_status want;
} step_case;

static void run_step_case(const step_case *c) {
    twin t;
    twin_setup(&t);
    mfp_frame_output out, orig;
    fill_output(&out);
    out.struct_size = c->out_size;
    orig = out;
    const int calls = t.cb.calls;
    ++g_cases;
    expect_status(c->name, mfp_step(c->null_ch ? NULL : t.a, c->null_in ? NULL : &c->in, c->null_out ? NULL : &out),
                  c->want);
    CHECK(memcmp(&out, &orig, sizeof out) == 0, "%s: the output was written", c->name);
    CHECK(t.cb.calls == calls, "%s: the raycast callback was called for an invalid step", c->name);
    twin_verify(&t, c->name);
    twin_teardown(&t, c->name);
}

static void step_case_init(step_case *c) {
    memset(c, 0, sizeof *c);
    base_input(&c->in, 2);
    c->out_size = sizeof(mfp_frame_output);
}

static void test_step_bad_input(void **state) {
    (void)state;
    begin_test();
    step_case c;

    /* Arguments and struct sizes. */
    static const struct {
        const char *name;
        int kind;
        mfp_status want;
    } kArgCases[] = {
        {"NULL character", 0, MFP_ERR_NULL},
        {"NULL input", 1, MFP_ERR_NULL},
        {"NULL output", 2, MFP_ERR_NULL},
        {"in->struct_size 0", 3, MFP_ERR_STRUCT_SIZE},
        {"in->struct_size - 4", 4, MFP_ERR_STRUCT_SIZE},
        {"in->struct_size + 4", 5, MFP_ERR_STRUCT_SIZE},
        {"out->struct_size 0", 6, MFP_ERR_STRUCT_SIZE},
        {"out->struct_size - 4", 7, MFP_ERR_STRUCT_SIZE},
        {"out->struct_size + 4", 8, MFP_ERR_STRUCT_SIZE},
        {"out->struct_size 0xA5A5A5A5", 9, MFP_ERR_STRUCT_SIZE},
        {"dt 0", 10, MFP_ERR_RANGE},
        {"dt -1 raw", 11, MFP_ERR_RANGE},
        {"dt -1 s", 12, MFP_ERR_RANGE},
        {"dt 1 s + 1 raw", 13, MFP_ERR_RANGE},
        {"dt INT32_MIN", 14, MFP_ERR_RANGE},
        {"dt INT32_MAX", 15, MFP_ERR_RANGE},
        {"root x beyond +MFP_MAX_COORDINATE by 1 raw", 16, MFP_ERR_RANGE},
        {"root y beyond -MFP_MAX_COORDINATE by 1 raw", 17, MFP_ERR_RANGE},
        {"root z INT32_MAX", 18, MFP_ERR_RANGE},
        {"root x INT32_MIN", 19, MFP_ERR_RANGE},
    };
    for (int i = 0; i < NELEM(kArgCases); ++i) {
        step_case_init(&c);
        snprintf(c.name, sizeof c.name, "mfp_step: %s", kArgCases[i].name);
        c.want = kArgCases[i].want;
        switch (kArgCases[i].kind) {
            case 0: c.null_ch = 1; break;
            case 1: c.null_in = 1; break;
            case 2: c.null_out = 1; break;
            case 3: c.in.struct_size = 0; break;
            case 4: c.in.struct_size = sizeof c.in - 4; break;
            case 5: c.in.struct_size = sizeof c.in + 4; break;
            case 6: c.out_size = 0; break;
            case 7: c.out_size = sizeof(mfp_frame_output) - 4; break;
            case 8: c.out_size = sizeof(mfp_frame_output) + 4; break;
            case 9: c.out_size = 0xA5A5A5A5u; break;
            case 10: c.in.dt = 0; break;
            case 11: c.in.dt = -1; break;
            case 12: c.in.dt = -ONE; break;
            case 13: c.in.dt = ONE + 1; break;
            case 14: c.in.dt = INT32_MIN; break;
            case 15: c.in.dt = INT32_MAX; break;
            /* The root moves out of range; its limbs move with it, so only
               the root is out. */
            case 16: shift_input(&c.in, MAXCOORD + 1 - c.in.root_position.x, 0, 0); break;
            case 17: shift_input(&c.in, 0, -MAXCOORD - 1 - c.in.root_position.y, 0); break;
            case 18: c.in.root_position.z = INT32_MAX; break;
            case 19: c.in.root_position.x = INT32_MIN; break;
            default: break;
        }
        run_step_case(&c);
    }

    /* The root rotation. */
    for (int i = 0; i < NELEM(kBadQuats); ++i) {
        step_case_init(&c);
        snprintf(c.name, sizeof c.name, "mfp_step: root_rotation %s", kBadQuats[i].name);
        c.in.root_rotation = kBadQuats[i].q;
        c.want = kBadQuats[i].want;
        run_step_case(&c);
    }

    /* Each present limb (the right foot is inactive: still validated). */
    for (int li = 0; li < 3; ++li) {
        const int32_t limb = kPresent[li];
        for (int w = 0; w < 3; ++w) {
            for (int i = 0; i < NELEM(kJointCases); ++i) {
                step_case_init(&c);
                snprintf(c.name, sizeof c.name, "mfp_step: limbs[%d].%s %s", (int)limb, kJointNames[w],
                         kJointCases[i].name);
                kJointCases[i].fn(&c.in, limb, w);
                c.want = MFP_ERR_RANGE;
                run_step_case(&c);
            }
        }
        for (int i = 0; i < NELEM(kBadQuats); ++i) {
            step_case_init(&c);
            snprintf(c.name, sizeof c.name, "mfp_step: limbs[%d].foot_rotation %s", (int)limb, kBadQuats[i].name);
            c.in.limbs[limb].foot_rotation = kBadQuats[i].q;
            c.want = kBadQuats[i].want;
            run_step_case(&c);
        }
    }
    end_test("mfp_step bad input");
}

/* Values on the edge of their range, and garbage in the absent limb's entry,
   are accepted. */
static void test_step_accepted(void **state) {
    (void)state;
    begin_test();
    static const struct {
        const char *name;
        int kind;
    } kOk[] = {
        {"dt 1 s", 0},
        {"dt 1 raw", 1},
        {"joint exactly MFP_MAX_LIMB_REACH from the root on every axis", 2},
        {"root near +MFP_MAX_COORDINATE, a joint exactly on it", 3},
        {"foot_rotation length 1.09", 4},
        {"root_rotation length 0.91", 5},
    };
    for (int i = 0; i < NELEM(kOk); ++i) {
        char name[128];
        snprintf(name, sizeof name, "mfp_step (accepted): %s", kOk[i].name);
        twin t;
        twin_setup(&t);
        mfp_frame_input in;
        mfp_frame_output out;
        base_input(&in, 2);
        fill_output(&out);
        switch (kOk[i].kind) {
            case 0: in.dt = ONE; break;
            case 1: in.dt = 1; break;
            case 2:
                in.limbs[0].knee_position = v3(in.root_position.x + REACH, in.root_position.y - REACH,
                                               in.root_position.z + REACH);
                break;
            case 3:
                shift_input(&in, MAXCOORD - ONE, 0, 0);
                in.limbs[1].hip_position.x = MAXCOORD;
                break;
            case 4: in.limbs[0].foot_rotation = q4(0, 0, 0, FXD(1.09)); break;
            case 5: in.root_rotation = q4(0, FXD(0.91), 0, 0); break;
            default: break;
        }
        ++g_cases;
        expect_status(name, mfp_step(t.a, &in, &out), MFP_OK);
        twin_teardown(&t, name);
    }

    /* The absent limb's entry: garbage of several kinds, ignored. The twin
       gets a clean input; the outputs must match bit for bit, and the
       absent limb's output is zeroed. */
    for (int g = 0; g < 4; ++g) {
        char name[128];
        static const char *const kGarbage[4] = {"0xA5 bytes", "all zero (zero quaternion)", "0xFF bytes",
                                                "INT32_MAX positions, huge quaternion"};
        snprintf(name, sizeof name, "mfp_step: absent limb's entry is %s", kGarbage[g]);
        twin t;
        twin_setup(&t);
        for (int k = 2; k < 5; ++k) {
            mfp_frame_input clean, dirty;
            mfp_frame_output oa, ob;
            base_input(&clean, k);
            dirty = clean;
            mfp_limb_pose *p = &dirty.limbs[ABSENT_LIMB];
            switch (g) {
                case 0: memset(p, 0xA5, sizeof *p); break;
                case 1: memset(p, 0, sizeof *p); break;
                case 2: memset(p, 0xFF, sizeof *p); break;
                default:
                    p->foot_position = p->knee_position = p->hip_position = v3(INT32_MAX, INT32_MAX, INT32_MAX);
                    p->foot_rotation = q4(INT32_MAX, INT32_MAX, INT32_MAX, INT32_MAX);
                    break;
            }
            fill_output(&oa);
            fill_output(&ob);
            ++g_cases;
            expect_status(name, mfp_step(t.a, &dirty, &oa), MFP_OK);
            expect_status(name, mfp_step(t.b, &clean, &ob), MFP_OK);
            CHECK(memcmp(&oa, &ob, sizeof oa) == 0, "%s: output differs from the clean twin's", name);
            mfp_limb_output zero;
            memset(&zero, 0, sizeof zero);
            CHECK(memcmp(&oa.limbs[ABSENT_LIMB], &zero, sizeof zero) == 0, "%s: the absent limb's output is not zeroed",
                  name);
        }
        take_snapshot(t.a, &t.before);
        twin_verify(&t, name);
        twin_teardown(&t, name);
    }
    end_test("mfp_step accepted edges, absent limb ignored");
}

/* ---------------------------------------------------------- the callback */

static void test_callback(void **state) {
    (void)state;
    begin_test();
    /* A callback that fails: MFP_ERR_CALLBACK, nothing changes. */
    static const int32_t kCodes[] = {1, -1, 42, INT32_MIN, INT32_MAX};
    for (int i = 0; i < NELEM(kCodes); ++i) {
        char name[96];
        snprintf(name, sizeof name, "mfp_step: callback returns %ld", (long)kCodes[i]);
        twin t;
        twin_setup(&t);
        mfp_frame_input in;
        mfp_frame_output out, orig;
        base_input(&in, 2);
        fill_output(&out);
        orig = out;
        t.cb.mode = CB_FAIL;
        t.cb.fail_code = kCodes[i];
        const int calls = t.cb.calls;
        ++g_cases;
        expect_status(name, mfp_step(t.a, &in, &out), MFP_ERR_CALLBACK);
        CHECK(t.cb.calls == calls + 1, "%s: the callback was called %d times, not once", name, t.cb.calls - calls);
        CHECK(memcmp(&out, &orig, sizeof out) == 0, "%s: the output was written", name);
        t.cb.mode = CB_GROUND;
        twin_verify(&t, name);
        twin_teardown(&t, name);
    }

    /* Hits that contradict their ray: the step succeeds, they are misses. A
       fresh character (every limb active, IK weight 0) gets the hostile hits
       on every ray; its twin gets plain misses. The valid control must
       ground every limb. */
    for (int h = 0; h < H_COUNT; ++h) {
        char name[128];
        snprintf(name, sizeof name, "mfp_step: callback answers %s", kHostileNames[h]);
        count_alloc ca;
        mfp_allocator a;
        cb_ctl cb;
        mfp_context *ctx = make_context(&ca, &a, &cb);
        mfp_character *ch = make_base_character(ctx);
        mfp_character *twin_ch = make_base_character(ctx);
        int grounded_steps = 0;
        for (int k = 0; k < 4; ++k) {
            mfp_frame_input in;
            mfp_frame_output oa, ob;
            base_input(&in, k);
            fill_output(&oa);
            fill_output(&ob);
            cb.mode = CB_SYNTH;
            cb.hostile = h;
            ++g_cases;
            expect_status(name, mfp_step(ch, &in, &oa), MFP_OK);
            cb.mode = CB_MISS;
            expect_status(name, mfp_step(twin_ch, &in, &ob), MFP_OK);
            int all_grounded = 1;
            for (int li = 0; li < 3; ++li) {
                const mfp_limb_output *o = &oa.limbs[kPresent[li]];
                if (h == H_NONE) {
                    all_grounded &= (o->flags & MFP_FLAG_GROUNDED) != 0;
                } else {
                    CHECK((o->flags & (MFP_FLAG_GROUNDED | MFP_FLAG_TOE_HIT | MFP_FLAG_SIDE_HIT)) == 0,
                          "%s: step %d: limb %d has flags 0x%x", name, k, (int)kPresent[li], (unsigned)o->flags);
                    CHECK(o->ik_weight == 0, "%s: step %d: limb %d ik_weight %ld", name, k, (int)kPresent[li],
                          (long)o->ik_weight);
                }
            }
            grounded_steps += all_grounded;
            if (h != H_NONE) {
                CHECK(memcmp(&oa, &ob, sizeof oa) == 0, "%s: step %d: output differs from all misses", name, k);
                snapshot sa, sb;
                take_snapshot(ch, &sa);
                take_snapshot(twin_ch, &sb);
                compare_snapshots(name, "vs all misses", &sb, &sa);
            } else {
                for (int li = 0; li < 3; ++li)
                    CHECK(oa.limbs[kPresent[li]].ik_weight > 0, "%s: step %d: control limb %d ik_weight 0", name, k,
                          (int)kPresent[li]);
            }
        }
        if (h == H_NONE) CHECK(grounded_steps == 4, "%s: the valid hits did not ground every limb", name);
        mfp_context_destroy(ctx);
        ca_check_clean(name, &ca);
        ca_release_all(&ca);
    }
    end_test("raycast callback (error, hostile hits)");
}

/* ------------------------------------ conversion, status names, ABI sizes */

static void test_values(void **state) {
    (void)state;
    begin_test();
    /* mfp_fixed_from_double_checked */
    static const struct {
        const char *name;
        double v;
    } kBadDoubles[] = {
        {"NaN", NAN},
        {"-NaN", -NAN},
        {"+inf", INFINITY},
        {"-inf", -INFINITY},
        {"32768.0", 32768.0},
        {"32767.99999999 (rounds to 2^31)", 32767.99999999},
        {"-32768.0 - 2^-16 (below INT32_MIN)", -32768.0 - 1.0 / 65536.0},
        {"1e10", 1e10},
        {"-1e300", -1e300},
        {"DBL_MAX", 1.7976931348623157e308},
    };
    for (int i = 0; i < NELEM(kBadDoubles); ++i) {
        char name[96];
        snprintf(name, sizeof name, "mfp_fixed_from_double_checked(%s)", kBadDoubles[i].name);
        mfp_fixed out = (mfp_fixed)0xA5A5A5A5;
        ++g_cases;
        expect_status(name, mfp_fixed_from_double_checked(kBadDoubles[i].v, &out), MFP_ERR_RANGE);
        CHECK(out == (mfp_fixed)0xA5A5A5A5, "%s: *out was written", name);
    }
    ++g_cases;
    expect_status("mfp_fixed_from_double_checked(1.0, NULL)", mfp_fixed_from_double_checked(1.0, NULL), MFP_ERR_NULL);
    ++g_cases;
    expect_status("mfp_fixed_from_double_checked(NaN, NULL)", mfp_fixed_from_double_checked(NAN, NULL),
                  MFP_ERR_NULL);
    {
        mfp_fixed out = 0;
        ++g_cases;
        expect_status("mfp_fixed_from_double_checked(-32768.0)", mfp_fixed_from_double_checked(-32768.0, &out),
                      MFP_OK);
        CHECK(out == INT32_MIN, "mfp_fixed_from_double_checked(-32768.0) = %ld", (long)out);
        ++g_cases;
        expect_status("mfp_fixed_from_double_checked(INT32_MAX / 65536)",
                      mfp_fixed_from_double_checked(2147483647.0 / 65536.0, &out), MFP_OK);
        CHECK(out == INT32_MAX, "mfp_fixed_from_double_checked(INT32_MAX / 65536) = %ld", (long)out);
    }

    /* mfp_status_name */
    static const struct {
        mfp_status s;
        const char *name;
    } kNames[] = {
        {MFP_OK, "MFP_OK"},
        {MFP_ERR_NULL, "MFP_ERR_NULL"},
        {MFP_ERR_STRUCT_SIZE, "MFP_ERR_STRUCT_SIZE"},
        {MFP_ERR_INVALID_ARG, "MFP_ERR_INVALID_ARG"},
        {MFP_ERR_RANGE, "MFP_ERR_RANGE"},
        {MFP_ERR_NO_MEMORY, "MFP_ERR_NO_MEMORY"},
        {MFP_ERR_CALLBACK, "MFP_ERR_CALLBACK"},
        {MFP_ERR_BAD_STATE, "MFP_ERR_BAD_STATE"},
        {MFP_ERR_BUFFER_TOO_SMALL, "MFP_ERR_BUFFER_TOO_SMALL"},
        {MFP_ERR_NO_LIMB, "MFP_ERR_NO_LIMB"},
        {1, "MFP_ERR_UNKNOWN"},
        {-10, "MFP_ERR_UNKNOWN"},
        {-100, "MFP_ERR_UNKNOWN"},
        {INT32_MIN, "MFP_ERR_UNKNOWN"},
        {INT32_MAX, "MFP_ERR_UNKNOWN"},
    };
    for (int i = 0; i < NELEM(kNames); ++i) {
        const char *n = mfp_status_name(kNames[i].s);
        ++g_cases;
        CHECK(n != NULL && strcmp(n, kNames[i].name) == 0, "mfp_status_name(%ld) = %s, documented %s",
              (long)kNames[i].s, n ? n : "NULL", kNames[i].name);
    }

    /* mfp_abi_sizeof */
    static const struct {
        int32_t id;
        int32_t size;
    } kSizes[] = {
        {MFP_TYPE_VEC3, (int32_t)sizeof(mfp_vec3)},
        {MFP_TYPE_QUAT, (int32_t)sizeof(mfp_quat)},
        {MFP_TYPE_RAY, (int32_t)sizeof(mfp_ray)},
        {MFP_TYPE_HIT, (int32_t)sizeof(mfp_hit)},
        {MFP_TYPE_ALLOCATOR, (int32_t)sizeof(mfp_allocator)},
        {MFP_TYPE_CONTEXT_DEF, (int32_t)sizeof(mfp_context_def)},
        {MFP_TYPE_LIMB_DEF, (int32_t)sizeof(mfp_limb_def)},
        {MFP_TYPE_PELVIS_DEF, (int32_t)sizeof(mfp_pelvis_def)},
        {MFP_TYPE_CHARACTER_DEF, (int32_t)sizeof(mfp_character_def)},
        {MFP_TYPE_LIMB_POSE, (int32_t)sizeof(mfp_limb_pose)},
        {MFP_TYPE_FRAME_INPUT, (int32_t)sizeof(mfp_frame_input)},
        {MFP_TYPE_LIMB_OUTPUT, (int32_t)sizeof(mfp_limb_output)},
        {MFP_TYPE_FRAME_OUTPUT, (int32_t)sizeof(mfp_frame_output)},
        {MFP_TYPE_DEBUG_RAY, (int32_t)sizeof(mfp_debug_ray)},
        {MFP_TYPE_TWO_BONE_INPUT, (int32_t)sizeof(mfp_two_bone_input)},
        {MFP_TYPE_TWO_BONE_OUTPUT, (int32_t)sizeof(mfp_two_bone_output)},
        {0, -1},
        {-1, -1},
        {MFP_TYPE_TWO_BONE_OUTPUT + 1, -1},
        {1000, -1},
        {INT32_MIN, -1},
        {INT32_MAX, -1},
    };
    for (int i = 0; i < NELEM(kSizes); ++i) {
        ++g_cases;
        int32_t got = mfp_abi_sizeof(kSizes[i].id);
        CHECK(got == kSizes[i].size, "mfp_abi_sizeof(%ld) = %ld, expected %ld", (long)kSizes[i].id, (long)got,
              (long)kSizes[i].size);
    }

    /* The destroy functions take NULL. */
    mfp_context_destroy(NULL);
    mfp_character_destroy(NULL);
    g_cases += 2;

    /* The *_default functions take NULL (they cannot fail, so must not crash). */
    mfp_limb_def_default(NULL, 0);
    mfp_pelvis_def_default(NULL);
    mfp_character_def_default(NULL);
    mfp_context_def_default(NULL);
    g_cases += 4;
    end_test("conversion, status names, abi sizes, NULL destroy");
}

/* ------------------------------------------------------- reference ground */

#ifndef MFP_TEST_NO_GROUND

/* A fixed fan of rays over the test area, for "the ground is unchanged". */
static void probe_rays(mfp_ray rays[16]) {
    memset(rays, 0, 16 * sizeof rays[0]);
    for (int i = 0; i < 16; ++i) {
        rays[i].origin = v3((i % 4 - 2) * ONE / 2 + ONE / 7, 3 * ONE, (i / 4 - 2) * ONE / 2 + ONE / 9);
        rays[i].direction = v3(0, -ONE, 0);
        rays[i].max_distance = 10 * ONE;
        rays[i].layer_mask = 0xFFFFFFFFu;
        rays[i].kind = MFP_RAY_FOOT;
    }
}

static int ground_probe(mfp_ground *g, mfp_hit hits[16]) {
    mfp_ray rays[16];
    probe_rays(rays);
    memset(hits, 0, 16 * sizeof hits[0]);
    return (int)mfp_ground_raycast(rays, hits, 16, g);
}

/* A ground with a plane, a box, a heightfield and a triangle. */
static mfp_ground *make_ground(const mfp_allocator *a) {
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(a, &g), MFP_OK);
    assert_non_null(g);
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(0, ONE, 0), 0), MFP_OK);
    assert_int_equal(mfp_ground_add_box(g, v3(ONE / 2, 0, ONE / 2), v3(ONE / 4, ONE / 4, ONE / 4), kIdentity, 1),
                     MFP_OK);
    static const mfp_fixed heights[9] = {0, ONE / 8, 0, ONE / 8, ONE / 4, ONE / 8, 0, ONE / 8, 0};
    assert_int_equal(mfp_ground_add_heightfield(g, v3(-ONE, ONE / 16, -ONE), ONE / 2, 3, 3, heights, 2), MFP_OK);
    static const mfp_vec3 verts[3] = {{-ONE, ONE / 3, 0}, {0, ONE / 3, 0}, {-ONE, ONE / 3, ONE}};
    static const int32_t idx[3] = {0, 1, 2};
    assert_int_equal(mfp_ground_add_triangles(g, verts, 3, idx, 3, 3), MFP_OK);
    return g;
}

enum {
    G_PLANE,
    G_BOX,
    G_HEIGHTFIELD,
    G_TRIANGLES,
};

typedef struct ground_case {
    const char *name;
    int shape;
    mfp_status want;
    /* what to break */
    int null_ground, layer_kind;
    mfp_vec3 vec;  /* plane normal / box half extents / (unused) */
    int has_vec;
    mfp_quat rot;
    int has_rot;
    mfp_fixed cell;
    int has_cell;
    int32_t columns, rows;
    int has_grid;
    int null_array, null_array2;
    int32_t vertex_count, index_count;
    int has_counts;
    int32_t bad_index;
    int has_bad_index;
    mfp_vec3 pos;
    int has_pos;
    /* The header does not say which of two codes applies: either passes. */
    int has_alt;
    mfp_status alt;
} ground_case;

static const int32_t kBadLayers[] = {0, -1, 32, INT32_MIN, INT32_MAX};

static mfp_status run_ground_add(mfp_ground *g, const ground_case *c) {
    mfp_ground *target = c->null_ground ? NULL : g;
    const int32_t layer = c->layer_kind ? kBadLayers[c->layer_kind] : 4;
    switch (c->shape) {
        case G_PLANE:
            return mfp_ground_add_plane(target, c->has_pos ? c->pos : v3(0, ONE / 10, 0),
                                        c->has_vec ? c->vec : v3(0, ONE, 0), layer);
        case G_BOX:
            return mfp_ground_add_box(target, c->has_pos ? c->pos : v3(0, 0, 0),
                                      c->has_vec ? c->vec : v3(ONE, ONE / 2, ONE), c->has_rot ? c->rot : kIdentity,
                                      layer);
        case G_HEIGHTFIELD: {
            static const mfp_fixed h[16] = {0};
            return mfp_ground_add_heightfield(target, c->has_pos ? c->pos : v3(-ONE, ONE / 5, -ONE),
                                              c->has_cell ? c->cell : ONE / 2, c->has_grid ? c->columns : 4,
                                              c->has_grid ? c->rows : 4, c->null_array ? NULL : h, layer);
        }
        case G_TRIANGLES: {
            mfp_vec3 verts[4] = {{-ONE, ONE / 2, -ONE}, {ONE, ONE / 2, -ONE}, {ONE, ONE / 2, ONE}, {-ONE, ONE / 2, ONE}};
            int32_t idx[7] = {0, 1, 2, 0, 2, 3, 0};
            if (c->has_pos) verts[1] = c->pos;
            if (c->has_bad_index) idx[4] = c->bad_index;
            return mfp_ground_add_triangles(target, c->null_array ? NULL : verts, c->has_counts ? c->vertex_count : 4,
                                            c->null_array2 ? NULL : idx, c->has_counts ? c->index_count : 6, layer);
        }
        default: return MFP_OK;
    }
}

static void test_ground(void **state) {
    (void)state;
    begin_test();
    static ground_case cases[64];
    int n = 0;
#define GC(nm, sh, w) (memset(&cases[n], 0, sizeof cases[n]), cases[n].name = (nm), cases[n].shape = (sh), \
                       cases[n].want = (w), &cases[n++])
    ground_case *c;
    static const char *const kShapeNames[4] = {"mfp_ground_add_plane", "mfp_ground_add_box",
                                               "mfp_ground_add_heightfield", "mfp_ground_add_triangles"};
    for (int sh = 0; sh < 4; ++sh) {
        c = GC("NULL ground", sh, MFP_ERR_NULL);
        c->null_ground = 1;
        c = GC("layer -1", sh, MFP_ERR_INVALID_ARG);
        c->layer_kind = 1;
        c = GC("layer 32", sh, MFP_ERR_INVALID_ARG);
        c->layer_kind = 2;
        c = GC("layer INT32_MIN", sh, MFP_ERR_INVALID_ARG);
        c->layer_kind = 3;
        c = GC("layer INT32_MAX", sh, MFP_ERR_INVALID_ARG);
        c->layer_kind = 4;
    }
    c = GC("zero normal", G_PLANE, MFP_ERR_INVALID_ARG);
    c->has_vec = 1;
    c = GC("point beyond +MFP_MAX_COORDINATE", G_PLANE, MFP_ERR_RANGE);
    c->has_pos = 1;
    c->pos = v3(0, MAXCOORD + 1, 0);
    c = GC("half_extents.x 0", G_BOX, MFP_ERR_RANGE);
    c->has_vec = 1;
    c->vec = v3(0, ONE, ONE);
    c = GC("half_extents.y -1 raw", G_BOX, MFP_ERR_RANGE);
    c->has_vec = 1;
    c->vec = v3(ONE, -1, ONE);
    c = GC("half_extents.z -1 m", G_BOX, MFP_ERR_RANGE);
    c->has_vec = 1;
    c->vec = v3(ONE, ONE, -ONE);
    c = GC("half_extents all 0", G_BOX, MFP_ERR_RANGE);
    c->has_vec = 1;
    c = GC("rotation zero", G_BOX, MFP_ERR_INVALID_ARG);
    c->has_rot = 1;
    c = GC("rotation length 2", G_BOX, MFP_ERR_INVALID_ARG);
    c->has_rot = 1;
    c->rot = q4(0, 0, 0, 2 * ONE);
    c = GC("center beyond -MFP_MAX_COORDINATE", G_BOX, MFP_ERR_RANGE);
    c->has_pos = 1;
    c->pos = v3(-MAXCOORD - 1, 0, 0);
    c = GC("columns 1", G_HEIGHTFIELD, MFP_ERR_INVALID_ARG);
    c->has_grid = 1;
    c->columns = 1;
    c->rows = 4;
    c = GC("rows 1", G_HEIGHTFIELD, MFP_ERR_INVALID_ARG);
    c->has_grid = 1;
    c->columns = 4;
    c->rows = 1;
    c = GC("columns 0", G_HEIGHTFIELD, MFP_ERR_INVALID_ARG);
    c->has_grid = 1;
    c->columns = 0;
    c->rows = 4;
    c = GC("rows -1", G_HEIGHTFIELD, MFP_ERR_INVALID_ARG);
    c->has_grid = 1;
    c->columns = 4;
    c->rows = -1;
    c = GC("columns INT32_MIN", G_HEIGHTFIELD, MFP_ERR_INVALID_ARG);
    c->has_grid = 1;
    c->columns = INT32_MIN;
    c->rows = 4;
    c = GC("NULL heights", G_HEIGHTFIELD, MFP_ERR_NULL);
    c->null_array = 1;
    c = GC("cell_size 0", G_HEIGHTFIELD, MFP_ERR_RANGE);
    c->has_cell = 1;
    c->cell = 0;
    c = GC("cell_size -1 raw", G_HEIGHTFIELD, MFP_ERR_RANGE);
    c->has_cell = 1;
    c->cell = -1;
    c = GC("cell_size -0.5 m", G_HEIGHTFIELD, MFP_ERR_RANGE);
    c->has_cell = 1;
    c->cell = -ONE / 2;
    c = GC("origin beyond +MFP_MAX_COORDINATE", G_HEIGHTFIELD, MFP_ERR_RANGE);
    c->has_pos = 1;
    c->pos = v3(MAXCOORD + 1, 0, 0);
    c = GC("index = vertex_count", G_TRIANGLES, MFP_ERR_INVALID_ARG);
    c->has_bad_index = 1;
    c->bad_index = 4;
    c = GC("index -1", G_TRIANGLES, MFP_ERR_INVALID_ARG);
    c->has_bad_index = 1;
    c->bad_index = -1;
    c = GC("index INT32_MIN", G_TRIANGLES, MFP_ERR_INVALID_ARG);
    c->has_bad_index = 1;
    c->bad_index = INT32_MIN;
    c = GC("index_count 7 (not a multiple of 3)", G_TRIANGLES, MFP_ERR_INVALID_ARG);
    c->has_counts = 1;
    c->vertex_count = 4;
    c->index_count = 7;
    c = GC("index_count 5 (not a multiple of 3)", G_TRIANGLES, MFP_ERR_INVALID_ARG);
    c->has_counts = 1;
    c->vertex_count = 4;
    c->index_count = 5;
    c = GC("index_count -3", G_TRIANGLES, MFP_ERR_INVALID_ARG);
    c->has_counts = 1;
    c->vertex_count = 4;
    c->index_count = -3;
    c = GC("vertex_count -1", G_TRIANGLES, MFP_ERR_INVALID_ARG);
    c->has_counts = 1;
    c->vertex_count = -1;
    c->index_count = 6;
    c = GC("vertex_count 3 (index 3 out of range)", G_TRIANGLES, MFP_ERR_INVALID_ARG);
    c->has_counts = 1;
    c->vertex_count = 3;
    c->index_count = 6;
    c = GC("NULL vertices", G_TRIANGLES, MFP_ERR_NULL);
    c->null_array = 1;
    c = GC("NULL indices", G_TRIANGLES, MFP_ERR_NULL);
    c->null_array2 = 1;
    c = GC("vertex beyond +MFP_MAX_COORDINATE", G_TRIANGLES, MFP_ERR_RANGE);
    c->has_pos = 1;
    c->pos = v3(0, 0, MAXCOORD + 1);
#undef GC
    assert_true(n <= NELEM(cases));

    count_alloc ca;
    ca_init(&ca);
    mfp_allocator a = {ca_alloc, ca_free, NULL};
    a.user = &ca;
    mfp_ground *g = make_ground(&a);
    mfp_hit before[16], after[16];
    assert_int_equal(ground_probe(g, before), 0);
    {
        int any = 0;
        for (int i = 0; i < 16; ++i) any |= before[i].hit;
        assert_true(any); /* the probe sees the ground, so a change would show */
    }
    for (int i = 0; i < n; ++i) {
        char name[160];
        snprintf(name, sizeof name, "%s: %s", kShapeNames[cases[i].shape], cases[i].name);
        const int live = ca.live_n;
        ++g_cases;
        mfp_status got = run_ground_add(g, &cases[i]);
        if (!(cases[i].has_alt && got == cases[i].alt)) expect_status(name, got, cases[i].want);
        CHECK(ca.live_n == live, "%s: %d allocation(s) left behind", name, ca.live_n - live);
        CHECK(ground_probe(g, after) == 0, "%s: probing the ground failed", name);
        CHECK(memcmp(before, after, sizeof before) == 0, "%s: the ground changed", name);
    }
    /* Controls: each shape's unbroken arguments are accepted (on a copy of
       the scene, so the probe above stays valid). */
    {
        mfp_ground *g2 = make_ground(&a);
        for (int sh = 0; sh < 4; ++sh) {
            ground_case ok;
            memset(&ok, 0, sizeof ok);
            ok.shape = sh;
            char name[96];
            snprintf(name, sizeof name, "%s (accepted): valid arguments", kShapeNames[sh]);
            ++g_cases;
            expect_status(name, run_ground_add(g2, &ok), MFP_OK);
        }
        mfp_ground_destroy(g2);
    }

    /* mfp_ground_raycast: non-zero for NULL arguments or a negative count,
       and then it writes no hit. */
    {
        mfp_ray rays[16];
        mfp_hit hits[16], orig[16];
        probe_rays(rays);
        static const struct {
            const char *name;
            int kind;
        } kRc[] = {{"NULL rays", 0}, {"NULL hits", 1}, {"NULL ground", 2}, {"count -1", 3}, {"count INT32_MIN", 4}};
        for (int i = 0; i < NELEM(kRc); ++i) {
            char name[96];
            snprintf(name, sizeof name, "mfp_ground_raycast: %s", kRc[i].name);
            memset(hits, 0xA5, sizeof hits);
            memcpy(orig, hits, sizeof hits);
            int32_t r = 0;
            switch (kRc[i].kind) {
                case 0: r = mfp_ground_raycast(NULL, hits, 16, g); break;
                case 1: r = mfp_ground_raycast(rays, NULL, 16, g); break;
                case 2: r = mfp_ground_raycast(rays, hits, 16, NULL); break;
                case 3: r = mfp_ground_raycast(rays, hits, -1, g); break;
                case 4: r = mfp_ground_raycast(rays, hits, INT32_MIN, g); break;
                default: break;
            }
            ++g_cases;
            CHECK(r != 0, "%s: returned 0", name);
            CHECK(memcmp(hits, orig, sizeof hits) == 0, "%s: hits were written", name);
        }
        ++g_cases;
        CHECK(mfp_ground_raycast(rays, hits, 16, g) == 0, "mfp_ground_raycast (accepted): valid call failed");
    }
    mfp_ground_destroy(g);
    ca_check_clean("mfp_ground_*", &ca);
    ca_release_all(&ca);

    /* mfp_ground_create */
    {
        mfp_ground *out;
        memset(&out, 0xA5, sizeof out);
        mfp_ground *const sentinel = out;
        ++g_cases;
        expect_status("mfp_ground_create: NULL out", mfp_ground_create(NULL, NULL), MFP_ERR_NULL);
        ca_init(&ca);
        ++g_cases;
        expect_status("mfp_ground_create: NULL out (allocator given)", mfp_ground_create(&a, NULL), MFP_ERR_NULL);
        CHECK(ca.live_n == 0, "mfp_ground_create: NULL out: allocation left behind");
        mfp_allocator bad = a;
        bad.alloc = NULL;
        ++g_cases;
        expect_status("mfp_ground_create: allocator with NULL alloc", mfp_ground_create(&bad, &out), MFP_ERR_NULL);
        CHECK(out == sentinel, "mfp_ground_create: allocator with NULL alloc: *out was written");
        bad = a;
        bad.free = NULL;
        ++g_cases;
        expect_status("mfp_ground_create: allocator with NULL free", mfp_ground_create(&bad, &out), MFP_ERR_NULL);
        CHECK(out == sentinel, "mfp_ground_create: allocator with NULL free: *out was written");
        CHECK(ca.live_n == 0, "mfp_ground_create: incomplete allocator: allocation left behind");

        int succeeded = 0;
        for (long k = 0; k < 16 && !succeeded; ++k) {
            char name[96];
            snprintf(name, sizeof name, "mfp_ground_create, alloc fails after %ld", k);
            ca_init(&ca);
            ca.fail_after = k;
            mfp_status s = mfp_ground_create(&a, &out);
            if (s == MFP_OK) {
                CHECK(k > 0, "%s: succeeded although every allocation failed", name);
                succeeded = 1;
                mfp_ground_destroy(out);
            } else {
                ++g_cases;
                expect_status(name, s, MFP_ERR_NO_MEMORY);
                CHECK(out == sentinel, "%s: *out was written", name);
            }
            ca_check_clean(name, &ca);
            ca_release_all(&ca);
        }
        CHECK(succeeded, "mfp_ground_create never succeeded");
    }

    /* Adding shapes when the allocator runs dry after k more allocations:
       until it succeeds, each attempt must fail with MFP_ERR_NO_MEMORY,
       leave nothing allocated and the ground as it was. (A shape that needs
       no memory succeeds at once.) */
    for (int sh = 0; sh < 4; ++sh) {
        int succeeded = 0;
        for (long k = 0; k < 16 && !succeeded; ++k) {
            char name[128];
            snprintf(name, sizeof name, "%s, alloc fails after %ld", kShapeNames[sh], k);
            ca_init(&ca);
            mfp_ground *g3 = make_ground(&a);
            mfp_hit h0[16], h1[16];
            assert_int_equal(ground_probe(g3, h0), 0);
            const int live = ca.live_n;
            ca.fail_after = k;
            ground_case ok;
            memset(&ok, 0, sizeof ok);
            ok.shape = sh;
            mfp_status s = run_ground_add(g3, &ok);
            ca.fail_after = -1;
            if (s == MFP_OK) {
                succeeded = 1;
            } else {
                ++g_cases;
                expect_status(name, s, MFP_ERR_NO_MEMORY);
                CHECK(ca.live_n == live, "%s: %d allocation(s) left behind", name, ca.live_n - live);
                CHECK(ground_probe(g3, h1) == 0 && memcmp(h0, h1, sizeof h0) == 0, "%s: the ground changed", name);
            }
            mfp_ground_destroy(g3);
            ca_check_clean(name, &ca);
            ca_release_all(&ca);
        }
        CHECK(succeeded, "%s never succeeded", kShapeNames[sh]);
    }

    /* Planes and boxes fit in spare capacity at first: keep adding, each a
       little higher (so the newest is what the probe sees), with the
       allocator refusing everything, until the ground has to grow. That
       call must fail with MFP_ERR_NO_MEMORY, leaving the ground like a twin
       that got the same successful calls. */
    for (int sh = G_PLANE; sh <= G_BOX; ++sh) {
        char name[128];
        snprintf(name, sizeof name, "%s, growing with the allocator refusing", kShapeNames[sh]);
        count_alloc ca_ref;
        ca_init(&ca);
        ca_init(&ca_ref);
        mfp_allocator a_ref = {ca_alloc, ca_free, NULL};
        a_ref.user = &ca_ref;
        mfp_ground *g4 = make_ground(&a), *ref = make_ground(&a_ref);
        const int live = ca.live_n;
        ca.fail_after = 0;
        mfp_status s = MFP_OK;
        for (int i = 0; i < 1024 && s == MFP_OK; ++i) {
            const mfp_fixed y = ONE / 2 + i * (ONE / 1024);
            const int32_t layer = i % 32;
            if (sh == G_PLANE) {
                s = mfp_ground_add_plane(g4, v3(0, y, 0), v3(0, ONE, 0), layer);
                if (s == MFP_OK) assert_int_equal(mfp_ground_add_plane(ref, v3(0, y, 0), v3(0, ONE, 0), layer), MFP_OK);
            } else {
                s = mfp_ground_add_box(g4, v3(0, y, 0), v3(2 * ONE, ONE / 4096, 2 * ONE), kIdentity, layer);
                if (s == MFP_OK)
                    assert_int_equal(
                        mfp_ground_add_box(ref, v3(0, y, 0), v3(2 * ONE, ONE / 4096, 2 * ONE), kIdentity, layer),
                        MFP_OK);
            }
        }
        ca.fail_after = -1;
        ++g_cases;
        expect_status(name, s, MFP_ERR_NO_MEMORY);
        CHECK(ca.live_n == live, "%s: %d allocation(s) left behind", name, ca.live_n - live);
        mfp_hit h0[16], h1[16];
        CHECK(ground_probe(g4, h0) == 0 && ground_probe(ref, h1) == 0 && memcmp(h0, h1, sizeof h0) == 0,
              "%s: the ground differs from its twin", name);
        mfp_ground_destroy(g4);
        mfp_ground_destroy(ref);
        ca_check_clean(name, &ca);
        ca_check_clean(name, &ca_ref);
        ca_release_all(&ca);
        ca_release_all(&ca_ref);
    }

    mfp_ground_destroy(NULL);
    ++g_cases;
    end_test("reference ground");
}

#endif /* MFP_TEST_NO_GROUND */

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_values),
        cmocka_unit_test(test_context_create),
        cmocka_unit_test(test_character_create),
        cmocka_unit_test(test_no_memory),
        cmocka_unit_test(test_set_defs),
        cmocka_unit_test(test_runtime),
        cmocka_unit_test(test_step_bad_input),
        cmocka_unit_test(test_step_accepted),
        cmocka_unit_test(test_callback),
#ifndef MFP_TEST_NO_GROUND
        cmocka_unit_test(test_ground),
#endif
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* Memory: a character holds only the limbs it has (and room for debug rays
   only when a limb draws them), the context's step scratch grows with the
   rays its characters can cast, and every way a character can need more room
   (a definition that turns debug rays on, a state with more limbs) asks the
   allocator, and on refusal returns MFP_ERR_NO_MEMORY and changes nothing;
   so does creating a context or a character the allocator refuses. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "counting_allocator.h"
#include "mfp.h"
#include "test_world.h"

/* The budget for what a biped keeps between steps. */
#define BIPED_BUDGET 1024

static const int32_t kAll[4] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_LEFT_HAND, MFP_LIMB_RIGHT_HAND};

static void with_debug_rays(mfp_limb_def *d) { d->debug_rays = 1; }

typedef struct rig {
    test_world world;
    counting_allocator counts;
    mfp_allocator allocator;
    mfp_context *ctx;
} rig;

static void rig_open(rig *r) {
    test_world_init(&r->world);
    test_world_add_plane(&r->world, 0, 0, 0, 0, 1, 0, 0);
    r->allocator = counting_allocator_make(&r->counts);
    r->ctx = test_context_with(&r->world, &r->allocator);
    assert_non_null(r->ctx);
}

static void rig_close(rig *r) {
    mfp_context_destroy(r->ctx);
    assert_int_equal(r->counts.allocs, r->counts.frees);
    assert_int_equal(r->counts.live_bytes, 0);
    assert_allocator_clean(&r->counts);
}

/* The bytes a new character takes once the scratch has room for it already. */
static long character_bytes(rig *r, int limbs, limb_tuner tune, mfp_character **out) {
    assert_int_equal(mfp_context_reserve(r->ctx, 16), MFP_OK);
    const long before = r->counts.live_bytes, allocs = r->counts.allocs;
    *out = test_character(r->ctx, kAll, limbs, tune);
    assert_non_null(*out);
    assert_int_equal(r->counts.allocs, allocs + 1); /* one allocation: handle and limbs together */
    return r->counts.live_bytes - before;
}

static mfp_frame_input standing(void) { return test_frame(1.0 / 60, v3(0, 0.1, 0), quat_axis_angle(0, 1, 0, 0)); }

static void step_ok(mfp_character *ch, mfp_frame_output *out) {
    const mfp_frame_input in = standing();
    *out = test_output();
    assert_int_equal(mfp_step(ch, &in, out), MFP_OK);
}

static int32_t debug_ray_count(const mfp_character *ch) {
    int32_t count = -1;
    assert_int_equal(mfp_get_debug_rays(ch, NULL, 0, &count), MFP_OK);
    return count;
}

static uint64_t hash_of(const mfp_character *ch) {
    uint64_t h = 0;
    assert_int_equal(mfp_state_hash(ch, &h), MFP_OK);
    return h;
}

static void a_character_holds_only_its_limbs(void **state) {
    (void)state;
    rig r;
    rig_open(&r);
    mfp_character *biped, *quadruped, *debug_biped;
    const long b = character_bytes(&r, 2, NULL, &biped);
    const long q = character_bytes(&r, 4, NULL, &quadruped);
    const long d = character_bytes(&r, 2, with_debug_rays, &debug_biped);
    printf("  character bytes: biped %ld, quadruped %ld, biped drawing debug rays %ld\n", b, q, d);
    assert_true(b <= BIPED_BUDGET);
    /* b = header + 2 limbs and q = header + 4 limbs: a biped that kept room for four limbs
       would cost what the quadruped does, and the header left over must be positive. */
    assert_true(q > b);
    assert_true(2 * b - q > 0);
    /* Room for 12 debug rays (six per limb: three from the foot, three from the plant), each
       at least its three points. */
    assert_true(d - b >= 12 * 3 * (long)sizeof(mfp_vec3));
    rig_close(&r);
}

static void scratch_grows_with_the_rays_characters_can_cast(void **state) {
    (void)state;
    /* Eight bipeds cast at most 96 rays; eight quadrupeds 192: the scratch of the first
       must be smaller by about 96 rays and hits. */
    long live[2];
    for (int kind = 0; kind < 2; ++kind) {
        rig r;
        rig_open(&r);
        for (int i = 0; i < 8; ++i) assert_non_null(test_character(r.ctx, kAll, kind ? 4 : 2, NULL));
        live[kind] = r.counts.live_bytes;
        rig_close(&r);
    }
    const long ray_and_hit = (long)(sizeof(mfp_ray) + sizeof(mfp_hit));
    printf("  8 bipeds %ld bytes, 8 quadrupeds %ld bytes\n", live[0], live[1]);
    assert_true(live[1] - live[0] >= 96 * ray_and_hit);
}

static void debug_rays_turned_on_later_get_room(void **state) {
    (void)state;
    rig r;
    rig_open(&r);
    mfp_character *ch;
    character_bytes(&r, 2, NULL, &ch);
    mfp_frame_output out;
    step_ok(ch, &out);
    assert_int_equal(debug_ray_count(ch), 0);

    mfp_limb_def def;
    def.struct_size = sizeof def;
    assert_int_equal(mfp_get_limb_def(ch, MFP_LIMB_LEFT_FOOT, &def), MFP_OK);
    def.debug_rays = 1;
    /* Refused: nothing changes, not even the definition. */
    const uint64_t before = hash_of(ch);
    r.counts.refuse = 1;
    assert_int_equal(mfp_set_limb_def(ch, &def), MFP_ERR_NO_MEMORY);
    r.counts.refuse = 0;
    assert_true(hash_of(ch) == before);
    mfp_limb_def now;
    now.struct_size = sizeof now;
    assert_int_equal(mfp_get_limb_def(ch, MFP_LIMB_LEFT_FOOT, &now), MFP_OK);
    assert_int_equal(now.debug_rays, 0);

    /* Granted: the left foot's rays come back, straight down from foot_offset_distance above
       the ankle, the foot ray hitting the plane y = 0 under the ankle. */
    assert_int_equal(mfp_set_limb_def(ch, &def), MFP_OK);
    step_ok(ch, &out);
    mfp_debug_ray rays[24];
    int32_t count = 0;
    assert_int_equal(mfp_get_debug_rays(ch, rays, 24, &count), MFP_OK);
    assert_true(count == 3 || count == 6); /* six once the foot is planted */
    for (int32_t i = 0; i < count; ++i) {
        assert_int_equal(rays[i].limb, MFP_LIMB_LEFT_FOOT);
        assert_true(fabs(dbl(rays[i].from.y) - (0.1 + dbl(def.foot_offset_distance))) < 1e-4);
        assert_true(rays[i].to.x == rays[i].from.x && rays[i].to.z == rays[i].from.z);
        if (rays[i].kind == MFP_RAY_FOOT) {
            assert_int_equal(rays[i].hit, 1);
            assert_true(fabs(dbl(rays[i].hit_point.y)) < 1e-4 && fabs(dbl(rays[i].hit_point.x)) < 1e-4);
        }
    }
    /* Turning them off and on again needs no new room. */
    def.debug_rays = 0;
    assert_int_equal(mfp_set_limb_def(ch, &def), MFP_OK);
    def.debug_rays = 1;
    r.counts.refuse = 1;
    assert_int_equal(mfp_set_limb_def(ch, &def), MFP_OK);
    r.counts.refuse = 0;
    rig_close(&r);
}

static void a_state_with_more_limbs_asks_for_room(void **state) {
    (void)state;
    rig r;
    rig_open(&r);
    mfp_character *quadruped = test_character(r.ctx, kAll, 4, with_debug_rays);
    mfp_character *biped = test_character(r.ctx, kAll, 2, NULL);
    mfp_character *twin = test_character(r.ctx, kAll, 2, NULL);
    assert_non_null(quadruped);
    assert_non_null(biped);
    assert_non_null(twin);
    mfp_frame_output out;
    for (int i = 0; i < 30; ++i) step_ok(quadruped, &out), step_ok(biped, &out), step_ok(twin, &out);
    uint8_t saved[MFP_STATE_MAX_SIZE];
    size_t size = 0;
    assert_int_equal(mfp_save_state(quadruped, saved, sizeof saved, &size), MFP_OK);

    /* Refused: the biped stays a biped and steps on exactly like its twin. */
    r.counts.refuse = 1;
    assert_int_equal(mfp_load_state(biped, saved, size), MFP_ERR_NO_MEMORY);
    r.counts.refuse = 0;
    assert_true(hash_of(biped) == hash_of(twin));
    mfp_frame_output a, b;
    step_ok(biped, &a);
    step_ok(twin, &b);
    assert_memory_equal(&a, &b, sizeof a);

    /* Granted: it becomes the quadruped, debug rays and all, and all three still step in one
       batch (the scratch grew for its extra rays). */
    assert_int_equal(mfp_load_state(biped, saved, size), MFP_OK);
    assert_true(hash_of(biped) == hash_of(quadruped));
    const long allocs = r.counts.allocs;
    mfp_character *all[3] = {quadruped, biped, twin};
    mfp_frame_input inputs[3] = {standing(), standing(), standing()};
    mfp_frame_output outputs[3] = {test_output(), test_output(), test_output()};
    assert_int_equal(mfp_step_many(r.ctx, all, inputs, outputs, 3), MFP_OK);
    assert_int_equal(r.counts.allocs, allocs); /* stepping never allocates */
    assert_memory_equal(&outputs[0], &outputs[1], sizeof outputs[0]);
    assert_true(debug_ray_count(biped) == debug_ray_count(quadruped));
    assert_true(debug_ray_count(biped) >= 12);
    /* And back: a smaller state fits in the room it has. */
    uint8_t small[MFP_STATE_MAX_SIZE];
    assert_int_equal(mfp_save_state(twin, small, sizeof small, &size), MFP_OK);
    r.counts.refuse = 1;
    assert_int_equal(mfp_load_state(biped, small, size), MFP_OK);
    r.counts.refuse = 0;
    assert_true(hash_of(biped) == hash_of(twin));
    rig_close(&r);
}

/* Refusing the allocation after k granted ones, for k = 0, 1, ... until the
   context is created: each refusal is MFP_ERR_NO_MEMORY with *out untouched
   and nothing left allocated. */
static mfp_status create_context(const mfp_allocator *a, void *world, void **out) {
    mfp_context_def def;
    mfp_context_def_default(&def);
    def.raycast = test_world_raycast;
    def.raycast_user = world;
    def.allocator = a;
    mfp_context *ctx = (mfp_context *)*out;
    const mfp_status s = mfp_context_create(&def, &ctx);
    *out = ctx;
    return s;
}
static void destroy_context(void *ctx) { mfp_context_destroy((mfp_context *)ctx); }
static void a_context_the_allocator_refuses_is_not_created(void **state) {
    (void)state;
    test_world world;
    test_world_init(&world);
    assert_created_despite_refusals(create_context, destroy_context, &world);
}

/* Likewise for a character (two limbs drawing debug rays, one not) in a
   context that holds one like it: the refusals leave nothing allocated, and
   the context and its other character step on. */
static void tune_some_debug_rays(mfp_limb_def *d) { d->debug_rays = d->limb != MFP_LIMB_RIGHT_FOOT; }

static void a_character_the_allocator_refuses_is_not_created(void **state) {
    (void)state;
    static const int32_t kThree[3] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_RIGHT_HAND};
    int created = 0;
    for (long k = 0; k < 16 && !created; ++k) {
        rig r;
        rig_open(&r);
        mfp_character *other = test_character(r.ctx, kThree, 3, tune_some_debug_rays);
        assert_non_null(other);
        const int live = r.counts.live_blocks;
        mfp_limb_def limbs[3];
        for (int i = 0; i < 3; ++i) mfp_limb_def_default(&limbs[i], kThree[i]), tune_some_debug_rays(&limbs[i]);
        mfp_character_def def;
        mfp_character_def_default(&def);
        def.limbs = limbs;
        def.limb_count = 3;
        mfp_character *const untouched = (mfp_character *)&r;
        mfp_character *ch = untouched;
        r.counts.fail_after = k;
        const mfp_status s = mfp_character_create(r.ctx, &def, &ch);
        r.counts.fail_after = -1;
        if (s == MFP_OK) {
            assert_true(k > 0);
            created = 1;
        } else {
            assert_int_equal(s, MFP_ERR_NO_MEMORY);
            assert_ptr_equal(ch, untouched);
            assert_int_equal(r.counts.live_blocks, live);
        }
        mfp_frame_output out;
        step_ok(other, &out);
        rig_close(&r);
    }
    assert_true(created);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_character_holds_only_its_limbs),
        cmocka_unit_test(scratch_grows_with_the_rays_characters_can_cast),
        cmocka_unit_test(debug_rays_turned_on_later_get_room),
        cmocka_unit_test(a_state_with_more_limbs_asks_for_room),
        cmocka_unit_test(a_context_the_allocator_refuses_is_not_created),
        cmocka_unit_test(a_character_the_allocator_refuses_is_not_created),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* Stepping in two phases (mfp.h: mfp_step_begin, mfp_step_end, mfp_step_cancel): the engine
   casts the rays itself, with the same results as the callback, bit for bit; while a step is
   open, what would touch its characters or the context's scratch is refused and changes
   nothing; cancel leaves everything as it was; no allocation. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "counting_allocator.h"
#include "mfp.h"
#include "test_crowd.h"
#include "test_scene.h"

#define MAX_RAYS (MAX_CROWD * MFP_LIMB_COUNT * 6)

static mfp_ray g_rays[MAX_RAYS];
static mfp_hit g_hits[MAX_RAYS];

/* One step of c's first n characters in two phases, the rays cast by the test's own world
   (as an engine would with its physics). */
static mfp_status step_in_two_phases(crowd *c, const mfp_frame_input *inputs, mfp_frame_output *outputs, int n) {
    int32_t ray_count = -1;
    mfp_status s = mfp_step_begin(c->ctx, c->chars, inputs, n, g_rays, MAX_RAYS, &ray_count);
    if (s != MFP_OK) return s;
    memset(g_hits, 0, sizeof g_hits);
    assert_int_equal(test_world_raycast(g_rays, g_hits, ray_count, &c->world), 0);
    return mfp_step_end(c->ctx, g_hits, ray_count, outputs);
}

static void assert_same_characters(const crowd *a, const crowd *b, int n) {
    for (int i = 0; i < n; ++i) {
        uint64_t ha = 0, hb = 0;
        assert_int_equal(mfp_state_hash(a->chars[i], &ha), MFP_OK);
        assert_int_equal(mfp_state_hash(b->chars[i], &hb), MFP_OK);
        assert_true(ha == hb);
        mfp_debug_ray ra[24], rb[24];
        int32_t ca = -1, cb = -2;
        assert_int_equal(mfp_get_debug_rays(a->chars[i], ra, 24, &ca), MFP_OK);
        assert_int_equal(mfp_get_debug_rays(b->chars[i], rb, 24, &cb), MFP_OK);
        assert_int_equal(ca, cb);
        assert_memory_equal(ra, rb, sizeof ra[0] * (size_t)ca);
    }
}

static void two_phases_equal_the_callback_bit_for_bit(void **state) {
    (void)state;
    static crowd phased, called;
    static mfp_frame_input inputs[MAX_CROWD];
    static mfp_frame_output a[MAX_CROWD], b[MAX_CROWD];
    const int sizes[3] = {1, 3, MAX_CROWD};
    for (int s = 0; s < 3; ++s) {
        const int n = sizes[s];
        crowd_open(&phased, n, NULL);
        crowd_open(&called, n, NULL);
        int planted = 0;
        for (int frame = 0; frame < 240; ++frame) {
            for (int i = 0; i < n; ++i) inputs[i] = walker(i, frame), a[i] = test_output(), b[i] = test_output();
            assert_int_equal(step_in_two_phases(&phased, inputs, a, n), MFP_OK);
            assert_int_equal(mfp_step_many(called.ctx, called.chars, inputs, b, n), MFP_OK);
            assert_int_equal(phased.world.calls, frame + 1); /* the test cast once per step */
            /* The rays handed out are the ones the callback was asked. */
            assert_int_equal(phased.world.last_count, called.world.last_count);
            const int shown = called.world.last_count < TEST_WORLD_MAX_RAYS ? called.world.last_count
                                                                             : TEST_WORLD_MAX_RAYS;
            assert_memory_equal(phased.world.last_rays, called.world.last_rays, sizeof(mfp_ray) * (size_t)shown);
            assert_memory_equal(a, b, sizeof a[0] * (size_t)n);
            for (int i = 0; i < n; ++i)
                for (int l = 0; l < 4; ++l) planted += (a[i].limbs[l].flags & MFP_FLAG_PLANTED) != 0;
        }
        assert_true(planted > 0);
        assert_same_characters(&phased, &called, n);
        mfp_context_destroy(phased.ctx);
        mfp_context_destroy(called.ctx);
    }
}

/* What a character's state is, as bytes and hash, to compare before and after. */
typedef struct snapshot {
    uint8_t bytes[MFP_STATE_MAX_SIZE];
    size_t size;
    uint64_t hash;
} snapshot;

static snapshot take(const mfp_character *ch) {
    snapshot s;
    memset(&s, 0, sizeof s);
    assert_int_equal(mfp_save_state(ch, s.bytes, sizeof s.bytes, &s.size), MFP_OK);
    assert_int_equal(mfp_state_hash(ch, &s.hash), MFP_OK);
    return s;
}

static void assert_unchanged(const mfp_character *ch, const snapshot *before) {
    uint64_t hash = 0;
    assert_int_equal(mfp_state_hash(ch, &hash), MFP_OK);
    assert_true(hash == before->hash);
}

/* Steps all three of c's characters 30 frames and gives their inputs for the next; then
   begin_last_two opens a step of the last two (3 and 4 limbs), the first (2 limbs) out of it. */
static void open_step(crowd *c, mfp_frame_input *inputs) {
    for (int frame = 0; frame < 30; ++frame) {
        mfp_frame_input in[3] = {walker(0, frame), walker(1, frame), walker(2, frame)};
        mfp_frame_output out[3] = {test_output(), test_output(), test_output()};
        assert_int_equal(mfp_step_many(c->ctx, c->chars, in, out, 3), MFP_OK);
    }
    inputs[0] = walker(0, 30), inputs[1] = walker(1, 30), inputs[2] = walker(2, 30);
}

/* c and its twin, alike, each stepped 30 frames; inputs[] gets their inputs for the next. */
static void open_twins(crowd *c, crowd *twin, mfp_frame_input *inputs, const mfp_allocator *a) {
    mfp_frame_input twin_inputs[3];
    crowd_open(c, 3, a);
    crowd_open(twin, 3, NULL);
    open_step(c, inputs);
    open_step(twin, twin_inputs);
}

static void begin_last_two(crowd *c, const mfp_frame_input *inputs, int32_t *ray_count) {
    assert_int_equal(mfp_step_begin(c->ctx, &c->chars[1], &inputs[1], 2, g_rays, MAX_RAYS, ray_count), MFP_OK);
    assert_true(*ray_count > 0);
}

static void an_open_step_refuses_what_would_touch_it(void **state) {
    (void)state;
    static crowd c, twin;
    counting_allocator counts;
    const mfp_allocator a = counting_allocator_make(&counts);
    mfp_frame_input inputs[3];
    int32_t ray_count = 0, twin_rays = 0;
    open_twins(&c, &twin, inputs, &a);
    mfp_character *ch = c.chars[1], *outside = c.chars[0];
    const snapshot was = take(ch), was2 = take(c.chars[2]);
    begin_last_two(&c, inputs, &ray_count);
    begin_last_two(&twin, inputs, &twin_rays);
    assert_int_equal(twin_rays, ray_count);

    /* Every call that would change, save or load a character of the step. */
    mfp_limb_def limb;
    mfp_limb_def_default(&limb, MFP_LIMB_LEFT_FOOT);
    mfp_pelvis_def pelvis;
    mfp_pelvis_def_default(&pelvis);
    size_t written = 12345;
    uint8_t buffer[MFP_STATE_MAX_SIZE];
    assert_int_equal(mfp_set_limb_active(ch, MFP_LIMB_LEFT_FOOT, 0), MFP_ERR_IN_STEP);
    assert_int_equal(mfp_set_layer_mask(ch, 1), MFP_ERR_IN_STEP);
    assert_int_equal(mfp_enable_plant(ch, MFP_LIMB_LEFT_FOOT, fx(1)), MFP_ERR_IN_STEP);
    assert_int_equal(mfp_disable_plant(ch, MFP_LIMB_LEFT_FOOT, fx(1)), MFP_ERR_IN_STEP);
    assert_int_equal(mfp_set_plant_blend_weight(ch, MFP_LIMB_LEFT_FOOT, fx(0.5)), MFP_ERR_IN_STEP);
    assert_int_equal(mfp_set_limb_def(ch, &limb), MFP_ERR_IN_STEP);
    assert_int_equal(mfp_set_pelvis_def(ch, &pelvis), MFP_ERR_IN_STEP);
    assert_int_equal(mfp_save_state(ch, buffer, sizeof buffer, &written), MFP_ERR_IN_STEP);
    assert_int_equal(written, 12345);
    assert_int_equal(mfp_load_state(ch, was2.bytes, was2.size), MFP_ERR_IN_STEP);
    /* Stepping any character of the context (the one outside the step too), and growing it. */
    mfp_frame_output out = test_output();
    const int calls = c.world.calls;
    assert_int_equal(mfp_step(outside, &inputs[0], &out), MFP_ERR_IN_STEP);
    assert_int_equal(mfp_step_many(c.ctx, &outside, &inputs[0], &out, 1), MFP_ERR_IN_STEP);
    int32_t other_rays = -7;
    assert_int_equal(mfp_step_begin(c.ctx, &outside, &inputs[0], 1, g_rays, MAX_RAYS, &other_rays), MFP_ERR_IN_STEP);
    assert_int_equal(other_rays, -7);
    assert_int_equal(c.world.calls, calls);
    mfp_character *made = NULL;
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.limb_count = 1;
    def.limbs = &limb;
    assert_int_equal(mfp_character_create(c.ctx, &def, &made), MFP_ERR_IN_STEP);
    assert_null(made);
    assert_int_equal(mfp_context_reserve(c.ctx, 50), MFP_ERR_IN_STEP);
    /* Destroying the step's character or the context does nothing: both stay valid. */
    mfp_character_destroy(ch);
    mfp_context_destroy(c.ctx);
    /* The getters still answer, from the state before the step. */
    int32_t active = -1;
    uint32_t mask = 0;
    mfp_fixed weight = -1;
    mfp_limb_def got = limb;
    assert_int_equal(mfp_is_limb_active(ch, MFP_LIMB_LEFT_FOOT, &active), MFP_OK);
    assert_int_equal(active, 1);
    assert_int_equal(mfp_get_layer_mask(ch, &mask), MFP_OK);
    assert_int_equal(mask, 0xFFFFFFFFu);
    assert_int_equal(mfp_get_plant_blend_weight(ch, MFP_LIMB_LEFT_FOOT, &weight), MFP_OK);
    assert_int_equal(weight, MFP_FIXED_ONE);
    assert_int_equal(mfp_get_limb_def(ch, MFP_LIMB_LEFT_FOOT, &got), MFP_OK);
    assert_int_equal(got.solve_leg, 1);
    int32_t debug_count = -1;
    assert_int_equal(mfp_get_debug_rays(ch, NULL, 0, &debug_count), MFP_OK);
    assert_true(debug_count > 0);
    assert_unchanged(ch, &was);
    assert_unchanged(c.chars[2], &was2);

    /* The character outside the step may still change, save and load: even a load that grows
       the context's ray scratch under the open step (its two limbs become the four of a state). */
    assert_int_equal(mfp_set_layer_mask(outside, 3), MFP_OK);
    const long allocs = counts.allocs;
    assert_int_equal(mfp_load_state(outside, was2.bytes, was2.size), MFP_OK);
    assert_true(counts.allocs >= allocs + 2); /* the character's storage and the ray scratch grew */
    assert_unchanged(outside, &was2);

    /* The step finishes as if nothing had happened in between. */
    memset(g_hits, 0, sizeof g_hits);
    test_world_raycast(g_rays, g_hits, ray_count, &c.world);
    mfp_frame_output got_out[2] = {test_output(), test_output()}, want[2] = {test_output(), test_output()};
    assert_int_equal(mfp_step_end(c.ctx, g_hits, ray_count, got_out), MFP_OK);
    assert_int_equal(mfp_step_end(twin.ctx, g_hits, ray_count, want), MFP_OK);
    assert_memory_equal(got_out, want, sizeof got_out);
    const crowd *pair[2] = {&c, &twin};
    for (int k = 1; k < 3; ++k) {
        uint64_t h0 = 0, h1 = 0;
        assert_int_equal(mfp_state_hash(pair[0]->chars[k], &h0), MFP_OK);
        assert_int_equal(mfp_state_hash(pair[1]->chars[k], &h1), MFP_OK);
        assert_true(h0 == h1);
    }
    /* Closed: everything works again, and there is nothing left to end. */
    assert_int_equal(mfp_set_limb_active(ch, MFP_LIMB_LEFT_FOOT, 1), MFP_OK);
    assert_int_equal(mfp_step_end(c.ctx, g_hits, ray_count, got_out), MFP_ERR_INVALID_ARG);
    mfp_context_destroy(c.ctx);
    mfp_context_destroy(twin.ctx);
    assert_allocator_clean(&counts);
}

/* Steps c and twin on together for frames [from, to), c through the callback, and holds them
   equal. */
static void assert_step_on_alike(crowd *c, crowd *twin, int from, int to) {
    for (int frame = from; frame < to; ++frame) {
        mfp_frame_input in[3] = {walker(0, frame), walker(1, frame), walker(2, frame)};
        mfp_frame_output a[3] = {test_output(), test_output(), test_output()};
        mfp_frame_output b[3] = {test_output(), test_output(), test_output()};
        assert_int_equal(mfp_step_many(c->ctx, c->chars, in, a, 3), MFP_OK);
        assert_int_equal(mfp_step_many(twin->ctx, twin->chars, in, b, 3), MFP_OK);
        assert_memory_equal(a, b, sizeof a);
    }
    assert_same_characters(c, twin, 3);
}

static void cancel_and_refused_ends_leave_everything_as_it_was(void **state) {
    (void)state;
    static crowd c, twin;
    mfp_frame_input inputs[3];
    open_twins(&c, &twin, inputs, NULL);
    int32_t ray_count = 0;
    begin_last_two(&c, inputs, &ray_count);
    memset(g_hits, 0, sizeof g_hits);
    test_world_raycast(g_rays, g_hits, ray_count, &c.world);
    mfp_frame_output out[2] = {test_output(), test_output()};
    memset(&out[0].limbs, 0xA5, sizeof out[0].limbs);
    memset(&out[1].limbs, 0xA5, sizeof out[1].limbs);
    mfp_frame_output untouched[2];
    memcpy(untouched, out, sizeof out);
    /* A hit count other than the step's, a NULL or a wrong struct_size: refused, still open. */
    assert_int_equal(mfp_step_end(c.ctx, g_hits, ray_count - 1, out), MFP_ERR_INVALID_ARG);
    assert_int_equal(mfp_step_end(c.ctx, g_hits, ray_count + 1, out), MFP_ERR_INVALID_ARG);
    assert_int_equal(mfp_step_end(c.ctx, NULL, ray_count, out), MFP_ERR_NULL);
    assert_int_equal(mfp_step_end(c.ctx, g_hits, ray_count, NULL), MFP_ERR_NULL);
    out[1].struct_size = 4;
    assert_int_equal(mfp_step_end(c.ctx, g_hits, ray_count, out), MFP_ERR_STRUCT_SIZE);
    out[1].struct_size = sizeof out[1];
    assert_memory_equal(out, untouched, sizeof out);
    assert_int_equal(mfp_set_layer_mask(c.chars[1], 1), MFP_ERR_IN_STEP); /* still open */
    /* Cancel closes it with nothing changed: both crowds go on alike. */
    mfp_step_cancel(c.ctx);
    mfp_step_cancel(c.ctx); /* and again: a no-op */
    mfp_step_cancel(NULL);
    assert_memory_equal(out, untouched, sizeof out);
    assert_step_on_alike(&c, &twin, 30, 90);
    mfp_context_destroy(c.ctx);
    mfp_context_destroy(twin.ctx);
}

static void a_small_ray_buffer_changes_nothing(void **state) {
    (void)state;
    static crowd c, twin;
    mfp_frame_input inputs[3];
    open_twins(&c, &twin, inputs, NULL);
    int32_t needed = -1;
    assert_int_equal(mfp_step_begin(c.ctx, c.chars, inputs, 3, NULL, 0, &needed), MFP_ERR_BUFFER_TOO_SMALL);
    assert_true(needed >= 3 * 6); /* three per limb, and the feet planted cast three more */
    memset(g_rays, 0x5A, sizeof g_rays);
    static mfp_ray pattern[MAX_RAYS];
    memcpy(pattern, g_rays, sizeof pattern);
    int32_t asked = -1;
    assert_int_equal(mfp_step_begin(c.ctx, c.chars, inputs, 3, g_rays, needed - 1, &asked), MFP_ERR_BUFFER_TOO_SMALL);
    assert_int_equal(asked, needed);
    assert_memory_equal(g_rays, pattern, sizeof pattern);
    /* No step is open: the characters may change (and change back), and steps go on alike. */
    assert_int_equal(mfp_set_layer_mask(c.chars[0], 0xFFFFFFFFu), MFP_OK);
    assert_int_equal(mfp_step_end(c.ctx, g_hits, needed, NULL), MFP_ERR_INVALID_ARG);
    int32_t exact = -1;
    assert_int_equal(mfp_step_begin(c.ctx, c.chars, inputs, 3, g_rays, needed, &exact), MFP_OK);
    assert_int_equal(exact, needed);
    mfp_step_cancel(c.ctx);
    assert_step_on_alike(&c, &twin, 30, 60);
    mfp_context_destroy(c.ctx);
    mfp_context_destroy(twin.ctx);
}

static void begin_and_end_check_their_arguments(void **state) {
    (void)state;
    static crowd c, other;
    crowd_open(&c, 3, NULL);
    crowd_open(&other, 1, NULL);
    mfp_frame_input in[3] = {walker(0, 0), walker(1, 0), walker(2, 0)};
    int32_t n = -5;
    assert_int_equal(mfp_step_begin(NULL, c.chars, in, 3, g_rays, MAX_RAYS, &n), MFP_ERR_NULL);
    assert_int_equal(mfp_step_begin(c.ctx, c.chars, in, 3, g_rays, MAX_RAYS, NULL), MFP_ERR_NULL);
    assert_int_equal(mfp_step_begin(c.ctx, NULL, in, 3, g_rays, MAX_RAYS, &n), MFP_ERR_NULL);
    assert_int_equal(mfp_step_begin(c.ctx, c.chars, NULL, 3, g_rays, MAX_RAYS, &n), MFP_ERR_NULL);
    assert_int_equal(mfp_step_begin(c.ctx, c.chars, in, 3, NULL, MAX_RAYS, &n), MFP_ERR_NULL);
    assert_int_equal(mfp_step_begin(c.ctx, c.chars, in, -1, g_rays, MAX_RAYS, &n), MFP_ERR_RANGE);
    assert_int_equal(mfp_step_begin(c.ctx, c.chars, in, 3, g_rays, -1, &n), MFP_ERR_RANGE);
    mfp_character *foreign[3] = {c.chars[0], other.chars[0], c.chars[2]};
    assert_int_equal(mfp_step_begin(c.ctx, foreign, in, 3, g_rays, MAX_RAYS, &n), MFP_ERR_INVALID_ARG);
    mfp_character *twice[3] = {c.chars[0], c.chars[1], c.chars[0]};
    assert_int_equal(mfp_step_begin(c.ctx, twice, in, 3, g_rays, MAX_RAYS, &n), MFP_ERR_INVALID_ARG);
    mfp_frame_input bad[3] = {in[0], in[1], in[2]};
    bad[2].dt = 0;
    assert_int_equal(mfp_step_begin(c.ctx, c.chars, bad, 3, g_rays, MAX_RAYS, &n), MFP_ERR_RANGE);
    assert_int_equal(n, -5);
    assert_int_equal(mfp_step_end(NULL, g_hits, 0, NULL), MFP_ERR_NULL);
    assert_int_equal(mfp_step_end(c.ctx, g_hits, 0, NULL), MFP_ERR_INVALID_ARG); /* none open */
    assert_int_equal(c.world.calls, 0);
    /* A step of no characters opens, casts nothing and closes. */
    assert_int_equal(mfp_step_begin(c.ctx, NULL, NULL, 0, NULL, 0, &n), MFP_OK);
    assert_int_equal(n, 0);
    assert_int_equal(mfp_step_end(c.ctx, NULL, 0, NULL), MFP_OK);
    assert_string_equal(mfp_status_name(MFP_ERR_IN_STEP), "MFP_ERR_IN_STEP");
    mfp_context_destroy(c.ctx);
    mfp_context_destroy(other.ctx);
}

static void a_context_without_a_callback_steps_in_two_phases_only(void **state) {
    (void)state;
    static crowd phased, called;
    crowd_open(&called, 3, NULL);
    crowd_world(&phased.world);
    mfp_context_def def;
    mfp_context_def_default(&def);
    assert_null(def.raycast);
    assert_int_equal(mfp_context_create(&def, &phased.ctx), MFP_OK);
    crowd_populate(&phased, 3);
    for (int frame = 0; frame < 120; ++frame) {
        mfp_frame_input in[3] = {walker(0, frame), walker(1, frame), walker(2, frame)};
        mfp_frame_output a[3] = {test_output(), test_output(), test_output()};
        mfp_frame_output b[3] = {test_output(), test_output(), test_output()};
        assert_int_equal(mfp_step(phased.chars[0], &in[0], &a[0]), MFP_ERR_NULL);
        assert_int_equal(mfp_step_many(phased.ctx, phased.chars, in, a, 3), MFP_ERR_NULL);
        assert_int_equal(step_in_two_phases(&phased, in, a, 3), MFP_OK);
        assert_int_equal(mfp_step_many(called.ctx, called.chars, in, b, 3), MFP_OK);
        assert_memory_equal(a, b, sizeof a);
    }
    assert_same_characters(&phased, &called, 3);
    mfp_context_destroy(phased.ctx);
    mfp_context_destroy(called.ctx);
}

static void two_phases_allocate_nothing(void **state) {
    (void)state;
    static crowd c;
    counting_allocator counts;
    const mfp_allocator a = counting_allocator_make(&counts);
    crowd_open(&c, 64, &a);
    static mfp_frame_input inputs[MAX_CROWD];
    static mfp_frame_output outputs[MAX_CROWD];
    const long allocs = counts.allocs, frees = counts.frees;
    for (int frame = 0; frame < 100; ++frame) {
        for (int i = 0; i < c.count; ++i) inputs[i] = walker(i, frame), outputs[i] = test_output();
        assert_int_equal(step_in_two_phases(&c, inputs, outputs, c.count), MFP_OK);
        if (frame % 10 == 3) {  /* a cancelled step allocates nothing either */
            int32_t n = 0;
            assert_int_equal(mfp_step_begin(c.ctx, c.chars, inputs, c.count, g_rays, MAX_RAYS, &n), MFP_OK);
            mfp_step_cancel(c.ctx);
        }
    }
    assert_int_equal(counts.allocs, allocs);
    assert_int_equal(counts.frees, frees);
    mfp_context_destroy(c.ctx);
    assert_allocator_clean(&counts);
}

/* Two-phase stepping came with 1.1 and stays in 2.x: the library loaded says so, as the header
   does. */
static void the_library_has_two_phase_stepping(void **state) {
    (void)state;
    assert_true(MFP_VERSION_MAJOR >= 2 || (MFP_VERSION_MAJOR == 1 && MFP_VERSION_MINOR >= 1));
    assert_int_equal(mfp_version(), (uint32_t)(MFP_VERSION_MAJOR << 16 | MFP_VERSION_MINOR << 8 | MFP_VERSION_PATCH));
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(two_phases_equal_the_callback_bit_for_bit),
        cmocka_unit_test(an_open_step_refuses_what_would_touch_it),
        cmocka_unit_test(cancel_and_refused_ends_leave_everything_as_it_was),
        cmocka_unit_test(a_small_ray_buffer_changes_nothing),
        cmocka_unit_test(begin_and_end_check_their_arguments),
        cmocka_unit_test(a_context_without_a_callback_steps_in_two_phases_only),
        cmocka_unit_test(two_phases_allocate_nothing),
        cmocka_unit_test(the_library_has_two_phase_stepping),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

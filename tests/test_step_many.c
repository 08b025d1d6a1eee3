/* mfp_step_many: one raycast call for a whole crowd, bit-identical to
   stepping each character alone; the context's scratch; no allocation per
   step. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "counting_allocator.h"
#include "mfp.h"
#include "test_crowd.h"
#include "test_scene.h"

static void step_many_equals_step_one_by_one(void **state) {
    (void)state;
    const int sizes[3] = {1, 2, MAX_CROWD};
    static crowd batched, alone;
    static mfp_frame_input inputs[MAX_CROWD];
    static mfp_frame_output a[MAX_CROWD], b[MAX_CROWD];
    for (int s = 0; s < 3; ++s) {
        const int n = sizes[s];
        crowd_open(&batched, n, NULL);
        crowd_open(&alone, n, NULL);
        int planted = 0, solved = 0;
        for (int frame = 0; frame < 240; ++frame) {
            for (int i = 0; i < n; ++i) {
                inputs[i] = walker(i, frame);
                a[i] = test_output();
                b[i] = test_output();
            }
            const int calls = batched.world.calls;
            assert_int_equal(mfp_step_many(batched.ctx, batched.chars, inputs, a, n), MFP_OK);
            assert_int_equal(batched.world.calls, calls + 1); /* one call for the crowd */
            int total = 0;
            for (int i = 0; i < n; ++i) {
                assert_int_equal(mfp_step(alone.chars[i], &inputs[i], &b[i]), MFP_OK);
                total += alone.world.last_count;
                assert_memory_equal(&a[i], &b[i], sizeof a[i]);
                for (int l = 0; l < 4; ++l) {
                    planted += (a[i].limbs[l].flags & MFP_FLAG_PLANTED) != 0;
                    solved += (a[i].limbs[l].flags & MFP_FLAG_REACHED) != 0;
                }
            }
            assert_int_equal(batched.world.last_count, total);
            if (n == 2 && total > 0) /* the batch index is on every ray */
                assert_int_equal(batched.world.last_rays[batched.world.last_count - 1].character, 1);
        }
        assert_true(planted > 0 && solved > 0); /* the scenario exercises it all */
        for (int i = 0; i < n; ++i) {
            mfp_debug_ray ra[24], rb[24];
            int32_t ca, cb;
            assert_int_equal(mfp_get_debug_rays(batched.chars[i], ra, 24, &ca), MFP_OK);
            assert_int_equal(mfp_get_debug_rays(alone.chars[i], rb, 24, &cb), MFP_OK);
            assert_int_equal(ca, cb);
            assert_memory_equal(ra, rb, sizeof ra[0] * (size_t)ca);
        }
        mfp_context_destroy(batched.ctx);
        mfp_context_destroy(alone.ctx);
    }
}

static void a_failed_batch_changes_no_character(void **state) {
    (void)state;
    static crowd batched, alone;
    enum { N = 5 };
    crowd_open(&batched, N, NULL);
    crowd_open(&alone, N, NULL);
    mfp_frame_input inputs[N];
    mfp_frame_output a[N], b[N];
    for (int frame = 0; frame < 120; ++frame) {
        for (int i = 0; i < N; ++i) inputs[i] = walker(i, frame), a[i] = test_output(), b[i] = test_output();
        if (frame % 10 == 5) {
            /* The callback fails, or one input is bad: nothing moves. */
            mfp_frame_output before[N];
            for (int i = 0; i < N; ++i) memset(&a[i].limbs, 0xA5, sizeof a[i].limbs);
            memcpy(before, a, sizeof a);
            batched.world.fail = 1;
            assert_int_equal(mfp_step_many(batched.ctx, batched.chars, inputs, a, N), MFP_ERR_CALLBACK);
            batched.world.fail = 0;
            mfp_frame_input bad[N];
            memcpy(bad, inputs, sizeof bad);
            bad[3].dt = 0;
            assert_int_equal(mfp_step_many(batched.ctx, batched.chars, bad, a, N), MFP_ERR_RANGE);
            assert_memory_equal(a, before, sizeof a);
            for (int i = 0; i < N; ++i) a[i] = test_output();
        }
        assert_int_equal(mfp_step_many(batched.ctx, batched.chars, inputs, a, N), MFP_OK);
        for (int i = 0; i < N; ++i) {
            assert_int_equal(mfp_step(alone.chars[i], &inputs[i], &b[i]), MFP_OK);
            assert_memory_equal(&a[i], &b[i], sizeof a[i]);
        }
    }
    mfp_context_destroy(batched.ctx);
    mfp_context_destroy(alone.ctx);
}

static void step_many_checks_its_arguments(void **state) {
    (void)state;
    static crowd c, other;
    crowd_open(&c, 3, NULL);
    crowd_open(&other, 1, NULL);
    mfp_frame_input in[3] = {walker(0, 0), walker(1, 0), walker(2, 0)};
    mfp_frame_output out[3] = {test_output(), test_output(), test_output()};
    assert_int_equal(mfp_step_many(NULL, c.chars, in, out, 3), MFP_ERR_NULL);
    assert_int_equal(mfp_step_many(c.ctx, NULL, in, out, 3), MFP_ERR_NULL);
    assert_int_equal(mfp_step_many(c.ctx, c.chars, NULL, out, 3), MFP_ERR_NULL);
    assert_int_equal(mfp_step_many(c.ctx, c.chars, in, NULL, 3), MFP_ERR_NULL);
    assert_int_equal(mfp_step_many(c.ctx, c.chars, in, out, -1), MFP_ERR_RANGE);
    assert_int_equal(mfp_step_many(c.ctx, NULL, NULL, NULL, 0), MFP_OK);
    mfp_character *with_null[3] = {c.chars[0], NULL, c.chars[2]};
    assert_int_equal(mfp_step_many(c.ctx, with_null, in, out, 3), MFP_ERR_NULL);
    mfp_character *foreign[3] = {c.chars[0], other.chars[0], c.chars[2]};
    assert_int_equal(mfp_step_many(c.ctx, foreign, in, out, 3), MFP_ERR_INVALID_ARG);
    mfp_character *twice[3] = {c.chars[0], c.chars[1], c.chars[0]};
    assert_int_equal(mfp_step_many(c.ctx, twice, in, out, 3), MFP_ERR_INVALID_ARG);
    out[2].struct_size = 1;
    assert_int_equal(mfp_step_many(c.ctx, c.chars, in, out, 3), MFP_ERR_STRUCT_SIZE);
    out[2] = test_output();
    assert_int_equal(c.world.calls, 0);
    /* After all that, a proper batch works (the duplicate marks were undone). */
    assert_int_equal(mfp_step_many(c.ctx, c.chars, in, out, 3), MFP_OK);
    assert_int_equal(mfp_context_reserve(NULL, 4), MFP_ERR_NULL);
    assert_int_equal(mfp_context_reserve(c.ctx, -1), MFP_ERR_RANGE);
    mfp_context_destroy(c.ctx);
    mfp_context_destroy(other.ctx);
}

static void stepping_a_crowd_never_allocates(void **state) {
    (void)state;
    static crowd c;
    counting_allocator counts;
    mfp_allocator a = counting_allocator_make(&counts);
    crowd_world(&c.world);
    c.ctx = test_context_with(&c.world, &a);
    assert_int_equal(mfp_context_reserve(c.ctx, 64), MFP_OK);
    const long after_reserve = counts.allocs;
    assert_true(after_reserve > 1);
    const int32_t all[4] = {0, 1, 2, 3};
    c.count = 64;
    for (int i = 0; i < c.count; ++i) c.chars[i] = test_character(c.ctx, all, 4, crowd_tuning);
    /* Within the reserve, characters cost one allocation each, no scratch. */
    assert_int_equal(counts.allocs, after_reserve + 64);
    const long allocs = counts.allocs, frees = counts.frees;
    static mfp_frame_input inputs[MAX_CROWD];
    static mfp_frame_output outputs[MAX_CROWD];
    for (int frame = 0; frame < 100; ++frame) {
        for (int i = 0; i < c.count; ++i) inputs[i] = walker(i, frame), outputs[i] = test_output();
        assert_int_equal(mfp_step_many(c.ctx, c.chars, inputs, outputs, c.count), MFP_OK);
        assert_int_equal(mfp_step(c.chars[frame % c.count], &inputs[0], &outputs[0]), MFP_OK);
    }
    assert_int_equal(counts.allocs, allocs);
    assert_int_equal(counts.frees, frees);
    /* Growing past the reserve grows the scratch, through the allocator. */
    c.chars[64] = test_character(c.ctx, all, 2, NULL);
    assert_true(counts.allocs > allocs + 1);
    mfp_context_destroy(c.ctx);
    assert_int_equal(counts.allocs, counts.frees);
    assert_int_equal(counts.live_bytes, 0);
    assert_allocator_clean(&counts);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(step_many_equals_step_one_by_one),
        cmocka_unit_test(a_failed_batch_changes_no_character),
        cmocka_unit_test(step_many_checks_its_arguments),
        cmocka_unit_test(stepping_a_crowd_never_allocates),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

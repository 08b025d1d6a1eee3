/* Foot planting over many frames (docs/DESIGN.md, "Planting"; the rules are in mfp.h under
   "Planting"). The ground is analytic (double precision), so every
   expectation comes from the scene's geometry and the documented rules. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "counting_allocator.h"
#include "mfp.h"
#include "test_scene.h"

static const int32_t LEFT[1] = {MFP_LIMB_LEFT_FOOT};
#define MM 0.001

static mfp_quat yaw_q(double degrees) { return quat_axis_angle(0, 1, 0, degrees); }

/* The in-plane (xz) distance of the input's FK ankle from a point, as the
   library sees the input: from the fixed-point values. */
static double xz_distance(mfp_vec3 p, double x, double z) { return hypot(dbl(p.x) - x, dbl(p.z) - z); }

static void open_flat(scene *s, limb_tuner tune) {
    scene_open(s, LEFT, 1, tune);
    test_world_add_plane(&s->world, 0, 0, 0, 0, 1, 0, 0);
}

/* ---------------------------------------------------------- distance release */

static void sliding_foot_stays_planted_until_the_release_distance(void **state) {
    (void)state;
    scene s;
    open_flat(&s, NULL);
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 0), yaw_q(0));
    mfp_frame_output out = step(&s, &in);
    assert_true(out.limbs[0].flags & MFP_FLAG_PLANTED); /* touch-down on the first contact */
    out = settle(&s, &in);
    assert_int_equal(out.limbs[0].ik_weight, MFP_FIXED_ONE);
    assert_int_equal(out.limbs[0].plant_weight, MFP_FIXED_ONE);

    /* The animation slides the grounded foot 1 cm per frame along +z. */
    int n = 1;
    for (;; ++n) {
        in.limbs[0].foot_position.z = fx(0.01 * n);
        out = step(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        /* Past the release distance as the definition holds it (0.30 m in
           Q16.16 is 0.300003). */
        if (xz_distance(in.limbs[0].foot_position, 0, 0) > dbl(fx(0.30))) {
            /* Released on the very frame it crossed, and fading from it on. */
            assert_false(l->flags & MFP_FLAG_PLANTED);
            assert_near(dbl(l->plant_weight), 1 - dbl(in.dt) / 0.2, ULP);
            break;
        }
        if (!(l->flags & MFP_FLAG_PLANTED)) fail_msg("released at frame %d, %.6f m from the plant", n,
                                                     xz_distance(in.limbs[0].foot_position, 0, 0));
        assert_true(xz_distance(l->ik_position, 0, 0) <= 1 * MM);
        assert_int_equal(l->ik_position.y, fx(0.1));
        assert_true(n < 100);
    }
    assert_int_equal(n, 31);

    /* Then it blends back to the unplanted placement over transition_time,
       and does not plant again while it stays on the ground. */
    const double step_w = dbl(in.dt) / 0.2;
    for (int k = 1; k <= 20; ++k) {
        in.limbs[0].foot_position.z = fx(0.01 * (n + k));
        out = step(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        assert_false(l->flags & MFP_FLAG_PLANTED);
        assert_true(l->flags & MFP_FLAG_GROUNDED);
        double b = 1 - (k + 1) * step_w;
        if (b < 0) b = 0;
        assert_near(dbl(l->plant_weight), b, (k + 2) * ULP);
        /* target = unplanted + (plant - unplanted) * b, plant at z = 0 */
        double fk_z = dbl(in.limbs[0].foot_position.z);
        assert_near(dbl(l->ik_position.z), fk_z * (1 - dbl(l->plant_weight)), 3 * ULP);
    }
    assert_int_equal(out.limbs[0].plant_weight, 0);
    assert_int_equal(out.limbs[0].ik_position.z, in.limbs[0].foot_position.z);

    /* Lift-off (the ankle 0.4 m up: its 0.6 m ray cannot reach), then a
       landing elsewhere plants again at once. */
    in.limbs[0].foot_position.y = fx(0.5);
    for (int k = 0; k < 3; ++k) {
        out = step(&s, &in);
        assert_false(out.limbs[0].flags & (MFP_FLAG_PLANTED | MFP_FLAG_GROUNDED));
    }
    in.limbs[0].foot_position = v3(0.2, 0.09, 1.2);
    out = step(&s, &in);
    assert_true(out.limbs[0].flags & MFP_FLAG_PLANTED);
    scene_close(&s);
}

/* ------------------------------------------------------------- angle release */

static void turning_foot_keeps_the_plant_yaw_until_the_release_angle(void **state) {
    (void)state;
    scene s;
    open_flat(&s, NULL);
    mfp_frame_input in = test_frame(DT, v3(0.1, 0.09, 0.4), yaw_q(0));
    settle(&s, &in);
    /* The animation turns the planted foot 7 degrees per frame. */
    int n = 1;
    for (;; ++n) {
        in.limbs[0].foot_rotation = yaw_q(7.0 * n);
        mfp_frame_output out = step(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        if (7.0 * n > 60) {
            assert_false(l->flags & MFP_FLAG_PLANTED);
            break;
        }
        assert_true(l->flags & MFP_FLAG_PLANTED);
        assert_near(yaw_deg(l->ik_rotation), 0.0, 0.05);                 /* the plant's yaw */
        assert_near(elevation_deg(l->ik_rotation, Z_AXIS, Y_AXIS), 0, 0.05); /* still flat */
        assert_vec_near(l->ik_position, 0.1, 0.1, 0.4, 1 * MM);
    }
    assert_int_equal(n, 9);
    /* Blended back, the foot follows the animation's yaw again, and stays
       unplanted while it stays on the ground. */
    mfp_frame_output out;
    for (int k = 0; k < 30; ++k) {
        out = step(&s, &in);
        assert_false(out.limbs[0].flags & MFP_FLAG_PLANTED);
        assert_true(out.limbs[0].flags & MFP_FLAG_GROUNDED);
    }
    assert_near(yaw_deg(out.limbs[0].ik_rotation), 63.0, 0.05);
    /* Lifted and set down again, it plants with its new yaw. */
    in.limbs[0].foot_position.y = fx(0.5);
    out = step(&s, &in);
    assert_false(out.limbs[0].flags & MFP_FLAG_GROUNDED);
    in.limbs[0].foot_position.y = fx(0.09);
    out = step(&s, &in);
    assert_true(out.limbs[0].flags & MFP_FLAG_PLANTED);
    in.limbs[0].foot_rotation = yaw_q(100); /* 37 degrees more: within the angle */
    out = settle(&s, &in);
    assert_true(out.limbs[0].flags & MFP_FLAG_PLANTED);
    assert_near(yaw_deg(out.limbs[0].ik_rotation), 63.0, 0.05);
    scene_close(&s);
}

/* --------------------------------------------------------- ground under plant */

static void rising_ground_carries_a_planted_foot_up_without_sliding(void **state) {
    (void)state;
    scene s;
    open_flat(&s, NULL);
    mfp_frame_input in = test_frame(DT, v3(-0.2, 0.09, 0.3), yaw_q(20));
    settle(&s, &in);
    for (int n = 1; n <= 50; ++n) {
        s.world.planes[0].point[1] = 0.001 * n;          /* the ground rises 1 mm a frame */
        in.limbs[0].foot_position.z = fx(0.3 + 0.004 * n); /* while the animation slides */
        mfp_frame_output out = step(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        assert_true(l->flags & MFP_FLAG_PLANTED);
        assert_true(l->flags & MFP_FLAG_GROUNDED);
        /* The rays from the plant find the new height; nothing moves sideways. */
        assert_near(dbl(l->ik_position.y), 0.001 * n + 0.1, 2 * ULP);
        assert_near(dbl(l->ik_position.x), -0.2, 1 * ULP);
        assert_near(dbl(l->ik_position.z), 0.3, 1 * ULP);
        int from_plant = 0;
        for (int i = 0; i < s.world.last_count; ++i) from_plant += s.world.last_rays[i].from_plant;
        assert_int_equal(s.world.last_count, 6);
        assert_int_equal(from_plant, 3);
    }
    scene_close(&s);
}

/* ------------------------------------------------------------- blend weight */

static void plant_blend_weight_ramps_blend_the_output(void **state) {
    (void)state;
    scene s;
    open_flat(&s, NULL);
    /* 0.125 s steps: transition_time (0.2 s) takes two. */
    mfp_frame_input in = test_frame(0.125, v3(0, 0.09, 0), yaw_q(0));
    settle(&s, &in);
    mfp_fixed w = -1;
    assert_int_equal(mfp_get_plant_blend_weight(s.ch, 0, &w), MFP_OK);
    assert_int_equal(w, MFP_FIXED_ONE);

    assert_int_equal(mfp_disable_plant(s.ch, 0, fx(2)), MFP_OK);
    const double down[5] = {0.75, 0.5, 0.25, 0, 0};
    for (int n = 0; n < 5; ++n) {
        in.limbs[0].foot_position.z = fx(0.02 * (n + 1)); /* sliding, within the release distance */
        mfp_frame_output out = step(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        assert_true(l->flags & MFP_FLAG_PLANTED); /* the plant itself goes on */
        assert_int_equal(l->plant_weight, fx(down[n]));
        assert_int_equal(mfp_get_plant_blend_weight(s.ch, 0, &w), MFP_OK);
        assert_int_equal(w, fx(down[n]));
        double fk_z = dbl(in.limbs[0].foot_position.z);
        assert_near(dbl(l->ik_position.z), fk_z * (1 - down[n]), 2 * ULP);
    }
    assert_int_equal(mfp_enable_plant(s.ch, 0, fx(4)), MFP_OK);
    const double up[3] = {0.5, 1, 1};
    for (int n = 0; n < 3; ++n) {
        mfp_frame_output out = step(&s, &in);
        assert_int_equal(out.limbs[0].plant_weight, fx(up[n]));
    }
    assert_int_equal(mfp_set_plant_blend_weight(s.ch, 0, fx(0.3)), MFP_OK);
    assert_int_equal(mfp_get_plant_blend_weight(s.ch, 0, &w), MFP_OK);
    assert_int_equal(w, fx(0.3));
    mfp_frame_output out = step(&s, &in);
    assert_int_equal(out.limbs[0].plant_weight, fx(0.3));
    scene_close(&s);
}

/* --------------------------------------------------- switches and re-tuning */

static void tune_no_plant(mfp_limb_def *d) { d->plant_foot = 0; }

static void plant_foot_off_never_plants(void **state) {
    (void)state;
    scene s;
    open_flat(&s, tune_no_plant);
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 0), yaw_q(0));
    for (int n = 0; n < 40; ++n) {
        in.limbs[0].foot_position.z = fx(0.005 * n);
        mfp_frame_output out = step(&s, &in);
        assert_false(out.limbs[0].flags & MFP_FLAG_PLANTED);
        assert_int_equal(out.limbs[0].plant_weight, 0);
        assert_int_equal(s.world.last_count, 3);
        if (n > 20) assert_int_equal(out.limbs[0].ik_position.z, in.limbs[0].foot_position.z);
    }
    scene_close(&s);
}

static void turning_plant_foot_off_releases(void **state) {
    (void)state;
    scene s;
    open_flat(&s, NULL);
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 0), yaw_q(0));
    settle(&s, &in);
    mfp_limb_def def;
    mfp_limb_def_default(&def, 0);
    assert_int_equal(mfp_get_limb_def(s.ch, 0, &def), MFP_OK);
    def.plant_foot = 0;
    assert_int_equal(mfp_set_limb_def(s.ch, &def), MFP_OK);
    mfp_frame_output out = step(&s, &in);
    assert_false(out.limbs[0].flags & MFP_FLAG_PLANTED);
    scene_close(&s);
}

static void deactivating_a_planted_limb_lifts_it(void **state) {
    (void)state;
    scene s;
    open_flat(&s, NULL);
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 0), yaw_q(0));
    settle(&s, &in);
    assert_int_equal(mfp_set_limb_active(s.ch, 0, 0), MFP_OK);
    mfp_frame_output out = step(&s, &in);
    assert_false(out.limbs[0].flags & MFP_FLAG_PLANTED);
    /* Reactivated on the ground, it touches down again. */
    assert_int_equal(mfp_set_limb_active(s.ch, 0, 1), MFP_OK);
    out = step(&s, &in);
    assert_true(out.limbs[0].flags & MFP_FLAG_PLANTED);
    scene_close(&s);
}

static void tune_up_x(mfp_limb_def *d) { d->up = v3(1, 0, 0); }

static void changing_up_mid_climb_keeps_the_plant(void **state) {
    (void)state;
    scene s;
    scene_open(&s, LEFT, 1, tune_up_x);
    test_world_add_plane(&s.world, 0, 0, 0, 1, 0, 0, 0); /* the wall x = 0 */
    mfp_frame_input in = test_frame(DT, v3(0.09, 1.0, 0.5), yaw_q(0));
    mfp_frame_output out = settle(&s, &in);
    assert_true(out.limbs[0].flags & MFP_FLAG_PLANTED);
    assert_vec_near(out.limbs[0].ik_position, 0.1, 1.0, 0.5, 2 * ULP);

    /* The climb tilts the limb's up by 10 degrees and lengthens its rays. */
    mfp_limb_def def;
    mfp_limb_def_default(&def, 0);
    assert_int_equal(mfp_get_limb_def(s.ch, 0, &def), MFP_OK);
    def.up = v3(cos(10 * PI / 180), sin(10 * PI / 180), 0);
    def.extra_ray_distance = fx(0.1);
    assert_int_equal(mfp_set_limb_def(s.ch, &def), MFP_OK);
    for (int n = 0; n < 10; ++n) {
        out = step(&s, &in);
        assert_true(out.limbs[0].flags & MFP_FLAG_PLANTED);
        assert_int_equal(out.limbs[0].ik_weight, MFP_FIXED_ONE);
        /* Still on the wall at the plant: 0.1 along the new up from the
           contact below the plant, within 2 cm of where it was. */
        assert_true(xz_distance(out.limbs[0].ik_position, 0.1, 0.5) < 0.02);
        assert_near(dbl(out.limbs[0].ik_position.y), 1.0, 0.02);
    }
    scene_close(&s);
}

/* ------------------------------------------------------------ no allocation */

static void stepping_never_allocates(void **state) {
    (void)state;
    test_world w;
    test_world_init(&w);
    test_world_add_plane(&w, 0, 0, 0, 0, 1, 0, 0);
    counting_allocator counts;
    mfp_allocator a = counting_allocator_make(&counts);
    mfp_context *ctx = test_context_with(&w, &a);
    assert_non_null(ctx);
    const int32_t all[4] = {0, 1, 2, 3};
    mfp_character *ch = test_character(ctx, all, 4, NULL);
    assert_non_null(ch);
    const long allocs = counts.allocs, frees = counts.frees;
    assert_true(allocs >= 2); /* the counter does see the context and character */

    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 0), yaw_q(0));
    mfp_frame_output out = test_output();
    mfp_debug_ray rays[24];
    int32_t count;
    for (int n = 0; n < 300; ++n) {
        in.limbs[n % 4].foot_position.z = fx(0.01 * (n % 50)); /* plants, releases, re-plants */
        in.limbs[(n + 1) % 4].foot_position.y = fx(n % 30 < 5 ? 0.6 : 0.09);
        assert_int_equal(mfp_step(ch, &in, &out), MFP_OK);
        assert_int_equal(mfp_get_debug_rays(ch, rays, 24, &count), MFP_OK);
    }
    assert_int_equal(counts.allocs, allocs);
    assert_int_equal(counts.frees, frees);
    mfp_context_destroy(ctx);
    assert_int_equal(counts.allocs, counts.frees);
    assert_int_equal(counts.live_bytes, 0);
    assert_allocator_clean(&counts);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sliding_foot_stays_planted_until_the_release_distance),
        cmocka_unit_test(turning_foot_keeps_the_plant_yaw_until_the_release_angle),
        cmocka_unit_test(rising_ground_carries_a_planted_foot_up_without_sliding),
        cmocka_unit_test(plant_blend_weight_ramps_blend_the_output),
        cmocka_unit_test(plant_foot_off_never_plants),
        cmocka_unit_test(turning_plant_foot_off_releases),
        cmocka_unit_test(deactivating_a_planted_limb_lifts_it),
        cmocka_unit_test(changing_up_mid_climb_keeps_the_plant),
        cmocka_unit_test(stepping_never_allocates),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

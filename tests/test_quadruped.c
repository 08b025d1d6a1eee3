/* Quadrupeds and climbing: four limbs (two feet, two hands) on one
   character, placed by the same mechanism (Mec Foot Placer 1.4). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "mfp.h"
#include "test_scene.h"

static const int32_t ALL[4] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_LEFT_HAND, MFP_LIMB_RIGHT_HAND};
/* Paws: feet behind, hands in front. */
static const double PAW_X[4] = {-0.15, 0.15, -0.15, 0.15}, PAW_Z[4] = {-0.4, -0.4, 0.5, 0.5};

static void all_four_limbs_are_placed_on_a_slope(void **state) {
    (void)state;
    const double slopes[] = {15, -25};
    for (int i = 0; i < 2; ++i) {
        scene s;
        scene_open(&s, ALL, 4, NULL);
        double t = tan(slopes[i] * PI / 180);
        test_world_add_plane(&s.world, 0, 0, 0, 0, 1, -t, 0); /* y = z tan(slope) */
        mfp_frame_input in = test_frame(DT, v3(0, 0, 0), quat_axis_angle(0, 1, 0, 0));
        for (int l = 0; l < 4; ++l)
            test_frame_set_limb(&in, l, v3(PAW_X[l], PAW_Z[l] * t + 0.09, PAW_Z[l]), quat_axis_angle(0, 1, 0, 0));
        mfp_frame_output out = settle(&s, &in);
        assert_int_equal(s.world.calls, 30); /* one call a step for all four */
        for (int l = 0; l < 4; ++l) {
            const mfp_limb_output *o = &out.limbs[l];
            assert_true(o->flags & MFP_FLAG_GROUNDED);
            assert_int_equal(o->ik_weight, MFP_FIXED_ONE);
            assert_vec_near(o->ik_position, PAW_X[l], PAW_Z[l] * t + 0.1, PAW_Z[l], 4 * ULP);
            assert_near(elevation_deg(o->ik_rotation, Z_AXIS, Y_AXIS), slopes[i], ANGLE_TOL);
            assert_near(elevation_deg(o->ik_rotation, X_AXIS, Y_AXIS), 0, ANGLE_TOL);
        }
        scene_close(&s);
    }
}

static void tune_climb(mfp_limb_def *d) {
    d->up = v3(-1, 0, 0); /* the wall x = 1 faces -x; the climber hangs on it */
    d->forward = v3(0, 1, 0);
}

static void climbing_limbs_plant_on_the_wall(void **state) {
    (void)state;
    scene s;
    scene_open(&s, ALL, 4, tune_climb);
    test_world_add_plane(&s.world, 1, 0, 0, -1, 0, 0, 0);
    /* Hands above, feet below, forward up the wall: the FK rotation takes
       the reference forward (0,1,0) to itself. */
    mfp_frame_input in = test_frame(DT, v3(0, 1, 0), quat_axis_angle(0, 1, 0, 0));
    in.root_position = v3(0.6, 1.2, 0);
    const double ys[4] = {0.8, 0.8, 1.6, 1.6}, zs[4] = {-0.15, 0.15, -0.2, 0.2};
    for (int l = 0; l < 4; ++l) test_frame_set_limb(&in, l, v3(0.91, ys[l], zs[l]), quat_axis_angle(0, 1, 0, 0));
    mfp_frame_output out = settle(&s, &in);
    for (int l = 0; l < 4; ++l) {
        assert_true(out.limbs[l].flags & MFP_FLAG_PLANTED);
        assert_vec_near(out.limbs[l].ik_position, 0.9, ys[l], zs[l], 2 * ULP);
        /* Flat on the wall: the foot's forward stays in the wall plane. */
        assert_near(elevation_deg(out.limbs[l].ik_rotation, Y_AXIS, X_AXIS), 0, ANGLE_TOL);
    }
    for (int i = 0; i < 3; ++i) assert_int_equal(s.world.last_rays[i].direction.x, MFP_FIXED_ONE);

    /* The climbing animation slides every limb 5 mm a frame up the wall:
       planted, they stay where they gripped. */
    for (int n = 1; n <= 40; ++n) {
        for (int l = 0; l < 4; ++l) in.limbs[l].foot_position.y = fx(ys[l] + 0.005 * n);
        out = step(&s, &in);
        for (int l = 0; l < 4; ++l) {
            assert_true(out.limbs[l].flags & MFP_FLAG_PLANTED);
            assert_vec_near(out.limbs[l].ik_position, 0.9, ys[l], zs[l], 0.001);
        }
    }
    scene_close(&s);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(all_four_limbs_are_placed_on_a_slope),
        cmocka_unit_test(climbing_limbs_plant_on_the_wall),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

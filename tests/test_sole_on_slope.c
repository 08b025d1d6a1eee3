/* sole_on_slope (docs/DESIGN.md, "Soles on slopes"), held to the ground it stands on: the sole's
   corners are computed from the output alone (tests/support/sole_geometry.h) and measured
   against the analytic plane of the scene, never against the library's own rule. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <cmocka.h>

#include "mfp.h"
#include "sole_geometry.h"
#include "test_scene.h"

static const int32_t LEFT[1] = {MFP_LIMB_LEFT_FOOT};
static const sole_size DEFAULT_SOLE = {0.1, 0.22, 0.05};
#define MM 0.001

/* What each test's limb is tuned to. */
static int g_sole_on_slope;
static double g_radius;
static void tune(mfp_limb_def *d) {
    d->sole_on_slope = g_sole_on_slope;
    d->foot_radius = fx(g_radius);
    d->extra_ray_distance = fx(0.6); /* the toe ray reaches ground that falls away past the limit */
}

/* The plane y = a x + b z: its unit normal, facing up. */
static void plane_normal(double a, double b, double n[3]) {
    double len = sqrt(a * a + 1 + b * b);
    n[0] = -a / len, n[1] = 1 / len, n[2] = -b / len;
}

/* A left foot settled on y = a x + b z (a, b the tangents of the roll and pitch slopes) with
   its FK ankle foot_height over the ground at (0.2, 1.0), yawed by `yaw` degrees. */
static mfp_limb_output settled_on(double a, double b, double yaw, int sole_on_slope, double radius) {
    g_sole_on_slope = sole_on_slope;
    g_radius = radius;
    scene s;
    scene_open(&s, LEFT, 1, tune);
    double n[3];
    plane_normal(a, b, n);
    test_world_add_plane(&s.world, 0, 0, 0, n[0], n[1], n[2], 0);
    const double x0 = 0.2, z0 = 1.0;
    mfp_frame_input in = test_frame(DT, v3(x0, a * x0 + b * z0 + 0.1, z0), quat_axis_angle(0, 1, 0, yaw));
    mfp_frame_output out = settle(&s, &in);
    scene_close(&s);
    assert_int_equal(out.limbs[0].ik_weight, MFP_FIXED_ONE);
    return out.limbs[0];
}

static void sole_heights(const mfp_limb_output *o, double a, double b, double *lowest, double *highest) {
    static const double origin[3] = {0, 0, 0};
    double n[3];
    plane_normal(a, b, n);
    sole_heights_over_plane(o, DEFAULT_SOLE, origin, n, lowest, highest);
}

/* Mec's rule (the default) sinks the heel by foot_height * (1 - cos slope): 6.0 mm at 20 degrees,
   13.4 mm at 30. That is the defect sole_on_slope mends, and the measure must see it. */
static void by_default_the_heel_sinks_by_the_cosine_defect(void **state) {
    (void)state;
    const double slopes[2] = {20, 30};
    for (int k = 0; k < 2; ++k) {
        double t = tan(slopes[k] * PI / 180), lowest, highest;
        mfp_limb_output o = settled_on(0, t, 0, 0, 0);
        sole_heights(&o, 0, t, &lowest, &highest);
        double sink = 0.1 * (1 - cos(slopes[k] * PI / 180));
        assert_near(lowest, -sink, 0.05 * MM);
        assert_near(highest, -sink, 0.05 * MM); /* the tilted sole is parallel to the slope */
    }
}

/* Within the rotation limit (45 degrees) no corner is more than 1 mm under or over the plane,
   pitched, rolled, both at once, and with the foot yawed on the slope. */
static void on_planes_within_the_limit_every_corner_rests_within_1_mm(void **state) {
    (void)state;
    const double slopes[7] = {0, 5, 10, 20, 30, 40, 44};
    const double yaws[3] = {0, 30, -75};
    for (int k = 0; k < 7; ++k) {
        const double t = tan(slopes[k] * PI / 180);
        /* pitch, roll, pitch downhill, and a diagonal plane of the same steepness */
        const double planes[4][2] = {{0, t}, {t, 0}, {0, -t}, {t / sqrt(2), t / sqrt(2)}};
        for (int p = 0; p < 4; ++p)
            for (int y = 0; y < 3; ++y) {
                double lowest, highest;
                mfp_limb_output o = settled_on(planes[p][0], planes[p][1], yaws[y], 1, 0);
                sole_heights(&o, planes[p][0], planes[p][1], &lowest, &highest);
                if (lowest < -MM || highest > MM)
                    fail_msg("slope %g deg, plane %d, yaw %g: sole corners %.4f..%.4f mm off the plane", slopes[k], p,
                             yaws[y], lowest / MM, highest / MM);
            }
    }
}

/* Past the limit the foot tilts only 45 degrees, so the sole cannot lie flat: its lowest corner
   touches (within 1 mm) and the rest stand clear of the ground. */
static void past_the_limit_the_lowest_corner_touches(void **state) {
    (void)state;
    const double slopes[3] = {50, 55, 60};
    for (int k = 0; k < 3; ++k) {
        const double t = tan(slopes[k] * PI / 180);
        const double planes[2][2] = {{0, t}, {0, -t}};
        for (int p = 0; p < 2; ++p) {
            double lowest, highest;
            mfp_limb_output o = settled_on(planes[p][0], planes[p][1], 0, 1, 0);
            sole_heights(&o, planes[p][0], planes[p][1], &lowest, &highest);
            assert_near(lowest, 0, MM);
            assert_true(highest > 10 * MM); /* tilted against the slope, the far end is well clear */
        }
    }
}

/* A sphere (foot_radius) comes to rest on a flat floor with its lowest point on it: the ankle
   stands exactly foot_height above the floor, as with a ray. On a slope the sphere and the sole
   together still rest the sole within 1 mm. */
static void a_sphere_rests_the_sole_like_a_ray(void **state) {
    (void)state;
    mfp_limb_output flat = settled_on(0, 0, 0, 0, 0.03);
    assert_near(dbl(flat.ik_position.y), 0.1, 2 * ULP);
    assert_near(dbl(flat.contact_point.y), 0, 2 * ULP); /* the contact is on the surface */
    const double t = tan(20 * PI / 180);
    double lowest, highest;
    mfp_limb_output o = settled_on(0, t, 0, 1, 0.03);
    sole_heights(&o, 0, t, &lowest, &highest);
    assert_true(lowest >= -MM && highest <= MM);
}

/* A foot at z = 1 on a floor at height `here`, its toe over the next step at height `next` (from
   z = 1.1), placed with sole_on_slope off and on. */
static void placed_at_a_lip(double here, double next, mfp_limb_output placed[2]) {
    for (int sole = 0; sole < 2; ++sole) {
        g_sole_on_slope = sole;
        g_radius = 0;
        scene s;
        scene_open(&s, LEFT, 1, tune);
        test_world_add_plane(&s.world, 0, here, 0, 0, 1, 0, 0);
        test_world_limit_last(&s.world, -10, 1.1);
        test_world_add_plane(&s.world, 0, next, 0, 0, 1, 0, 0);
        test_world_limit_last(&s.world, 1.1, 10);
        mfp_frame_input in = test_frame(DT, v3(0, here + 0.1, 1.0), quat_axis_angle(0, 1, 0, 0));
        placed[sole] = settle(&s, &in).limbs[0];
        scene_close(&s);
    }
}

/* Over a stair lip the ground under the foot is not one plane (the toe ray finds the next step,
   12 cm up or down): sole_on_slope leaves Mec's placement exactly as it is, rather than lifting
   the heel off its step to rest a toe tilted down toward the lower one. */
static void over_a_stair_lip_the_placement_is_mecs(void **state) {
    (void)state;
    const double next[2] = {0.12, -0.12};
    for (int k = 0; k < 2; ++k) {
        mfp_limb_output placed[2];
        placed_at_a_lip(0, next[k], placed);
        assert_true(placed[0].flags & MFP_FLAG_TOE_HIT);
        const double pitch = elevation_deg(placed[0].ik_rotation, Z_AXIS, Y_AXIS);
        assert_true(next[k] > 0 ? pitch > 20 : pitch < -20); /* the toe follows the next step */
        assert_memory_equal(&placed[0], &placed[1], sizeof placed[0]);
    }
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(by_default_the_heel_sinks_by_the_cosine_defect),
        cmocka_unit_test(on_planes_within_the_limit_every_corner_rests_within_1_mm),
        cmocka_unit_test(past_the_limit_the_lowest_corner_touches),
        cmocka_unit_test(a_sphere_rests_the_sole_like_a_ray),
        cmocka_unit_test(over_a_stair_lip_the_placement_is_mecs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

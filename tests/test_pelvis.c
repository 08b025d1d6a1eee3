/* Pelvis adjustment over many frames (docs/DESIGN.md, "Pelvis"; mfp.h above
   mfp_pelvis_def). Two feet on an analytic ground; the hips are given; the
   expected offsets are the closed forms computed here in double. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "mfp.h"
#include "pelvis_geometry.h"
#include "test_scene.h"

static const int32_t FEET[2] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT};
#define HALF_MM 0.0005

static double g_extra;
static void tune_extra(mfp_limb_def *d) { d->extra_ray_distance = fx(g_extra); }

static void set_pelvis(scene *s, int on, int damp, double max_leg, double min_leg, double speed) {
    mfp_pelvis_def p;
    mfp_pelvis_def_default(&p);
    p.adjust_vertically = on;
    p.damp = damp;
    p.max_leg_length = fx(max_leg);
    p.min_leg_length = fx(min_leg);
    p.adjust_speed = fx(speed);
    assert_int_equal(mfp_set_pelvis_def(s->ch, &p), MFP_OK);
}

/* Ground y = left_y under z < 0.5 (the left foot) and right_y beyond. */
static void open_two_levels(scene *s, double left_y, double right_y, double extra) {
    g_extra = extra;
    scene_open(s, FEET, 2, tune_extra);
    test_world_add_plane(&s->world, 0, left_y, 0, 0, 1, 0, 0);
    test_world_limit_last(&s->world, -1, 0.5);
    test_world_add_plane(&s->world, 0, right_y, 0, 0, 1, 0, 0);
    test_world_limit_last(&s->world, 0.5, 2);
}

static mfp_frame_input two_feet(double left_foot_y, double right_foot_y, const double left_hip[3],
                                const double right_hip[3]) {
    mfp_frame_input in = test_frame(DT, v3(0, 0, 0), quat_axis_angle(0, 1, 0, 0));
    test_frame_set_limb(&in, 0, v3(-0.1, left_foot_y, 0), quat_axis_angle(0, 1, 0, 0));
    test_frame_set_limb(&in, 1, v3(0.1, right_foot_y, 1.0), quat_axis_angle(0, 1, 0, 0));
    in.limbs[0].hip_position = v3(left_hip[0], left_hip[1], left_hip[2]);
    in.limbs[1].hip_position = v3(right_hip[0], right_hip[1], right_hip[2]);
    return in;
}

/* s with |d - s up| = length on the hip's side, for d = hip - target (pelvis_geometry.h). */
static double offset_to_length(const double d[3], const double up[3], double length) {
    return offset_for_leg_length(dvec_make(d[0], d[1], d[2]), dvec_make(up[0], up[1], up[2]), length);
}

/* Steps n frames from a pelvis offset `from`, checking the speed limit;
   returns the last output. */
static mfp_frame_output run_speed_limited(scene *s, const mfp_frame_input *in, int n, double speed,
                                          mfp_vec3 from) {
    mfp_frame_output out = test_output(), prev = test_output();
    out.pelvis_offset = from;
    for (int i = 0; i < n; ++i) {
        prev = out;
        out = step(s, in);
        double dx = dbl(out.pelvis_offset.x) - dbl(prev.pelvis_offset.x);
        double dy = dbl(out.pelvis_offset.y) - dbl(prev.pelvis_offset.y);
        double dz = dbl(out.pelvis_offset.z) - dbl(prev.pelvis_offset.z);
        assert_true(sqrt(dx * dx + dy * dy + dz * dz) <= speed * dbl(in->dt) + 3 * ULP);
    }
    return out;
}

/* ---------------------------------------------------------------- lowering */

static void foot_over_a_hole_lowers_the_pelvis_to_the_closed_form(void **state) {
    (void)state;
    scene s;
    open_two_levels(&s, 0, -0.25, 0.5);
    set_pelvis(&s, 1, 0, 0.9, 0.2, 1.0);
    const double lh[3] = {-0.1, 0.95, 0.05}, rh[3] = {0.1, 0.95, 0.9};
    mfp_frame_input in = two_feet(0.09, 0.09, lh, rh);
    /* Targets: left (-0.1, 0.1, 0), right in the hole (0.1, -0.15, 1.0). */
    const double up[3] = {0, 1, 0};
    const double d_right[3] = {0, 0.95 + 0.15, -0.1}, d_left[3] = {0, 0.85, 0.05};
    const double s_right = offset_to_length(d_right, up, 0.9);
    assert_true(offset_to_length(d_left, up, 0.9) < 0); /* only the right leg overstretches */
    assert_true(s_right > 0.2 && s_right < 0.21);

    const mfp_vec3 zero = {0, 0, 0};
    mfp_frame_output out = run_speed_limited(&s, &in, 90, 1.0, zero);
    assert_vec_near(out.limbs[1].ik_position, 0.1, -0.15, 1.0, 2 * ULP);
    assert_near(dbl(out.pelvis_offset.y), -s_right, HALF_MM);
    assert_int_equal(out.pelvis_offset.x, 0);
    assert_int_equal(out.pelvis_offset.z, 0);
    /* The right leg, moved by the offset, is exactly max_leg_length long. */
    double len = hypot(0.95 + dbl(out.pelvis_offset.y) + 0.15, 0.1);
    assert_near(len, 0.9, HALF_MM);

    /* Switched off at run time, it returns to zero at the same speed. */
    set_pelvis(&s, 0, 0, 0.9, 0.2, 1.0);
    out = run_speed_limited(&s, &in, 30, 1.0, out.pelvis_offset);
    assert_int_equal(out.pelvis_offset.y, 0);
    scene_close(&s);
}

static void a_leg_shorter_than_min_raises_the_pelvis(void **state) {
    (void)state;
    scene s;
    open_two_levels(&s, 0.75, 0, 0);
    set_pelvis(&s, 1, 0, 0.9, 0.2, 1.0);
    /* The left foot stands on a 0.75 m block under its hip: 0.1 from hip to ankle. */
    const double lh[3] = {-0.1, 0.95, 0}, rh[3] = {0.1, 0.95, 1.0};
    mfp_frame_input in = two_feet(0.84, 0.09, lh, rh);
    const double up[3] = {0, 1, 0}, d_left[3] = {0, 0.1, 0};
    const double s_left = offset_to_length(d_left, up, 0.2); /* -0.1: raise */
    const mfp_vec3 zero = {0, 0, 0};
    mfp_frame_output out = run_speed_limited(&s, &in, 60, 1.0, zero);
    assert_vec_near(out.limbs[0].ik_position, -0.1, 0.85, 0, 2 * ULP);
    assert_near(dbl(out.pelvis_offset.y), -s_left, HALF_MM);
    assert_near(dbl(out.pelvis_offset.y), 0.1, HALF_MM);
    scene_close(&s);
}

static void lowering_stops_where_the_other_leg_reaches_min(void **state) {
    (void)state;
    scene s;
    open_two_levels(&s, 0, -0.5, 0.8);
    set_pelvis(&s, 1, 0, 0.9, 0.2, 1.0);
    /* Left leg 0.35 long; the right would need 0.45 of lowering. */
    const double lh[3] = {-0.1, 0.45, 0}, rh[3] = {0.1, 0.95, 1.0};
    mfp_frame_input in = two_feet(0.09, 0.09, lh, rh);
    const double up[3] = {0, 1, 0}, d_left[3] = {0, 0.35, 0}, d_right[3] = {0, 1.35, 0};
    const double wanted = offset_to_length(d_right, up, 0.9), cap = offset_to_length(d_left, up, 0.2);
    assert_near(wanted, 0.45, 1e-9);
    assert_near(cap, 0.15, 1e-9);
    const mfp_vec3 zero = {0, 0, 0};
    mfp_frame_output out = run_speed_limited(&s, &in, 60, 1.0, zero);
    assert_near(dbl(out.pelvis_offset.y), -cap, HALF_MM);
    /* The left leg ends exactly at min_leg_length. */
    assert_near(0.45 + dbl(out.pelvis_offset.y) - 0.1, 0.2, HALF_MM);
    scene_close(&s);
}

/* ----------------------------------------------------------------- damping */

static void damping_eases_in_without_overshoot(void **state) {
    (void)state;
    scene s;
    open_two_levels(&s, 0, -0.25, 0.5);
    set_pelvis(&s, 1, 1, 0.9, 0.2, 1.0);
    const double lh[3] = {-0.1, 0.95, 0.05}, rh[3] = {0.1, 0.95, 0.9};
    mfp_frame_input in = two_feet(0.09, 0.09, lh, rh);
    const double up[3] = {0, 1, 0}, d_right[3] = {0, 1.1, -0.1};
    const double target = -offset_to_length(d_right, up, 0.9);
    /* Let the feet settle first, with the pelvis off, so the target is fixed. */
    set_pelvis(&s, 0, 1, 0.9, 0.2, 1.0);
    settle(&s, &in);
    set_pelvis(&s, 1, 1, 0.9, 0.2, 1.0);

    double prev = 0;
    int eased = 0;
    const double full_step = 1.0 * dbl(in.dt);
    for (int n = 0; n < 180; ++n) {
        mfp_frame_output out = step(&s, &in);
        double y = dbl(out.pelvis_offset.y);
        assert_true(y <= prev + ULP);      /* monotone toward the target */
        assert_true(y >= target - ULP);    /* never past it */
        assert_true(prev - y <= full_step + 3 * ULP);
        if (y - target > 0.001 && prev - y < 0.5 * full_step) eased++;
        prev = y;
    }
    assert_true(eased > 0); /* slower than adjust_speed near the target */
    assert_near(prev, target, HALF_MM);
    scene_close(&s);
}

/* -------------------------------------------------------- each leg's own up */

static void tune_right_up_tilted(mfp_limb_def *d) {
    d->extra_ray_distance = fx(0.5);
    if (d->limb == MFP_LIMB_RIGHT_FOOT) d->up = v3(0.3, 1, 0);
}

static void the_pelvis_moves_along_the_deciding_legs_own_up(void **state) {
    (void)state;
    scene s;
    scene_open(&s, FEET, 2, tune_right_up_tilted);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    test_world_limit_last(&s.world, -1, 0.5);
    test_world_add_plane(&s.world, 0, -0.25, 0, 0, 1, 0, 0);
    test_world_limit_last(&s.world, 0.5, 2);
    set_pelvis(&s, 1, 0, 0.9, 0.2, 1.0);
    const double lh[3] = {-0.1, 0.95, 0.05}, rh[3] = {0.1, 0.95, 0.9};
    mfp_frame_input in = two_feet(0.09, 0.09, lh, rh);

    /* The right ankle's target, from the geometry of its tilted ray. */
    const double n = sqrt(0.3 * 0.3 + 1);
    const double u[3] = {0.3 / n, 1 / n, 0};
    const double origin[3] = {0.1 + 0.5 * u[0], 0.09 + 0.5 * u[1], 1.0};
    const double t = (origin[1] + 0.25) / u[1];
    const double target[3] = {origin[0] - t * u[0] + 0.1 * u[0], origin[1] - t * u[1] + 0.1 * u[1], 1.0};
    const double d[3] = {rh[0] - target[0], rh[1] - target[1], rh[2] - target[2]};
    const double s_right = offset_to_length(d, u, 0.9);
    assert_true(s_right > 0.1);

    const mfp_vec3 zero = {0, 0, 0};
    mfp_frame_output out = run_speed_limited(&s, &in, 90, 1.0, zero);
    assert_vec_near(out.limbs[1].ik_position, target[0], target[1], target[2], 4 * ULP);
    /* Along -U of the right leg, not the left's (+Y). */
    assert_vec_near(out.pelvis_offset, -s_right * u[0], -s_right * u[1], 0, HALF_MM);
    scene_close(&s);
}

/* ---------------------------------------------------------- hands excluded */

static void hands_do_not_move_the_pelvis(void **state) {
    (void)state;
    scene s;
    const int32_t all[4] = {0, 1, 2, 3};
    g_extra = 0.8;
    scene_open(&s, all, 4, tune_extra);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    test_world_limit_last(&s.world, -1, 0.5);
    test_world_add_plane(&s.world, 0, -0.6, 0, 0, 1, 0, 0); /* a ditch under the hands */
    test_world_limit_last(&s.world, 0.5, 2);
    set_pelvis(&s, 1, 0, 0.9, 0.2, 1.0);
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 0), quat_axis_angle(0, 1, 0, 0));
    test_frame_set_limb(&in, 0, v3(-0.1, 0.09, 0), quat_axis_angle(0, 1, 0, 0));
    test_frame_set_limb(&in, 1, v3(0.1, 0.09, 0.2), quat_axis_angle(0, 1, 0, 0));
    test_frame_set_limb(&in, 2, v3(-0.1, 0.09, 1.0), quat_axis_angle(0, 1, 0, 0));
    test_frame_set_limb(&in, 3, v3(0.1, 0.09, 1.2), quat_axis_angle(0, 1, 0, 0));
    for (int l = 0; l < 4; ++l) in.limbs[l].hip_position.y = fx(0.9);
    mfp_frame_output out = settle(&s, &in);
    for (int l = 2; l < 4; ++l) {
        assert_true(out.limbs[l].flags & MFP_FLAG_GROUNDED);
        assert_near(dbl(out.limbs[l].ik_position.y), -0.5, 2 * ULP); /* 1.4 m from the shoulder */
    }
    assert_int_equal(out.pelvis_offset.y, 0);
    scene_close(&s);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(foot_over_a_hole_lowers_the_pelvis_to_the_closed_form),
        cmocka_unit_test(a_leg_shorter_than_min_raises_the_pelvis),
        cmocka_unit_test(lowering_stops_where_the_other_leg_reaches_min),
        cmocka_unit_test(damping_eases_in_without_overshoot),
        cmocka_unit_test(the_pelvis_moves_along_the_deciding_legs_own_up),
        cmocka_unit_test(hands_do_not_move_the_pelvis),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

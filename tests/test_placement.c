/* Scenario tests of single-step placement (docs/DESIGN.md, "The algorithm",
   from "Heading" to "Knee hint", and "Debug rays"),
   through the C ABI, on an analytic ground computed in double. Every
   expectation comes from the geometry of the scene. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "mfp.h"
#include "test_scene.h"

static const int32_t LEFT[1] = {MFP_LIMB_LEFT_FOOT};

static void axis_of(mfp_quat q, const double axis[3], double out[3]) { rotate_d(q, axis, out); }

/* ------------------------------------------------------------ flat ground */

static void flat_ground_rests_foot_height_above_contact_and_keeps_yaw(void **state) {
    (void)state;
    scene s;
    scene_open(&s, LEFT, 1, NULL);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    mfp_quat yaw = quat_axis_angle(0, 1, 0, 30);
    mfp_frame_input in = test_frame(DT, v3(0.3, 0.09, 1.0), yaw);
    mfp_frame_output out = settle(&s, &in);
    const mfp_limb_output *l = &out.limbs[MFP_LIMB_LEFT_FOOT];

    assert_int_equal(l->ik_weight, MFP_FIXED_ONE);
    /* The contact is straight below the ankle; the ankle foot_height (0.1)
       above it, to the bit. */
    assert_int_equal(l->contact_point.x, in.limbs[0].foot_position.x);
    assert_int_equal(l->contact_point.y, 0);
    assert_int_equal(l->contact_point.z, in.limbs[0].foot_position.z);
    assert_int_equal(l->ik_position.x, in.limbs[0].foot_position.x);
    assert_int_equal(l->ik_position.y, fx(0.1));
    assert_int_equal(l->ik_position.z, in.limbs[0].foot_position.z);
    assert_int_equal(l->contact_normal.y, MFP_FIXED_ONE);
    assert_int_equal(l->flags,
                     MFP_FLAG_ACTIVE | MFP_FLAG_GROUNDED | MFP_FLAG_PLANTED | MFP_FLAG_TOE_HIT | MFP_FLAG_SIDE_HIT);

    /* Flat ground adds no tilt: the heading stays the animation's 30 degrees. */
    double f[3];
    axis_of(l->ik_rotation, Z_AXIS, f);
    assert_near(atan2(f[0], f[2]) * 180.0 / PI, 30.0, 0.01);
    assert_near(elevation_deg(l->ik_rotation, Z_AXIS, Y_AXIS), 0.0, 0.01);
    assert_near(elevation_deg(l->ik_rotation, X_AXIS, Y_AXIS), 0.0, 0.01);
    scene_close(&s);
}

/* ----------------------------------------------------------------- slopes */

static double g_extra = 0;
static void tune_extra(mfp_limb_def *d) { d->extra_ray_distance = fx(g_extra); }

/* Places a foot on y = z * tan(slope) (negative slope: downhill along +z)
   and checks pitch and position. */
static void check_slope(double slope_deg, double expected_pitch) {
    scene s;
    g_extra = 0.6; /* reaches ground that falls away past the limit */
    scene_open(&s, LEFT, 1, tune_extra);
    double t = tan(slope_deg * PI / 180.0);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, -t, 0);
    const double z0 = 1.0, h = 0.1;
    mfp_frame_input in = test_frame(DT, v3(0, z0 * t + h, z0), quat_axis_angle(0, 1, 0, 0));
    mfp_frame_output out = settle(&s, &in);
    const mfp_limb_output *l = &out.limbs[0];
    assert_true(l->flags & MFP_FLAG_GROUNDED);
    assert_true(l->flags & MFP_FLAG_TOE_HIT);
    assert_near(elevation_deg(l->ik_rotation, Z_AXIS, Y_AXIS), expected_pitch, ANGLE_TOL);
    /* The slope runs along z only: no roll. */
    assert_near(elevation_deg(l->ik_rotation, X_AXIS, Y_AXIS), 0.0, ANGLE_TOL);
    assert_vec_near(l->ik_position, 0, z0 * t + h, z0, 4 * ULP);
    scene_close(&s);
}

static void slopes_pitch_matches_the_slope(void **state) {
    (void)state;
    const double angles[] = {5, 10, 20, 30, 40, 45};
    for (size_t i = 0; i < sizeof angles / sizeof angles[0]; ++i) {
        check_slope(angles[i], angles[i]);   /* uphill: toe up */
        check_slope(-angles[i], -angles[i]); /* downhill: toe down */
    }
}

static void slopes_past_the_limit_are_clamped(void **state) {
    (void)state;
    const double angles[] = {50, 55, 60};
    for (size_t i = 0; i < sizeof angles / sizeof angles[0]; ++i) {
        check_slope(angles[i], 45.0);
        check_slope(-angles[i], -45.0);
    }
}

/* ----------------------------------------------------------- cross slopes */

static void cross_slope_roll_matches_the_slope(void **state) {
    (void)state;
    const double angles[] = {-30, -12, 8, 20, 35};
    for (size_t i = 0; i < sizeof angles / sizeof angles[0]; ++i) {
        scene s;
        scene_open(&s, LEFT, 1, NULL);
        double t = tan(angles[i] * PI / 180.0);
        /* y = x * tan(b): rising toward +x, the side ray's direction. */
        test_world_add_plane(&s.world, 0, 0, 0, -t, 1, 0, 0);
        const double x0 = 0.4;
        mfp_frame_input in = test_frame(DT, v3(x0, x0 * t + 0.1, 2.0), quat_axis_angle(0, 1, 0, 0));
        mfp_frame_output out = settle(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        assert_true(l->flags & MFP_FLAG_SIDE_HIT);
        assert_near(elevation_deg(l->ik_rotation, X_AXIS, Y_AXIS), angles[i], ANGLE_TOL);
        assert_near(elevation_deg(l->ik_rotation, Z_AXIS, Y_AXIS), 0.0, ANGLE_TOL);
        scene_close(&s);
    }
}

static void compound_slope_foot_up_follows_the_normal(void **state) {
    (void)state;
    const double pitches[] = {15, -20, 8};
    const double rolls[] = {10, 12, -25};
    const double yaws[] = {25, -70, 140};
    for (int i = 0; i < 3; ++i) {
        scene s;
        scene_open(&s, LEFT, 1, NULL);
        double ta = tan(pitches[i] * PI / 180.0), tb = tan(rolls[i] * PI / 180.0);
        /* y = x tan(b) + z tan(a) */
        test_world_add_plane(&s.world, 0, 0, 0, -tb, 1, -ta, 0);
        const double x0 = -0.3, z0 = 0.7;
        mfp_frame_input in =
            test_frame(DT, v3(x0, x0 * tb + z0 * ta + 0.1, z0), quat_axis_angle(0, 1, 0, yaws[i]));
        mfp_frame_output out = settle(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        double normal[3] = {-tb, 1, -ta}, up[3];
        axis_of(l->ik_rotation, Y_AXIS, up);
        assert_near(angle_between_deg(up, normal), 0.0, ANGLE_TOL);
        /* The heading survives: the forward axis, seen from above, keeps its yaw. */
        double f[3];
        axis_of(l->ik_rotation, Z_AXIS, f);
        double yaw = atan2(f[0], f[2]) * 180.0 / PI;
        assert_near(yaw, yaws[i], 0.01);
        scene_close(&s);
    }
}

/* The ground's tilt is applied on top of the animation (docs/DESIGN.md, "Pitch and roll"): an
   animated heel-off pitch survives relative to the slope. */
static void animated_pitch_survives_relative_to_the_slope(void **state) {
    (void)state;
    const double slopes[] = {20, -10, 0};
    const double heel_off = 15; /* rotation about +X: the toe goes down by 15 */
    for (int i = 0; i < 3; ++i) {
        scene s;
        scene_open(&s, LEFT, 1, NULL);
        double t = tan(slopes[i] * PI / 180.0);
        test_world_add_plane(&s.world, 0, 0, 0, 0, 1, -t, 0);
        const double z0 = 0.8;
        mfp_frame_input in = test_frame(DT, v3(0.1, z0 * t + 0.09, z0), quat_axis_angle(1, 0, 0, heel_off));
        mfp_frame_output out = settle(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        assert_near(elevation_deg(l->ik_rotation, Z_AXIS, Y_AXIS), slopes[i] - heel_off, ANGLE_TOL);
        assert_near(elevation_deg(l->ik_rotation, X_AXIS, Y_AXIS), 0.0, ANGLE_TOL);
        /* The rays still go where the heading points: straight ahead. */
        assert_vec_near(s.world.last_rays[1].origin, 0.1, z0 * t + 0.09 + 0.5, z0 + 0.22, 3 * ULP);
        scene_close(&s);
    }
}

/* A foot pointing straight up has no heading of its own: the root's is used. */
static void degenerate_foot_heading_falls_back_to_the_root(void **state) {
    (void)state;
    scene s;
    scene_open(&s, LEFT, 1, NULL);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    /* About +X by -90: forward (0,0,1) turns to +Y, along up. */
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 0), quat_axis_angle(1, 0, 0, -90));
    in.root_rotation = quat_axis_angle(0, 1, 0, 40);
    mfp_frame_output out = step(&s, &in);
    assert_true(out.limbs[0].flags & MFP_FLAG_GROUNDED);
    const double sy = sin(40 * PI / 180), cy = cos(40 * PI / 180);
    assert_vec_near(s.world.last_rays[1].origin, sy * 0.22, 0.59, cy * 0.22, 3 * ULP);
    assert_vec_near(s.world.last_rays[2].origin, cy * 0.05, 0.59, -sy * 0.05, 3 * ULP);
    scene_close(&s);
}

/* ---------------------------------------------------------------- any up */

static void tune_up_x(mfp_limb_def *d) { d->up = v3(1, 0, 0); }

static void wall_with_up_x_is_placed(void **state) {
    (void)state;
    const double tilts[] = {0, 20, -15};
    for (int i = 0; i < 3; ++i) {
        scene s;
        scene_open(&s, LEFT, 1, tune_up_x);
        double t = tan(tilts[i] * PI / 180.0);
        /* The wall x = z * tan(tilt); the character stands on it, up = +X. */
        test_world_add_plane(&s.world, 0, 0, 0, 1, 0, -t, 0);
        const double z0 = 0.5, h = 0.1;
        mfp_frame_input in = test_frame(DT, v3(z0 * t + h - 0.01, 1.0, z0), quat_axis_angle(0, 1, 0, 0));
        mfp_frame_output out = settle(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        assert_int_equal(s.world.last_rays[0].direction.x, -MFP_FIXED_ONE);
        assert_true(l->flags & MFP_FLAG_GROUNDED);
        assert_vec_near(l->ik_position, z0 * t + h, 1.0, z0, 4 * ULP);
        /* Pitch about the wall: the foot's forward rises out of the wall
           plane by the tilt. */
        assert_near(elevation_deg(l->ik_rotation, Z_AXIS, X_AXIS), tilts[i], ANGLE_TOL);
        scene_close(&s);
    }
}

/* ------------------------------------------------------------ transitions */

static void gap_fades_to_fk_and_landing_fades_back(void **state) {
    (void)state;
    scene s;
    scene_open(&s, LEFT, 1, NULL);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    s.world.gap_begin = 2.0, s.world.gap_end = 3.0;
    mfp_quat r = quat_axis_angle(0, 1, 0, 0);
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 1.0), r);
    const double step_w = dbl(in.dt) / 0.2; /* per frame, from the input dt */

    /* Fade in from FK: linear in time, reaching 1 after ceil(T / dt) frames. */
    int frames_to_one = (int)ceil(0.2 / dbl(in.dt) - 1e-9);
    for (int n = 1; n <= frames_to_one + 2; ++n) {
        mfp_frame_output out = step(&s, &in);
        double expected = n * step_w > 1 ? 1 : n * step_w;
        assert_near(dbl(out.limbs[0].ik_weight), expected, n * ULP);
        if (n < frames_to_one) assert_true(out.limbs[0].ik_weight < MFP_FIXED_ONE);
        if (n >= frames_to_one) assert_int_equal(out.limbs[0].ik_weight, MFP_FIXED_ONE);
    }

    /* Over the gap: the last target is held while the weight fades out. */
    const double held_y = 0.1, held_z = 1.0;
    in = test_frame(DT, v3(0, 0.09, 2.5), r);
    for (int n = 1; n <= frames_to_one; ++n) {
        mfp_frame_output out = step(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        double w = 1 - n * step_w < 0 ? 0 : 1 - n * step_w;
        assert_near(dbl(l->ik_weight), w, n * ULP);
        assert_false(l->flags & MFP_FLAG_GROUNDED);
        double wg = dbl(l->ik_weight);
        assert_near(dbl(l->ik_position.y), 0.09 + (held_y - 0.09) * wg, 2 * ULP);
        assert_near(dbl(l->ik_position.z), 2.5 + (held_z - 2.5) * wg, 2 * ULP);
    }
    mfp_frame_output out = step(&s, &in);
    assert_int_equal(out.limbs[0].ik_weight, 0);
    assert_memory_equal(&out.limbs[0].ik_position, &in.limbs[0].foot_position, sizeof(mfp_vec3));
    assert_memory_equal(&out.limbs[0].ik_rotation, &in.limbs[0].foot_rotation, sizeof(mfp_quat));

    /* Landing beyond the gap fades back in at the same rate. */
    in = test_frame(DT, v3(0, 0.09, 3.5), r);
    for (int n = 1; n <= 3; ++n) {
        out = step(&s, &in);
        assert_near(dbl(out.limbs[0].ik_weight), n * step_w, n * ULP);
        assert_true(out.limbs[0].flags & MFP_FLAG_GROUNDED);
    }
    scene_close(&s);
}

static void tune_instant(mfp_limb_def *d) { d->transition_time = 0; }

static void zero_transition_time_is_instant(void **state) {
    (void)state;
    scene s;
    scene_open(&s, LEFT, 1, tune_instant);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 1.0), quat_axis_angle(0, 1, 0, 0));
    mfp_frame_output out = step(&s, &in);
    assert_int_equal(out.limbs[0].ik_weight, MFP_FIXED_ONE);
    assert_int_equal(out.limbs[0].ik_position.y, fx(0.1));
    scene_close(&s);
}

/* ------------------------------------------------- layers and activation */

static void layer_mask_excludes_a_layer(void **state) {
    (void)state;
    scene s;
    scene_open(&s, LEFT, 1, NULL);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    test_world_add_plane(&s.world, 0, 0.05, 0, 0, 1, 0, 3);
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 1.0), quat_axis_angle(0, 1, 0, 0));
    mfp_frame_output out = settle(&s, &in);
    assert_int_equal(out.limbs[0].ik_position.y, fx(0.05) + fx(0.1));
    for (int i = 0; i < s.world.last_count; ++i) assert_int_equal(s.world.last_rays[i].layer_mask, 0xFFFFFFFFu);

    uint32_t mask = ~(1u << 3), got = 0;
    assert_int_equal(mfp_set_layer_mask(s.ch, mask), MFP_OK);
    assert_int_equal(mfp_get_layer_mask(s.ch, &got), MFP_OK);
    assert_int_equal(got, mask);
    out = step(&s, &in);
    for (int i = 0; i < s.world.last_count; ++i) assert_int_equal(s.world.last_rays[i].layer_mask, mask);
    assert_int_equal(out.limbs[0].ik_position.y, fx(0.1));
    scene_close(&s);
}

static void inactive_limb_passes_fk_through_and_casts_nothing(void **state) {
    (void)state;
    scene s;
    const int32_t feet[2] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT};
    scene_open(&s, feet, 2, NULL);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    int32_t active = -1;
    assert_int_equal(mfp_is_limb_active(s.ch, MFP_LIMB_RIGHT_FOOT, &active), MFP_OK);
    assert_int_equal(active, 1);
    assert_int_equal(mfp_set_limb_active(s.ch, MFP_LIMB_RIGHT_FOOT, 0), MFP_OK);
    assert_int_equal(mfp_is_limb_active(s.ch, MFP_LIMB_RIGHT_FOOT, &active), MFP_OK);
    assert_int_equal(active, 0);

    /* A slightly non-unit FK rotation must come back with the same bits. */
    mfp_quat r = quat_axis_angle(0, 1, 0, 40);
    r.w += 3;
    mfp_frame_input in = test_frame(DT, v3(0.2, 0.09, 1.0), r);
    for (int n = 0; n < 20; ++n) {
        mfp_frame_output out = step(&s, &in);
        const mfp_limb_output *l = &out.limbs[MFP_LIMB_RIGHT_FOOT];
        /* The left foot's three rays, and from its second step on (planted)
           three more from the plant. */
        assert_int_equal(s.world.last_count, n == 0 ? 3 : 6);
        for (int i = 0; i < s.world.last_count; ++i) {
            assert_int_equal(s.world.last_rays[i].limb, MFP_LIMB_LEFT_FOOT);
            assert_int_equal(s.world.last_rays[i].from_plant, i >= 3);
        }
        assert_int_equal(l->ik_weight, 0);
        assert_int_equal(l->flags & MFP_FLAG_ACTIVE, 0);
        assert_memory_equal(&l->ik_position, &in.limbs[1].foot_position, sizeof(mfp_vec3));
        assert_memory_equal(&l->ik_rotation, &in.limbs[1].foot_rotation, sizeof(mfp_quat));
    }

    /* With every limb inactive the callback is not called at all. */
    assert_int_equal(mfp_set_limb_active(s.ch, MFP_LIMB_LEFT_FOOT, 0), MFP_OK);
    const int calls = s.world.calls;
    mfp_frame_output out = step(&s, &in);
    assert_int_equal(s.world.calls, calls);
    /* The left foot was placed: deactivating fades it out, no rays. */
    assert_true(out.limbs[0].ik_weight < MFP_FIXED_ONE && out.limbs[0].ik_weight > 0);
    for (int n = 0; n < 20; ++n) out = step(&s, &in);
    assert_int_equal(s.world.calls, calls);
    assert_int_equal(out.limbs[0].ik_weight, 0);
    assert_memory_equal(&out.limbs[0].ik_position, &in.limbs[0].foot_position, sizeof(mfp_vec3));

    /* Reactivated, it fades back in. */
    assert_int_equal(mfp_set_limb_active(s.ch, MFP_LIMB_LEFT_FOOT, 1), MFP_OK);
    out = step(&s, &in);
    assert_int_equal(s.world.calls, calls + 1);
    assert_true(out.limbs[0].ik_weight > 0 && out.limbs[0].ik_weight < MFP_FIXED_ONE);
    scene_close(&s);
}

/* --------------------------------------------------------------- batching */

static void all_rays_go_out_in_one_call(void **state) {
    (void)state;
    scene s;
    const int32_t all[4] = {0, 1, 2, 3};
    scene_open(&s, all, 4, NULL);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    mfp_frame_input in = test_frame(DT, v3(0, 0.15, 0), quat_axis_angle(0, 1, 0, 0));
    const double yaw[4] = {0, 90, -35, 160};
    for (int l = 0; l < 4; ++l)
        test_frame_set_limb(&in, l, v3(0.25 * l, 0.06 + 0.01 * l, 0.5 - 0.2 * l), quat_axis_angle(0, 1, 0, yaw[l]));
    step(&s, &in);
    assert_int_equal(s.world.calls, 1);
    assert_int_equal(s.world.last_count, 12);

    const double o = 0.5, h = 0.1, L = 0.22, w = 0.05; /* defaults; tan 45 = 1 */
    for (int l = 0; l < 4; ++l) {
        double fx0 = 0.25 * l, fy0 = 0.06 + 0.01 * l, fz0 = 0.5 - 0.2 * l;
        double sy = sin(yaw[l] * PI / 180), cy = cos(yaw[l] * PI / 180);
        /* heading (sin, 0, cos); right = up x heading = (cos, 0, -sin) */
        const double ox[3] = {0, sy * L, cy * w}, oz[3] = {0, cy * L, -sy * w};
        const double len[3] = {o + h, o + h + L, o + h + w};
        for (int k = 0; k < 3; ++k) {
            const mfp_ray *r = &s.world.last_rays[3 * l + k];
            assert_int_equal(r->limb, l);
            assert_int_equal(r->kind, k);
            assert_int_equal(r->character, 0);
            assert_int_equal(r->from_plant, 0);
            assert_vec_near(r->direction, 0, -1, 0, 0);
            assert_vec_near(r->origin, fx0 + ox[k], fy0 + o, fz0 + oz[k], 3 * ULP);
            assert_near(dbl(r->max_distance), len[k], 3 * ULP);
        }
    }
    step(&s, &in);
    assert_int_equal(s.world.calls, 2);
    scene_close(&s);
}

static void tune_auto_extra(mfp_limb_def *d) {
    d->auto_extra_ray_distance = 1;
    d->extra_ray_distance = fx(9); /* ignored when automatic */
    d->foot_ground_threshold = fx(0.1);
    d->extra_ray_distance_min = fx(0.05);
    d->extra_ray_distance_max = fx(0.7);
}

static void automatic_extra_ray_distance_follows_foot_height(void **state) {
    (void)state;
    scene s;
    scene_open(&s, LEFT, 1, tune_auto_extra);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    /* Root at the origin; a foot 0.08 above it is "on the ground": max. */
    mfp_frame_input in = test_frame(DT, v3(0, 0.08, 0), quat_axis_angle(0, 1, 0, 0));
    step(&s, &in);
    assert_near(dbl(s.world.last_rays[0].max_distance), 0.5 + 0.1 + 0.7, 2 * ULP);
    /* Raised 0.3: in the air, min. */
    in = test_frame(DT, v3(0, 0.3, 0), quat_axis_angle(0, 1, 0, 0));
    step(&s, &in);
    assert_near(dbl(s.world.last_rays[0].max_distance), 0.5 + 0.1 + 0.05, 2 * ULP);
    /* The switch sits exactly at the threshold: closer than it is max, at it
       or beyond is min, on either side of the root. */
    const mfp_fixed threshold = fx(0.1);
    const mfp_fixed heights[4] = {threshold - 1, threshold, -(threshold - 1), -threshold};
    const double expected[4] = {0.7, 0.05, 0.7, 0.05};
    for (int i = 0; i < 4; ++i) {
        in = test_frame(DT, v3(0, 0, 0), quat_axis_angle(0, 1, 0, 0));
        in.root_position.y = fx(0.5);
        in.limbs[0].foot_position.y = in.root_position.y - heights[i];
        step(&s, &in);
        assert_near(dbl(s.world.last_rays[0].max_distance), 0.5 + 0.1 + expected[i], 2 * ULP);
    }
    scene_close(&s);
}

/* ---------------------------------------------------------------- hint */

static void tune_hint(mfp_limb_def *d) { d->ik_hint_offset = v3(0.1, 0, 0.3); }

static void knee_hint_is_toe_contact_plus_calf_plus_offset(void **state) {
    (void)state;
    scene s;
    scene_open(&s, LEFT, 1, tune_hint);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    mfp_frame_input in = test_frame(DT, v3(0.2, 0.09, 1.0), quat_axis_angle(0, 1, 0, 0));
    in.root_rotation = quat_axis_angle(0, 1, 0, 90); /* offset (0.1,0,0.3) -> (0.3,0,-0.1) */
    mfp_frame_output out = settle(&s, &in);
    /* toe contact (0.2, 0, 1.22) + calf (0, 0.45, 0) + (0.3, 0, -0.1) */
    assert_vec_near(out.limbs[0].hint_position, 0.5, 0.45, 1.12, 4 * ULP);
    scene_close(&s);
}

/* ------------------------------------------------------------- debug rays */

static void tune_debug(mfp_limb_def *d) { d->debug_rays = d->limb == MFP_LIMB_LEFT_FOOT; }

static void debug_rays_report_kind_colour_and_end_points(void **state) {
    (void)state;
    scene s;
    const int32_t feet[2] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT};
    scene_open(&s, feet, 2, tune_debug);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    s.world.gap_begin = 1.15, s.world.gap_end = 1.3; /* under the left toe only */
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 1.0), quat_axis_angle(0, 1, 0, 0));
    test_frame_set_limb(&in, 1, v3(0.3, 0.09, 2.0), quat_axis_angle(0, 1, 0, 0));
    mfp_frame_output out = step(&s, &in);
    assert_int_equal(out.limbs[0].flags & (MFP_FLAG_TOE_HIT | MFP_FLAG_SIDE_HIT), MFP_FLAG_SIDE_HIT);

    mfp_debug_ray rays[8];
    int32_t count = -1;
    assert_int_equal(mfp_get_debug_rays(s.ch, NULL, 0, &count), MFP_OK);
    assert_int_equal(count, 3);
    assert_int_equal(mfp_get_debug_rays(s.ch, rays, 8, &count), MFP_OK);
    assert_int_equal(count, 3);
    const uint32_t rgba[3] = {0xFF0000FFu, 0x0000FFFFu, 0x00FF00FFu};
    const double ox[3] = {0, 0, 0.05}, oz[3] = {1.0, 1.22, 1.0}, len[3] = {0.6, 0.82, 0.65};
    const int hit[3] = {1, 0, 1};
    for (int k = 0; k < 3; ++k) {
        assert_int_equal(rays[k].limb, MFP_LIMB_LEFT_FOOT);
        assert_int_equal(rays[k].kind, k);
        assert_int_equal(rays[k].rgba, rgba[k]);
        assert_int_equal(rays[k].hit, hit[k]);
        assert_vec_near(rays[k].from, ox[k], 0.59, oz[k], 3 * ULP);
        assert_vec_near(rays[k].to, ox[k], 0.59 - len[k], oz[k], 3 * ULP);
        if (hit[k]) assert_vec_near(rays[k].hit_point, ox[k], 0, oz[k], 3 * ULP);
        else assert_memory_equal(&rays[k].hit_point, &rays[k].to, sizeof(mfp_vec3));
    }
    /* A missed toe ray leaves the foot level in pitch. */
    settle(&s, &in);
    out = step(&s, &in);
    assert_near(elevation_deg(out.limbs[0].ik_rotation, Z_AXIS, Y_AXIS), 0.0, ANGLE_TOL);

    /* Planted now: three more rays, from the plant. */
    assert_int_equal(mfp_get_debug_rays(s.ch, rays, 5, &count), MFP_ERR_BUFFER_TOO_SMALL);
    assert_int_equal(count, 6);
    assert_int_equal(mfp_get_debug_rays(s.ch, rays, 8, &count), MFP_OK);
    for (int k = 0; k < 3; ++k) {
        assert_int_equal(rays[3 + k].kind, k);
        assert_memory_equal(&rays[3 + k].from, &rays[k].from, sizeof(mfp_vec3)); /* the foot has not moved */
    }
    scene_close(&s);
}

/* -------------------------------------------------- failed steps change nothing */

static void failing_callback_changes_nothing(void **state) {
    (void)state;
    scene a, b;
    scene_open(&a, LEFT, 1, NULL);
    scene_open(&b, LEFT, 1, NULL);
    test_world_add_plane(&a.world, 0, 0, 0, 0, 1, 0, 0);
    test_world_add_plane(&b.world, 0, 0, 0, 0, 1, 0, 0);
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 1.0), quat_axis_angle(0, 1, 0, 10));
    for (int n = 0; n < 5; ++n) {
        step(&a, &in);
        step(&b, &in);
    }
    a.world.fail = 7;
    mfp_frame_output out = test_output();
    memset(&out.limbs, 0xA5, sizeof out.limbs);
    mfp_frame_output before = out;
    assert_int_equal(mfp_step(a.ch, &in, &out), MFP_ERR_CALLBACK);
    assert_memory_equal(&out, &before, sizeof out);
    a.world.fail = 0;
    for (int n = 0; n < 10; ++n) {
        mfp_frame_output oa = step(&a, &in), ob = step(&b, &in);
        assert_memory_equal(&oa, &ob, sizeof oa);
    }
    scene_close(&a);
    scene_close(&b);
}

/* ------------------------------------------------------------ run-time API */

static void tune_no_plant(mfp_limb_def *d) { d->plant_foot = d->limb == MFP_LIMB_LEFT_FOOT; }

static void plant_blend_weight_starts_and_ramps(void **state) {
    (void)state;
    scene s;
    const int32_t feet[2] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT};
    scene_open(&s, feet, 2, tune_no_plant);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    mfp_fixed w = -1;
    assert_int_equal(mfp_get_plant_blend_weight(s.ch, 0, &w), MFP_OK);
    assert_int_equal(w, MFP_FIXED_ONE);
    assert_int_equal(mfp_get_plant_blend_weight(s.ch, 1, &w), MFP_OK);
    assert_int_equal(w, 0);

    /* 2 per second over 0.125 s steps: 0.75, 0.5, 0.25, 0, 0. */
    mfp_frame_input in = test_frame(0.125, v3(0, 0.09, 1.0), quat_axis_angle(0, 1, 0, 0));
    assert_int_equal(mfp_disable_plant(s.ch, 0, fx(2)), MFP_OK);
    assert_int_equal(mfp_enable_plant(s.ch, 1, fx(4)), MFP_OK);
    const double expected0[5] = {0.75, 0.5, 0.25, 0, 0}, expected1[5] = {0.5, 1, 1, 1, 1};
    for (int n = 0; n < 5; ++n) {
        step(&s, &in);
        assert_int_equal(mfp_get_plant_blend_weight(s.ch, 0, &w), MFP_OK);
        assert_int_equal(w, fx(expected0[n]));
        assert_int_equal(mfp_get_plant_blend_weight(s.ch, 1, &w), MFP_OK);
        assert_int_equal(w, fx(expected1[n]));
    }
    /* Setting it directly cancels a ramp. */
    assert_int_equal(mfp_enable_plant(s.ch, 0, fx(1)), MFP_OK);
    assert_int_equal(mfp_set_plant_blend_weight(s.ch, 0, fx(0.4)), MFP_OK);
    step(&s, &in);
    assert_int_equal(mfp_get_plant_blend_weight(s.ch, 0, &w), MFP_OK);
    assert_int_equal(w, fx(0.4));
    scene_close(&s);
}

static void retuning_a_limb_keeps_its_run_time_state(void **state) {
    (void)state;
    scene s;
    scene_open(&s, LEFT, 1, NULL);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    mfp_frame_input in = test_frame(DT, v3(0, 0.09, 1.0), quat_axis_angle(0, 1, 0, 0));
    settle(&s, &in);
    assert_int_equal(mfp_set_plant_blend_weight(s.ch, 0, fx(0.25)), MFP_OK);

    mfp_limb_def def;
    mfp_limb_def_default(&def, 0);
    assert_int_equal(mfp_get_limb_def(s.ch, 0, &def), MFP_OK);
    def.extra_ray_distance = fx(0.3);
    def.foot_height = fx(0.08);
    def.up = v3(0, 2, 0); /* not unit: normalised inside, read back as given */
    assert_int_equal(mfp_set_limb_def(s.ch, &def), MFP_OK);

    mfp_limb_def back;
    mfp_limb_def_default(&back, 0);
    assert_int_equal(mfp_get_limb_def(s.ch, 0, &back), MFP_OK);
    assert_memory_equal(&back, &def, sizeof def);

    /* No fade restarts: the very next step is fully placed with the new height. */
    mfp_frame_output out = step(&s, &in);
    assert_int_equal(out.limbs[0].ik_weight, MFP_FIXED_ONE);
    assert_int_equal(out.limbs[0].ik_position.y, fx(0.08));
    assert_near(dbl(s.world.last_rays[0].max_distance), 0.5 + 0.08 + 0.3, 2 * ULP);
    mfp_fixed w;
    assert_int_equal(mfp_get_plant_blend_weight(s.ch, 0, &w), MFP_OK);
    assert_int_equal(w, fx(0.25));

    mfp_pelvis_def pelvis, pelvis_back;
    mfp_pelvis_def_default(&pelvis);
    pelvis.adjust_vertically = 1;
    pelvis.damp = 1;
    pelvis.max_leg_length = fx(0.9);
    assert_int_equal(mfp_set_pelvis_def(s.ch, &pelvis), MFP_OK);
    mfp_pelvis_def_default(&pelvis_back);
    assert_int_equal(mfp_get_pelvis_def(s.ch, &pelvis_back), MFP_OK);
    assert_memory_equal(&pelvis_back, &pelvis, sizeof pelvis);
    scene_close(&s);
}

static void defaults_match_the_original_asset(void **state) {
    (void)state;
    mfp_limb_def d;
    mfp_limb_def_default(&d, MFP_LIMB_RIGHT_HAND);
    assert_int_equal(d.struct_size, sizeof d);
    assert_int_equal(d.limb, MFP_LIMB_RIGHT_HAND);
    assert_int_equal(d.plant_foot, 1);
    assert_int_equal(d.disable_plant_distance, fx(0.30));
    assert_int_equal(d.disable_plant_angle, fx(60));
    assert_int_equal(d.forward.z, fx(1));
    assert_int_equal(d.up.y, fx(1));
    assert_int_equal(d.foot_offset_distance, fx(0.5));
    assert_int_equal(d.foot_length, fx(0.22));
    assert_int_equal(d.foot_half_width, fx(0.05));
    assert_int_equal(d.foot_height, fx(0.1));
    assert_int_equal(d.foot_rotation_limit, fx(45));
    assert_int_equal(d.transition_time, fx(0.2));
    assert_int_equal(d.extra_ray_distance, 0);
    assert_int_equal(d.auto_extra_ray_distance, 0);
    assert_int_equal(d.foot_ground_threshold, fx(0.1));
    assert_int_equal(d.extra_ray_distance_min, 0);
    assert_int_equal(d.extra_ray_distance_max, fx(2));
    mfp_pelvis_def p;
    mfp_pelvis_def_default(&p);
    assert_int_equal(p.adjust_vertically, 0);
    assert_int_equal(p.damp, 0);
    assert_int_equal(p.max_leg_length, fx(1.0));
    assert_int_equal(p.min_leg_length, fx(0.2));
    assert_int_equal(p.adjust_speed, fx(1.0));
    mfp_character_def c;
    mfp_character_def_default(&c);
    assert_int_equal(c.layer_mask, 0xFFFFFFFFu);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(flat_ground_rests_foot_height_above_contact_and_keeps_yaw),
        cmocka_unit_test(slopes_pitch_matches_the_slope),
        cmocka_unit_test(slopes_past_the_limit_are_clamped),
        cmocka_unit_test(cross_slope_roll_matches_the_slope),
        cmocka_unit_test(compound_slope_foot_up_follows_the_normal),
        cmocka_unit_test(animated_pitch_survives_relative_to_the_slope),
        cmocka_unit_test(degenerate_foot_heading_falls_back_to_the_root),
        cmocka_unit_test(wall_with_up_x_is_placed),
        cmocka_unit_test(gap_fades_to_fk_and_landing_fades_back),
        cmocka_unit_test(zero_transition_time_is_instant),
        cmocka_unit_test(layer_mask_excludes_a_layer),
        cmocka_unit_test(inactive_limb_passes_fk_through_and_casts_nothing),
        cmocka_unit_test(all_rays_go_out_in_one_call),
        cmocka_unit_test(automatic_extra_ray_distance_follows_foot_height),
        cmocka_unit_test(knee_hint_is_toe_contact_plus_calf_plus_offset),
        cmocka_unit_test(debug_rays_report_kind_colour_and_end_points),
        cmocka_unit_test(failing_callback_changes_nothing),
        cmocka_unit_test(plant_blend_weight_starts_and_ramps),
        cmocka_unit_test(retuning_a_limb_keeps_its_run_time_state),
        cmocka_unit_test(defaults_match_the_original_asset),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

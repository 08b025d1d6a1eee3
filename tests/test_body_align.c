/* Body alignment (mfp.h, "Body alignment" above mfp_pelvis_def; mfp_frame_output.body_rotation):
   a quadruped on the reference ground turns its body to the ground under its paws, at most
   align_speed a second and at most align_limit from upright, and stays upright with fewer than
   three limbs on the ground. Every expectation is the geometry of the slope, worked out here in
   double: the shortest rotation from the limbs' up onto the ground's normal. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "double_quat.h"
#include "ground_scene.h"
#include "mfp.h"
#include "quadruped_pose.h"
#include "test_scene.h"

static const int32_t ALL[4] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_LEFT_HAND, MFP_LIMB_RIGHT_HAND};
static const dvec UP = {0, 1, 0};
/* An output quaternion's angle is within 2 * 2^-16 radians of its unrounded value (each
   component rounded to 2^-16; 0.0017 degrees); a turn between two outputs, twice that. */
#define QUAT_TOL (2 * ULP * 180 / PI)
#define TURN_TOL (2 * QUAT_TOL)
/* The library measures each step between the rotations as output (in Q30) and never lets one
   exceed the largest turn: only double's own rounding is allowed over it. */
#define NEVER_OVER 1e-7
/* Long enough to settle any turn here at the default 90 deg/s. */
#define SETTLE_STEPS 60

/* The header's largest turn a step, in degrees: 4 atan(a / 4), a = align_speed * dt in radians. */
static double largest_turn(double speed, mfp_fixed dt) {
    const double a = speed * dbl(dt) * PI / 180;
    return 4 * atan(a / 4) * 180 / PI;
}

static dquat body_of(const mfp_frame_output *o) { return dquat_of(o->body_rotation); }

static void assert_identity(mfp_quat q) {
    assert_int_equal(q.x, 0);
    assert_int_equal(q.y, 0);
    assert_int_equal(q.z, 0);
    assert_int_equal(q.w, MFP_FIXED_ONE);
}

/* b turns about `axis` (within ANGLE_TOL degrees, same sense). */
static void assert_axis(dquat b, dvec axis) {
    const double a[3] = {dquat_axis(b).x, dquat_axis(b).y, dquat_axis(b).z}, e[3] = {axis.x, axis.y, axis.z};
    assert_near(angle_between_deg(a, e), 0, ANGLE_TOL);
}

/* b turns `angle` degrees (within tol) about `axis`. */
static void assert_turn_about(dquat b, double angle, double tol, dvec axis) {
    assert_near(dquat_angle_deg(b), angle, tol);
    assert_axis(b, axis);
}

/* b is `expected` within ANGLE_TOL degrees. */
static void assert_body_is(dquat b, dquat expected) { assert_near(dquat_turn_deg(expected, b), 0, ANGLE_TOL); }

/* The quadruped (its first `count` limbs) on the plane through the origin with normal n, facing
   yaw, with that pelvis; its pose at 60 Hz. */
static mfp_frame_input open_quadruped(ground_scene *s, int count, dvec n, double yaw, mfp_pelvis_def pelvis) {
    ground_scene_open_on_plane(s, ALL, count, NULL, n, pelvis);
    return quadruped_on(n, yaw, DT);
}

/* The quadruped's body after SETTLE_STEPS on that plane, facing yaw. */
static dquat settled_body(dvec n, double yaw, mfp_pelvis_def pelvis) {
    ground_scene s;
    const mfp_frame_input in = open_quadruped(&s, 4, n, yaw, pelvis);
    const mfp_frame_output out = step_character_n(s.ch, &in, SETTLE_STEPS);
    for (int l = 0; l < 4; ++l) assert_true(out.limbs[l].flags & MFP_FLAG_GROUNDED);
    ground_scene_close(&s);
    return body_of(&out);
}

/* ------------------------------------------------------------- the target */

/* Across a 15 degree hill the body pitches 15 degrees about its side axis (nose up: about -side),
   whichever way it faces, and its up becomes the ground's normal. */
static void a_quadruped_across_a_hill_pitches_with_it(void **state) {
    (void)state;
    const double yaws[2] = {0, 30};
    for (int i = 0; i < 2; ++i) {
        const dvec n = slope_normal(yaws[i], 15, 0);
        const dquat b = settled_body(n, yaws[i], aligning_pelvis(90, 30));
        assert_turn_about(b, 15, ANGLE_TOL, dvec_scale(body_side(yaws[i]), -1));
        assert_body_is(b, dquat_between(UP, n));
    }
}

/* On a 10 degree cross slope rising to its side it rolls 10 degrees about its forward axis. */
static void a_quadruped_on_a_cross_slope_rolls_with_it(void **state) {
    (void)state;
    const double yaws[2] = {0, -50};
    for (int i = 0; i < 2; ++i) {
        const dvec n = slope_normal(yaws[i], 0, 10);
        const dquat b = settled_body(n, yaws[i], aligning_pelvis(90, 30));
        assert_turn_about(b, 10, ANGLE_TOL, body_forward(yaws[i]));
        assert_body_is(b, dquat_between(UP, n));
    }
}

/* On a slope rising 15 degrees ahead and 10 to the side it pitches and rolls at once: the body's
   up is the ground's normal, by the shortest rotation (its angle acos(n . up), its axis up x n).
   That rotation also yaws a little, so the body's forward rises 14.78 degrees and its side 9.67
   (worked out here from it), not 15 and 10. */
static void a_quadruped_on_a_diagonal_slope_pitches_and_rolls(void **state) {
    (void)state;
    const dvec n = slope_normal(20, 15, 10);
    const dquat b = settled_body(n, 20, aligning_pelvis(90, 30)), shortest = dquat_between(UP, n);
    assert_turn_about(b, acos(dvec_dot(n, UP)) * 180 / PI, ANGLE_TOL, dvec_unit(dvec_cross(UP, n)));
    const dvec body_up = dquat_rotate(b, UP);
    const double got[3] = {body_up.x, body_up.y, body_up.z}, want[3] = {n.x, n.y, n.z};
    assert_near(angle_between_deg(got, want), 0, ANGLE_TOL);
    const dvec axes[2] = {body_forward(20), body_side(20)};
    const double rises[2] = {14.78, 9.67};
    for (int i = 0; i < 2; ++i) {
        assert_near(asin(dquat_rotate(shortest, axes[i]).y) * 180 / PI, rises[i], 0.005);
        assert_near(asin(dquat_rotate(b, axes[i]).y) * 180 / PI, rises[i], ANGLE_TOL);
    }
}

/* On ground that is not one plane the normal comes from the mean contacts: level ground with the
   right hand on a 6 cm block. H, F, L and R are worked out here from the contacts under the FK
   ankles, N = (H - F) x (L - R) on the up side. */
static void on_uneven_ground_the_normal_comes_from_the_mean_contacts(void **state) {
    (void)state;
    ground_scene s;
    const mfp_frame_input in = open_quadruped(&s, 4, UP, 0, aligning_pelvis(90, 30));
    const dvec hand = dvec_of(in.limbs[MFP_LIMB_RIGHT_HAND].foot_position);
    const mfp_quat unturned = {0, 0, 0, MFP_FIXED_ONE};
    assert_int_equal(mfp_ground_add_box(s.ground, v3(hand.x, 0.03, hand.z), v3(0.1, 0.03, 0.1), unturned, 0), MFP_OK);
    dvec contact[4];
    for (int l = 0; l < 4; ++l) {
        contact[l] = dvec_of(in.limbs[l].foot_position);
        contact[l].y = l == MFP_LIMB_RIGHT_HAND ? 0.06 : 0;
    }
    const dvec hands = dvec_scale(dvec_add(contact[2], contact[3]), 0.5);
    const dvec feet = dvec_scale(dvec_add(contact[0], contact[1]), 0.5);
    const dvec left = dvec_scale(dvec_add(contact[0], contact[2]), 0.5);
    const dvec right = dvec_scale(dvec_add(contact[1], contact[3]), 0.5);
    dvec n = dvec_unit(dvec_cross(dvec_sub(hands, feet), dvec_sub(left, right)));
    if (n.y < 0) n = dvec_scale(n, -1);
    const mfp_frame_output out = step_character_n(s.ch, &in, SETTLE_STEPS);
    assert_near(dvec_of(out.limbs[MFP_LIMB_RIGHT_HAND].contact_point).y, 0.06, ULP);
    assert_body_is(body_of(&out), dquat_between(UP, n));
    assert_true(dquat_angle_deg(body_of(&out)) > 5); /* it did turn */
    ground_scene_close(&s);
}

/* ------------------------------------------------------------ the turn rate */

/* At 60 Hz and 90 deg/s onto the slope (pitch, roll) facing yaw: each step turns by at most
   4 atan(a / 4) <= align_speed * dt as output (the header's "never longer"), and the turn so far
   is within 0.1% of align_speed * the time (each step is up to 0.2% short, 0.06% on average),
   about up x n, until the body is within a step of the target;
   then it snaps to it and the output stays the same, bit for bit. */
static void assert_turns_at_align_speed(double yaw, double pitch, double roll) {
    ground_scene s;
    const dvec n = slope_normal(yaw, pitch, roll);
    const mfp_frame_input in = open_quadruped(&s, 4, n, yaw, aligning_pelvis(90, 30));
    const double a = 90 * dbl(in.dt), turn = largest_turn(90, in.dt);
    const double target = acos(dvec_dot(UP, n)) * 180 / PI;
    const dvec axis = dvec_unit(dvec_cross(UP, n));
    dquat before = dquat_identity();
    for (int k = 1; target - (k - 1) * turn > turn + 0.05; ++k) { /* still more than a step to go */
        const mfp_frame_output out = step_character(s.ch, &in);
        const dquat b = body_of(&out);
        assert_true(dquat_turn_deg(before, b) <= turn + NEVER_OVER);
        assert_near(dquat_angle_deg(b), k * a, 0.001 * k * a + QUAT_TOL);
        if (dquat_angle_deg(b) > 5) assert_axis(b, axis); /* the angle is checked just above */
        before = b;
    }
    const mfp_frame_output snapped = step_character(s.ch, &in);
    assert_true(dquat_turn_deg(before, body_of(&snapped)) <= turn + NEVER_OVER);
    assert_body_is(body_of(&snapped), dquat_between(UP, n));
    for (int i = 0; i < 30; ++i) {
        const mfp_frame_output out = step_character(s.ch, &in);
        assert_memory_equal(&out.body_rotation, &snapped.body_rotation, sizeof out.body_rotation);
    }
    ground_scene_close(&s);
}

/* A 16 degree hill: 10 steps of 1.5 degrees about the side axis, then the last degree. */
static void turning_at_60_hz_keeps_to_align_speed(void **state) {
    (void)state;
    assert_turns_at_align_speed(0, 16, 0);
}

/* The same about an axis off the coordinate axes (about 25 degrees to turn). */
static void turning_about_a_slanted_axis_keeps_to_align_speed(void **state) {
    (void)state;
    assert_turns_at_align_speed(21, 16, -20);
}

/* Steps of 1/60 s and bigger ones (0.1, 0.25, 0.5 and 1 s) at 20 deg/s onto a 28 degree hill:
   each step turns by exactly the largest turn 4 atan(a / 4) <= a while the target is farther,
   then snaps onto it. */
static void bigger_steps_turn_by_at_most_align_speed_dt(void **state) {
    (void)state;
    ground_scene s;
    const dvec n = slope_normal(0, 28, 0);
    ground_scene_open_on_plane(&s, ALL, 4, NULL, n, aligning_pelvis(20, 30));
    const dquat target = dquat_between(UP, n);
    const double dts[] = {DT, DT, DT, 0.1, 0.25, DT, 0.5, 1.0, DT};
    const int count = (int)(sizeof dts / sizeof dts[0]);
    dquat before = dquat_identity();
    int snaps = 0;
    for (int i = 0; i < count; ++i) {
        const mfp_frame_input in = quadruped_on(n, 0, dts[i]);
        const mfp_frame_output out = step_character(s.ch, &in);
        const dquat b = body_of(&out);
        const double turned = dquat_turn_deg(before, b), largest = largest_turn(20, in.dt);
        assert_true(turned <= largest + NEVER_OVER);
        if (dquat_turn_deg(before, target) > largest + ANGLE_TOL) {
            assert_near(turned, largest, TURN_TOL);
        } else {
            assert_body_is(b, target);
            snaps++;
        }
        before = b;
    }
    assert_int_equal(snaps, 2); /* the 1 s step reaches the target (20 degrees, 9.7 to go), then it holds */
    ground_scene_close(&s);
}

/* --------------------------------------------------------------- the limit */

/* A 40 degree hill with align_limit 30: 30 degrees about the side axis, within 0.01. Limit 0:
   exactly upright. */
static void the_angle_is_held_to_align_limit(void **state) {
    (void)state;
    const dvec n = slope_normal(0, 40, 0);
    assert_turn_about(settled_body(n, 0, aligning_pelvis(90, 30)), 30, 0.01, dvec_make(-1, 0, 0));
    assert_turn_about(settled_body(n, 0, aligning_pelvis(90, 12.5)), 12.5, 0.01, dvec_make(-1, 0, 0));

    ground_scene s;
    const mfp_frame_input in = open_quadruped(&s, 4, n, 0, aligning_pelvis(90, 0));
    for (int i = 0; i < SETTLE_STEPS; ++i) assert_identity(step_character(s.ch, &in).body_rotation);
    ground_scene_close(&s);
}

/* ------------------------------------------- too few limbs on the ground */

/* From where it stands, with the target now the identity, the body turns back by the largest
   turn a step while more than a step away, then is exactly upright and stays so. Returns how
   many steps it turned before the last. */
static int turns_back_upright(mfp_character *ch, const mfp_frame_input *in, dquat from) {
    const double turn = largest_turn(90, in->dt);
    int steps = 0;
    for (; dquat_angle_deg(from) > turn + ANGLE_TOL; ++steps) {
        const mfp_frame_output out = step_character(ch, in);
        assert_near(dquat_angle_deg(from) - dquat_angle_deg(body_of(&out)), turn, TURN_TOL);
        from = body_of(&out);
    }
    for (int i = 0; i < 10; ++i) assert_identity(step_character(ch, in).body_rotation);
    return steps;
}

/* A biped on a 15 degree hill: two grounded limbs, so the body stays exactly upright. */
static void a_biped_stays_upright(void **state) {
    (void)state;
    ground_scene s;
    const dvec n = slope_normal(0, 15, 0);
    const mfp_frame_input in = open_quadruped(&s, 2, n, 0, aligning_pelvis(90, 30));
    for (int i = 0; i < SETTLE_STEPS; ++i) {
        const mfp_frame_output out = step_character(s.ch, &in);
        assert_true(out.limbs[0].flags & out.limbs[1].flags & MFP_FLAG_GROUNDED);
        assert_identity(out.body_rotation);
    }
    ground_scene_close(&s);
}

/* The 16 degree hill in two patches, the hands on the front one; when it drops 4 m away the
   hands are over a hole (no grounded hand: no H), and the body turns back upright at
   align_speed. */
static void hands_over_a_hole_turn_the_body_back_upright(void **state) {
    (void)state;
    ground_scene s;
    const dvec n = slope_normal(0, 16, 0);
    ground_scene_open(&s, ALL, 4, NULL);
    ground_scene_add_patch(&s, n, -1, 0.1);
    const int32_t front = ground_scene_add_patch(&s, n, 0.1, 1.2);
    const mfp_pelvis_def pelvis = aligning_pelvis(90, 30);
    set_pelvis_def(s.ch, &pelvis);
    const mfp_frame_input in = quadruped_on(n, 0, DT);
    const mfp_frame_output settled = step_character_n(s.ch, &in, SETTLE_STEPS);
    assert_turn_about(body_of(&settled), 16, ANGLE_TOL, dvec_make(-1, 0, 0));

    assert_int_equal(mfp_ground_move_shape(s.ground, front, v3(0, -4, 0)), MFP_OK);
    const mfp_frame_output over_hole = step_character(s.ch, &in);
    for (int l = 0; l < 4; ++l) assert_int_equal(!!(over_hole.limbs[l].flags & MFP_FLAG_GROUNDED), l < 2);
    assert_near(dquat_angle_deg(body_of(&settled)) - dquat_angle_deg(body_of(&over_hole)),
                largest_turn(90, in.dt), TURN_TOL);
    assert_int_equal(turns_back_upright(s.ch, &in, body_of(&over_hole)), 9); /* 16 = 10 x 1.5 + 1 */
    ground_scene_close(&s);
}

/* Two limbs switched off (a foot and the opposite hand) on a 16 degree hill: two grounded, so
   upright again. */
static void two_inactive_limbs_turn_the_body_back_upright(void **state) {
    (void)state;
    ground_scene s;
    const dvec n = slope_normal(0, 16, 0);
    const mfp_frame_input in = open_quadruped(&s, 4, n, 0, aligning_pelvis(90, 30));
    const mfp_frame_output settled = step_character_n(s.ch, &in, SETTLE_STEPS);
    assert_turn_about(body_of(&settled), 16, ANGLE_TOL, dvec_make(-1, 0, 0));
    assert_int_equal(mfp_set_limb_active(s.ch, MFP_LIMB_LEFT_FOOT, 0), MFP_OK);
    assert_int_equal(mfp_set_limb_active(s.ch, MFP_LIMB_RIGHT_HAND, 0), MFP_OK);
    assert_int_equal(turns_back_upright(s.ch, &in, body_of(&settled)), 10);
    ground_scene_close(&s);
}

/* Three grounded limbs are enough: with the right hand off, H is the left hand alone, R the right
   foot alone, and all three contacts are on the hill, so its normal is still the target. */
static void three_grounded_limbs_still_align(void **state) {
    (void)state;
    ground_scene s;
    const dvec n = slope_normal(10, 15, 5);
    const mfp_frame_input in = open_quadruped(&s, 4, n, 10, aligning_pelvis(90, 30));
    assert_int_equal(mfp_set_limb_active(s.ch, MFP_LIMB_RIGHT_HAND, 0), MFP_OK);
    const mfp_frame_output out = step_character_n(s.ch, &in, SETTLE_STEPS);
    assert_false(out.limbs[MFP_LIMB_RIGHT_HAND].flags & MFP_FLAG_GROUNDED);
    assert_body_is(body_of(&out), dquat_between(UP, n));
    ground_scene_close(&s);
}

/* Paws in one line up a hill (slope 1/4, every contact exact in Q16.16): (H - F) x (L - R) is
   zero, so the target is the identity. */
static void paws_in_a_line_keep_the_body_upright(void **state) {
    (void)state;
    ground_scene s;
    const dvec n = dvec_make(0, 4, -1); /* y = z / 4 */
    mfp_frame_input in = open_quadruped(&s, 4, n, 0, aligning_pelvis(90, 30));
    const double zs[4] = {-0.5, -0.25, 0.5, 0.75};
    for (int l = 0; l < 4; ++l) set_paw(&in, l, n, 0, zs[l], body_forward(0));
    for (int i = 0; i < SETTLE_STEPS; ++i) {
        const mfp_frame_output out = step_character(s.ch, &in);
        for (int l = 0; l < 4; ++l) assert_true(out.limbs[l].flags & MFP_FLAG_GROUNDED);
        assert_identity(out.body_rotation);
    }
    ground_scene_close(&s);
}

/* align_body 0 (the default) on the hill: exactly the identity; switched off in the middle of a
   turn: the identity at once. */
static void align_body_off_is_exactly_the_identity(void **state) {
    (void)state;
    ground_scene s;
    const dvec n = slope_normal(0, 15, 0);
    mfp_pelvis_def pelvis;
    mfp_pelvis_def_default(&pelvis);
    const mfp_frame_input in = open_quadruped(&s, 4, n, 0, pelvis);
    for (int i = 0; i < SETTLE_STEPS; ++i) assert_identity(step_character(s.ch, &in).body_rotation);

    pelvis.align_body = 1;
    set_pelvis_def(s.ch, &pelvis);
    const mfp_frame_output turning = step_character_n(s.ch, &in, 5);
    assert_near(dquat_angle_deg(body_of(&turning)), 5 * largest_turn(90, in.dt), 5 * TURN_TOL);
    pelvis.align_body = 0;
    set_pelvis_def(s.ch, &pelvis);
    assert_identity(step_character(s.ch, &in).body_rotation);
    ground_scene_close(&s);
}

/* ------------------------------------------------------------- the climber */

static void tune_climber(mfp_limb_def *d) {
    d->up = v3(-1, 0, 0); /* out of the nominal wall x = 1, which faces -x */
    d->forward = v3(0, 1, 0);
}

/* Hands above, feet below, each FK ankle 0.09 m out from the wall through (1, 1.2, 0) with the
   given normal (facing -x), along -x (the limbs' up). */
static mfp_frame_input climber_on(dvec wall) {
    mfp_frame_input in = test_frame(DT, v3(0, 1, 0), quat_axis_angle(0, 1, 0, 0));
    in.root_position = v3(0.6, 1.2, 0);
    const double ys[4] = {0.8, 0.8, 1.6, 1.6}, zs[4] = {-0.15, 0.15, -0.2, 0.2};
    for (int l = 0; l < 4; ++l) {
        const double x = 1 - (wall.y * (ys[l] - 1.2) + wall.z * zs[l]) / wall.x;
        test_frame_set_limb(&in, l, v3(x - 0.09, ys[l], zs[l]), quat_axis_angle(0, 1, 0, 0));
    }
    return in;
}

/* The wall leans 20 degrees back (about z) or 15 sideways (about y): the body turns from the
   nominal wall's normal (-x, the limbs' up) to the leaning wall's. */
static void a_climber_tilts_with_a_leaning_wall(void **state) {
    (void)state;
    const dvec nominal = {-1, 0, 0};
    const dquat leans[2] = {dquat_of(quat_axis_angle(0, 0, 1, 20)), dquat_of(quat_axis_angle(0, 1, 0, 15))};
    for (int i = 0; i < 2; ++i) {
        const dvec wall = dquat_rotate(leans[i], nominal);
        ground_scene s;
        ground_scene_open(&s, ALL, 4, tune_climber);
        ground_scene_add_plane(&s, dvec_make(1, 1.2, 0), wall);
        const mfp_pelvis_def pelvis = aligning_pelvis(90, 30);
        set_pelvis_def(s.ch, &pelvis);
        const mfp_frame_input in = climber_on(wall);
        const mfp_frame_output out = step_character_n(s.ch, &in, SETTLE_STEPS);
        for (int l = 0; l < 4; ++l) assert_true(out.limbs[l].flags & MFP_FLAG_GROUNDED);
        assert_body_is(body_of(&out), dquat_between(nominal, wall));
        assert_near(dquat_angle_deg(body_of(&out)), i == 0 ? 20 : 15, ANGLE_TOL);
        ground_scene_close(&s);
    }
}

/* ---------------------------------------------------------------- rollback */

/* Saved 4 steps into a 15 degree turn and loaded into a fresh character (and back into the first
   after it went on): both continue as the first did, outputs and state hashes bit for bit. */
static void a_state_saved_mid_turn_continues_bit_for_bit(void **state) {
    (void)state;
    ground_scene s;
    const dvec n = slope_normal(0, 15, 0);
    const mfp_frame_input in = open_quadruped(&s, 4, n, 0, aligning_pelvis(90, 30));
    const mfp_frame_output mid = step_character_n(s.ch, &in, 4);
    assert_near(dquat_angle_deg(body_of(&mid)), 4 * largest_turn(90, in.dt), 4 * TURN_TOL);
    uint8_t saved[MFP_STATE_MAX_SIZE];
    size_t size = 0;
    assert_int_equal(mfp_save_state(s.ch, saved, sizeof saved, &size), MFP_OK);

    enum { AFTER = 12 };
    mfp_frame_output expected[AFTER];
    uint64_t hashes[AFTER];
    for (int i = 0; i < AFTER; ++i) expected[i] = step_character(s.ch, &in), hashes[i] = hash_of(s.ch);
    assert_true(dquat_angle_deg(body_of(&expected[AFTER - 1])) > 14.9); /* it went on turning */

    mfp_character *fresh = test_character(s.ctx, ALL, 4, NULL);
    assert_non_null(fresh);
    assert_int_equal(mfp_load_state(fresh, saved, size), MFP_OK);
    assert_int_equal(mfp_load_state(s.ch, saved, size), MFP_OK);
    assert_true(hash_of(fresh) == hash_of(s.ch));
    mfp_character *both[2] = {fresh, s.ch};
    for (int c = 0; c < 2; ++c)
        for (int i = 0; i < AFTER; ++i) {
            const mfp_frame_output out = step_character(both[c], &in);
            assert_memory_equal(&out, &expected[i], sizeof out);
            assert_true(hash_of(both[c]) == hashes[i]);
        }
    ground_scene_close(&s);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_quadruped_across_a_hill_pitches_with_it),
        cmocka_unit_test(a_quadruped_on_a_cross_slope_rolls_with_it),
        cmocka_unit_test(a_quadruped_on_a_diagonal_slope_pitches_and_rolls),
        cmocka_unit_test(on_uneven_ground_the_normal_comes_from_the_mean_contacts),
        cmocka_unit_test(turning_at_60_hz_keeps_to_align_speed),
        cmocka_unit_test(turning_about_a_slanted_axis_keeps_to_align_speed),
        cmocka_unit_test(bigger_steps_turn_by_at_most_align_speed_dt),
        cmocka_unit_test(the_angle_is_held_to_align_limit),
        cmocka_unit_test(a_biped_stays_upright),
        cmocka_unit_test(hands_over_a_hole_turn_the_body_back_upright),
        cmocka_unit_test(two_inactive_limbs_turn_the_body_back_upright),
        cmocka_unit_test(three_grounded_limbs_still_align),
        cmocka_unit_test(paws_in_a_line_keep_the_body_upright),
        cmocka_unit_test(align_body_off_is_exactly_the_identity),
        cmocka_unit_test(a_climber_tilts_with_a_leaning_wall),
        cmocka_unit_test(a_state_saved_mid_turn_continues_bit_for_bit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

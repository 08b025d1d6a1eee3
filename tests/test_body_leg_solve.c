/* The leg solve carried by the body (mfp.h, "The leg solve in a step" and "Body alignment"): with
   solve_leg and align_body, each leg is mfp_solve_two_bone's solve of its FK chain turned by
   body_rotation about the root (and, for feet, moved by the pelvis offset), and the pelvis itself
   measures the turned hips. The turn is worked out here in double from the output rotation; the
   pelvis from the slope's geometry. */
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
#include "pelvis_geometry.h"
#include "quadruped_pose.h"
#include "test_scene.h"

static const int32_t ALL[4] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_LEFT_HAND, MFP_LIMB_RIGHT_HAND};
static const dvec UP = {0, 1, 0};
static const dvec ORIGIN = {0, 0, 0};
/* The library turns the chain in Q16.16, the test in double: the solves' inputs differ by a
   rounding or two, their knees and ankles by a few 2^-16 m. */
#define SOLVE_TOL 0.0001
#define ROTATION_TOL 0.02 /* degrees: the same difference over a 0.5 m bone */
#define HALF_MM 0.0005

static void tune_solve(mfp_limb_def *d) { d->solve_leg = 1; }

/* p turned by b about root, then moved by shift. */
static dvec carried(dquat b, dvec root, mfp_vec3 p, dvec shift) {
    return dvec_add(dvec_add(root, dquat_rotate(b, dvec_sub(dvec_of(p), root))), shift);
}

static void assert_dvec_near(dvec got, dvec want, double tol) {
    assert_near(got.x, want.x, tol);
    assert_near(got.y, want.y, tol);
    assert_near(got.z, want.z, tol);
}

/* Limb l's output is the two-bone solve of its FK chain carried by the body: knee and ankle, the
   rotations (the solve's deltas times body_rotation), the bone lengths. */
static void assert_leg_is_the_carried_solve(const mfp_frame_input *in, const mfp_frame_output *out, int l) {
    const mfp_limb_pose *pose = &in->limbs[l];
    const mfp_limb_output *o = &out->limbs[l];
    const dquat b = dquat_of(out->body_rotation);
    const dvec root = dvec_of(in->root_position);
    const dvec shift = l < 2 ? dvec_of(out->pelvis_offset) : ORIGIN; /* a hand's chain is not offset */
    const dvec hip = carried(b, root, pose->hip_position, shift);
    const dvec knee = carried(b, root, pose->knee_position, shift);
    const dvec ankle = carried(b, root, pose->foot_position, shift);
    const double w = dbl(o->ik_weight);
    const dvec hint = dvec_add(knee, dvec_scale(dvec_sub(dvec_of(o->hint_position), knee), w));
    mfp_two_bone_input solve_in = {dvec_fixed(hip), dvec_fixed(knee), dvec_fixed(ankle), o->ik_position,
                                   dvec_fixed(hint), 0};
    mfp_two_bone_output solved;
    assert_int_equal(mfp_solve_two_bone(&solve_in, &solved), MFP_OK);

    const dvec fk_thigh = dvec_sub(dvec_of(pose->knee_position), dvec_of(pose->hip_position));
    const dvec fk_calf = dvec_sub(dvec_of(pose->foot_position), dvec_of(pose->knee_position));
    const dvec knee_out = dvec_of(o->knee_solved);
    const dvec ankle_out = dvec_add(knee_out, dquat_rotate(dquat_of(o->calf_rotation), fk_calf));
    assert_dvec_near(knee_out, dvec_of(solved.knee), SOLVE_TOL);
    assert_dvec_near(ankle_out, dvec_of(solved.ankle), SOLVE_TOL);
    assert_dvec_near(dvec_add(hip, dquat_rotate(dquat_of(o->thigh_rotation), fk_thigh)), knee_out, SOLVE_TOL);
    assert_near(dvec_length(dvec_sub(knee_out, hip)), dvec_length(fk_thigh), SOLVE_TOL);
    assert_near(dvec_length(dvec_sub(ankle_out, knee_out)), dvec_length(fk_calf), SOLVE_TOL);
    assert_near(dquat_turn_deg(dquat_mul(dquat_of(solved.upper_rotation), b), dquat_of(o->thigh_rotation)), 0,
                ROTATION_TOL);
    assert_near(dquat_turn_deg(dquat_mul(dquat_of(solved.lower_rotation), b), dquat_of(o->calf_rotation)), 0,
                ROTATION_TOL);
    assert_true(o->flags & MFP_FLAG_REACHED);
    assert_dvec_near(ankle_out, dvec_of(o->ik_position), 0.001);
}

/* On a 15 degree hill the body pitches nose up: the rear hips drop about 0.11 m and their legs
   (0.79 m unturned) get shorter than min_leg_length 0.7, so the pelvis rises by the exact amount
   for the turned hips; each leg is then the two-bone solve of its carried chain. */
static void the_solved_legs_are_the_two_bone_solve_of_the_carried_chain(void **state) {
    (void)state;
    ground_scene s;
    const dvec n = slope_normal(0, 15, 0);
    mfp_pelvis_def pelvis = aligning_pelvis(90, 30);
    pelvis.adjust_vertically = 1;
    pelvis.min_leg_length = fx(0.7);
    ground_scene_open_on_plane(&s, ALL, 4, tune_solve, n, pelvis);
    const mfp_frame_input in = quadruped_on(n, 0, DT);
    const mfp_frame_output out = step_character_n(s.ch, &in, 90);

    /* The body, from the slope: its up onto the ground's normal. */
    const dquat body = dquat_between(UP, n);
    assert_near(dquat_turn_deg(body, dquat_of(out.body_rotation)), 0, ANGLE_TOL);
    /* The pelvis, from the turned hips and the feet's targets (contact + up * foot_height). */
    double raise = 0;
    for (int l = 0; l < 2; ++l) {
        const dvec hip = carried(body, dvec_of(in.root_position), in.limbs[l].hip_position, ORIGIN);
        const dvec fk = dvec_of(in.limbs[l].foot_position);
        const dvec target = {fk.x, plane_height(n, fk.x, fk.z) + 0.1, fk.z};
        const double s_leg = offset_for_leg_length(dvec_sub(hip, target), UP, 0.7);
        if (-s_leg > raise) raise = -s_leg;
    }
    assert_true(raise > 0.01);
    assert_dvec_near(dvec_of(out.pelvis_offset), dvec_make(0, raise, 0), HALF_MM);

    for (int l = 0; l < 4; ++l) {
        assert_int_equal(out.limbs[l].ik_weight, MFP_FIXED_ONE);
        assert_leg_is_the_carried_solve(&in, &out, l);
    }
    ground_scene_close(&s);
}

/* Also while the body turns (each step of the first 10) and the limbs fade in. */
static void the_legs_follow_the_body_while_it_turns(void **state) {
    (void)state;
    ground_scene s;
    const dvec n = slope_normal(30, 12, -8);
    ground_scene_open_on_plane(&s, ALL, 4, tune_solve, n, aligning_pelvis(60, 30));
    const mfp_frame_input in = quadruped_on(n, 30, DT);
    for (int i = 0; i < 15; ++i) {
        const mfp_frame_output out = step_character(s.ch, &in);
        assert_true(dquat_angle_deg(dquat_of(out.body_rotation)) > 0);
        for (int l = 0; l < 4; ++l) assert_leg_is_the_carried_solve(&in, &out, l);
    }
    ground_scene_close(&s);
}

/* On level ground the target is exactly the identity, so align_body changes no output, bit for
   bit (the pelvis raising the feet too): the 1.x solve. */
static void on_level_ground_align_body_changes_no_output(void **state) {
    (void)state;
    ground_scene s;
    mfp_pelvis_def pelvis = aligning_pelvis(90, 30);
    pelvis.adjust_vertically = 1;
    pelvis.min_leg_length = fx(0.85); /* the legs are 0.79: the pelvis rises 6 cm */
    ground_scene_open_on_plane(&s, ALL, 4, tune_solve, UP, pelvis);
    mfp_character *upright = test_character(s.ctx, ALL, 4, tune_solve);
    assert_non_null(upright);
    pelvis.align_body = 0;
    set_pelvis_def(upright, &pelvis);
    const mfp_frame_input in = quadruped_on(UP, 0, DT);
    mfp_frame_output aligned = test_output();
    for (int i = 0; i < 40; ++i) {
        aligned = step_character(s.ch, &in);
        const mfp_frame_output plain = step_character(upright, &in);
        assert_memory_equal(&aligned, &plain, sizeof aligned);
    }
    assert_near(dbl(aligned.pelvis_offset.y), 0.06, HALF_MM);
    assert_int_equal(aligned.body_rotation.w, MFP_FIXED_ONE);
    ground_scene_close(&s);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_solved_legs_are_the_two_bone_solve_of_the_carried_chain),
        cmocka_unit_test(the_legs_follow_the_body_while_it_turns),
        cmocka_unit_test(on_level_ground_align_body_changes_no_output),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

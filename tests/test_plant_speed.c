/* disable_plant_speed (docs/DESIGN.md, "Planting"): a plant also ends when the FK ankle moves
   faster than the set speed in the plane normal to up; movement along up does not count. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <cmocka.h>

#include "mfp.h"
#include "test_scene.h"

static const int32_t LEFT[1] = {MFP_LIMB_LEFT_FOOT};

static double g_speed;
static void tune(mfp_limb_def *d) {
    d->disable_plant_speed = fx(g_speed);
    d->disable_plant_distance = fx(10); /* so only the speed can release it here */
}

/* The step at which a settled, planted foot is released once the animation moves it at `speed`
   m/s along the direction (dx, dy, dz); -1 if it stays planted for 30 steps. */
static int released_at(double limit, double speed, double dx, double dy, double dz) {
    g_speed = limit;
    scene s;
    scene_open_on_floor(&s, LEFT, 1, tune);
    mfp_frame_input in = standing_at(0, 0.1, 1.0);
    mfp_frame_output out = settle(&s, &in);
    assert_true(out.limbs[0].flags & MFP_FLAG_PLANTED);
    int released = -1;
    for (int k = 1; k <= 30 && released < 0; ++k) {
        const double d = speed * DT * k;
        in = standing_at(dx * d, 0.1 + dy * d, 1.0 + dz * d);
        out = step(&s, &in);
        if (!(out.limbs[0].flags & MFP_FLAG_PLANTED)) released = k;
    }
    scene_close(&s);
    return released;
}

static void a_fast_foot_releases_its_plant_at_once(void **state) {
    (void)state;
    assert_int_equal(released_at(1.5, 2.0, 0, 0, 1), 1);
    assert_int_equal(released_at(1.5, 2.0, 0.6, 0, 0.8), 1); /* any direction across the ground */
}

static void a_slow_foot_keeps_it(void **state) {
    (void)state;
    assert_int_equal(released_at(1.5, 1.0, 0, 0, 1), -1);
    assert_int_equal(released_at(1.5, 1.4, 1, 0, 0), -1);
}

/* Up and down (a foot pressing into the floor, or lifting) is not a speed across the ground: the
   ankle sinking 5 cm in one step (3 m/s) keeps its plant. */
static void motion_along_up_does_not_count(void **state) {
    (void)state;
    g_speed = 1.5;
    scene s;
    scene_open_on_floor(&s, LEFT, 1, tune);
    mfp_frame_input in = standing_at(0, 0.1, 1.0);
    settle(&s, &in);
    in = standing_at(0, 0.05, 1.0); /* 3 m/s down for one step */
    mfp_frame_output out = step(&s, &in);
    assert_true(out.limbs[0].flags & MFP_FLAG_PLANTED);
    scene_close(&s);
}

/* The foot the animation swings away, then sets down again on the same stance: it lets go while
   fast (no wait for lift-off, unlike a release by distance) and plants again, where it is, once
   it is slower. A foot that is still sliding fast when it touches down does not plant until it
   slows. Frame by frame: 10 steps at 2 m/s, then 10 still. */
static void a_foot_plants_again_once_it_slows(void **state) {
    (void)state;
    g_speed = 1.5;
    scene s;
    scene_open_on_floor(&s, LEFT, 1, tune);
    double z = 1.0;
    mfp_frame_input in = standing_at(0, 0.1, z);
    /* Touching down while sliding fast: grounded from the first step, but no plant. */
    for (int k = 0; k < 10; ++k) {
        z += 2.0 * DT;
        in = standing_at(0, 0.1, z);
        const mfp_limb_output o = step(&s, &in).limbs[0];
        assert_true(o.flags & MFP_FLAG_GROUNDED);
        if (k > 0) assert_false(o.flags & MFP_FLAG_PLANTED); /* the first step knows no speed yet */
    }
    /* Still: it plants at once, where the foot is now. */
    mfp_frame_output out = step(&s, &in);
    assert_true(out.limbs[0].flags & MFP_FLAG_PLANTED);
    assert_near(dbl(out.limbs[0].contact_point.z), z, 2 * ULP);
    scene_close(&s);
}

/* Off (0, the default), no speed releases it. */
static void off_it_never_releases(void **state) {
    (void)state;
    assert_int_equal(released_at(0, 10.0, 0, 0, 1), -1);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_fast_foot_releases_its_plant_at_once),
        cmocka_unit_test(a_slow_foot_keeps_it),
        cmocka_unit_test(motion_along_up_does_not_count),
        cmocka_unit_test(a_foot_plants_again_once_it_slows),
        cmocka_unit_test(off_it_never_releases),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

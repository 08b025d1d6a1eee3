/* height_smoothing_time and rotation_smoothing_time (docs/DESIGN.md, "Smoothing"): a foot whose
   ground jumps eases to it by min(1, dt / T) of the way each step, and still settles on it.
   Expectations come from that geometric series and the scene's planes. */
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
#define MM 0.001
#define RISE 0.15 /* a stair's rise */

static double g_height_time, g_rotation_time;
static int g_plant;
static void tune(mfp_limb_def *d) {
    d->height_smoothing_time = fx(g_height_time);
    d->rotation_smoothing_time = fx(g_rotation_time);
    d->plant_foot = g_plant;
}

static void open_on_floor(scene *s, double height_time, double rotation_time, int plant) {
    g_height_time = height_time, g_rotation_time = rotation_time, g_plant = plant;
    scene_open_on_floor(s, LEFT, 1, tune);
}

/* The fraction of the way closed per step: dt / T as the library's Q16.16 division gives it
   (to within its rounding, far below the tolerances here). */
static double fraction_per_step(double time) { return DT / time; }

/* The floor under a settled foot rises 15 cm at once. Unsmoothed, the ankle jumps all of it in
   one step; smoothed over 0.1 s it closes 1/6 of what is left each step (the series
   0.25 - 0.15 (5/6)^k), so no step moves it more than a sixth of the rise, and it settles within
   1 mm of foot_height above the new floor. Planted or not. */
static void a_rising_floor_eases_in_and_settles(void **state) {
    (void)state;
    for (int plant = 0; plant < 2; ++plant) {
        scene s;
        open_on_floor(&s, 0.1, 0, plant);
        mfp_frame_input in = standing_at(0, 0.1, 1.0);
        mfp_frame_output out = settle(&s, &in);
        assert_near(dbl(out.limbs[0].ik_position.y), 0.1, 2 * ULP);
        s.world.planes[0].point[1] = RISE;
        const double f = fraction_per_step(0.1);
        double last = 0.1;
        for (int k = 1; k <= 60; ++k) {
            out = step(&s, &in);
            const double y = dbl(out.limbs[0].ik_position.y);
            assert_near(y, 0.1 + RISE - RISE * pow(1 - f, k), 0.05 * MM);
            assert_true(y - last <= RISE * f + 0.05 * MM);
            last = y;
            if (k >= 30) assert_near(y, 0.1 + RISE, 1 * MM);
        }
        assert_int_equal(out.limbs[0].ik_weight, MFP_FIXED_ONE);
        scene_close(&s);
    }
}

/* Without smoothing (the default) the same floor pops the ankle the whole rise in one step. */
static void without_smoothing_the_ankle_pops(void **state) {
    (void)state;
    scene s;
    open_on_floor(&s, 0, 0, 0);
    mfp_frame_input in = standing_at(0, 0.1, 1.0);
    settle(&s, &in);
    s.world.planes[0].point[1] = RISE;
    mfp_frame_output out = step(&s, &in);
    assert_near(dbl(out.limbs[0].ik_position.y), 0.1 + RISE, 2 * ULP);
    scene_close(&s);
}

/* Only the height is eased: the animation moving the foot 5 cm forward moves the placed ankle
   5 cm forward in the same step. */
static void the_foot_follows_the_animation_across_the_ground_at_once(void **state) {
    (void)state;
    scene s;
    open_on_floor(&s, 0.1, 0.1, 0);
    mfp_frame_input in = standing_at(0, 0.1, 1.0);
    settle(&s, &in);
    test_frame_set_limb(&in, 0, v3(0, 0.1, 1.05), quat_axis_angle(0, 1, 0, 0));
    mfp_frame_output out = step(&s, &in);
    assert_int_equal(out.limbs[0].ik_position.z, in.limbs[0].foot_position.z);
    assert_near(dbl(out.limbs[0].ik_position.y), 0.1, 2 * ULP);
    scene_close(&s);
}

/* The floor tilts to 20 degrees at once: smoothed over 0.1 s, the pitch turns by about a sixth
   of the way in the first step (a normalised lerp, within a tenth of the step's own size), and
   settles on the slope's pitch within 0.1 degree. */
static void a_tilting_floor_turns_the_foot_gradually(void **state) {
    (void)state;
    scene s;
    open_on_floor(&s, 0, 0.1, 0);
    mfp_frame_input in = standing_at(0, 0.1, 1.0);
    settle(&s, &in);
    const double t = tan(20 * PI / 180), len = sqrt(1 + t * t);
    s.world.planes[0].point[2] = 1.0; /* through the contact, so the height stays */
    s.world.planes[0].normal[1] = 1 / len, s.world.planes[0].normal[2] = -t / len;
    mfp_frame_output out = step(&s, &in);
    const double first = elevation_deg(out.limbs[0].ik_rotation, Z_AXIS, Y_AXIS);
    const double expected_first = 20 * fraction_per_step(0.1);
    assert_near(first, expected_first, 0.1 * expected_first);
    for (int k = 0; k < 60; ++k) out = step(&s, &in);
    assert_near(elevation_deg(out.limbs[0].ik_rotation, Z_AXIS, Y_AXIS), 20, ANGLE_TOL);
    scene_close(&s);
}

/* Smoothing keeps nothing outside the saved state: a character loaded from a save taken halfway
   through an ease goes on bit for bit like one that never stopped. */
static void an_ease_survives_save_and_load(void **state) {
    (void)state;
    scene a, b;
    open_on_floor(&a, 0.1, 0.1, 1);
    open_on_floor(&b, 0.1, 0.1, 1);
    mfp_frame_input in = standing_at(0, 0.1, 1.0);
    settle(&a, &in);
    a.world.planes[0].point[1] = RISE;
    b.world.planes[0].point[1] = RISE;
    for (int k = 0; k < 5; ++k) step(&a, &in);
    unsigned char saved[MFP_STATE_MAX_SIZE];
    size_t written = 0;
    assert_int_equal(mfp_save_state(a.ch, saved, sizeof saved, &written), MFP_OK);
    assert_int_equal(mfp_load_state(b.ch, saved, written), MFP_OK);
    for (int k = 0; k < 10; ++k) {
        mfp_frame_output oa = step(&a, &in), ob = step(&b, &in);
        assert_memory_equal(&oa, &ob, sizeof oa);
        uint64_t ha = 0, hb = 1;
        mfp_state_hash(a.ch, &ha);
        mfp_state_hash(b.ch, &hb);
        assert_true(ha == hb);
    }
    scene_close(&a);
    scene_close(&b);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_rising_floor_eases_in_and_settles),
        cmocka_unit_test(without_smoothing_the_ankle_pops),
        cmocka_unit_test(the_foot_follows_the_animation_across_the_ground_at_once),
        cmocka_unit_test(a_tilting_floor_turns_the_foot_gradually),
        cmocka_unit_test(an_ease_survives_save_and_load),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

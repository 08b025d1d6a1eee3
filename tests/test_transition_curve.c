/* transition_curve (docs/DESIGN.md, "IK/FK transitions"): 1 eases the IK/FK fade by smoothstep,
   3w^2 - 2w^3 of the linear weight w, which starts and ends with zero slope. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <cmocka.h>

#include "mfp.h"
#include "test_scene.h"

static const int32_t LEFT[1] = {MFP_LIMB_LEFT_FOOT};

static int g_curve;
static void tune(mfp_limb_def *d) {
    d->transition_curve = g_curve;
    d->plant_foot = 0;
}

/* The output weight at each step of a fade in over the default 0.2 s (12 steps), then out. */
static void fade(int curve, mfp_fixed weights[26]) {
    g_curve = curve;
    scene s;
    scene_open_on_floor(&s, LEFT, 1, tune);
    mfp_frame_input in = standing_at(0, 0.1, 1.0);
    for (int k = 0; k < 13; ++k) weights[k] = step(&s, &in).limbs[0].ik_weight;
    s.world.plane_count = 0; /* the ground goes: the weight fades out */
    for (int k = 13; k < 26; ++k) weights[k] = step(&s, &in).limbs[0].ik_weight;
    scene_close(&s);
}

static double smoothstep(double w) { return w * w * (3 - 2 * w); }

static void the_fade_follows_smoothstep_of_the_linear_weight(void **state) {
    (void)state;
    mfp_fixed linear[26], eased[26];
    fade(0, linear);
    fade(1, eased);
    /* The linear weight itself is the fade's geometry: dt / 0.2 s a step (dt as the input's
       Q16.16 1/60 s), up to 1, then down from 1 once the ground goes; each step's Q16.16
       fraction within an ulp. */
    const double per_step = dbl(fx(DT)) / 0.2;
    for (int k = 0; k < 26; ++k) {
        const int steps = k < 13 ? k + 1 : k - 12;
        const double expected = k < 13 ? fmin(1, steps * per_step) : fmax(0, 1 - steps * per_step);
        assert_near(dbl(linear[k]), expected, (steps + 1) * ULP);
    }
    for (int k = 0; k < 26; ++k) {
        const double w = dbl(linear[k]);
        assert_near(dbl(eased[k]), smoothstep(w), 3 * ULP);
    }
    /* The ends are exact, and the first step is far gentler than linear (3/144 against 1/12). */
    assert_int_equal(eased[11], MFP_FIXED_ONE);
    assert_int_equal(eased[12], MFP_FIXED_ONE);
    assert_int_equal(eased[25], 0);
    assert_true(dbl(eased[0]) < dbl(linear[0]) / 3);
}

/* The placed ankle is blended by the eased weight: part way up the fade it is where the eased
   weight puts it between FK (pressed 2 cm into the floor) and placed (foot_height, 0.1, up). */
static void the_ankle_is_blended_by_the_eased_weight(void **state) {
    (void)state;
    g_curve = 1;
    scene s;
    scene_open_on_floor(&s, LEFT, 1, tune);
    mfp_frame_input in = standing_at(0, 0.08, 1.0);
    mfp_frame_output out;
    for (int k = 0; k < 4; ++k) out = step(&s, &in);
    const double w = dbl(out.limbs[0].ik_weight);
    assert_true(w > 0 && w < 1);
    assert_near(dbl(out.limbs[0].ik_position.y), 0.08 + (0.1 - 0.08) * w, 2 * ULP);
    scene_close(&s);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_fade_follows_smoothstep_of_the_linear_weight),
        cmocka_unit_test(the_ankle_is_blended_by_the_eased_weight),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* A foot crossing a stair lip on the reference ground (issue 20's sphere casts): with a ray the
   placed ankle jumps the whole rise at the lip; a sphere rolls over the edge, so the ankle follows
   the edge's arc, and the jump that is left is the rise less the radius. Expectations are the
   geometry of a sphere on a box's edge, computed here in double. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <cmocka.h>

#include "mfp.h"
#include "test_scene.h"

#define LIP_Z 1.0   /* the riser's face */
#define HEIGHT 0.1  /* foot_height */
#define MM 0.001

static double g_radius, g_smoothing;
static void tune(mfp_limb_def *d) {
    d->foot_radius = fx(g_radius);
    d->height_smoothing_time = fx(g_smoothing);
    d->plant_foot = 0;
    d->transition_time = 0; /* placed at once: each step shows the placement itself */
}

typedef struct stair {
    mfp_ground *ground;
    mfp_context *ctx;
    mfp_character *ch;
} stair;

/* A floor at y = 0 and a step of the given rise from z = LIP_Z on, as a box. */
static void stair_open(stair *s, double rise, double radius, double smoothing) {
    g_radius = radius, g_smoothing = smoothing;
    assert_int_equal(mfp_ground_create(NULL, &s->ground), MFP_OK);
    const mfp_quat identity = {0, 0, 0, MFP_FIXED_ONE};
    assert_int_equal(mfp_ground_add_plane(s->ground, v3(0, 0, 0), v3(0, 1, 0), 0), MFP_OK);
    assert_int_equal(mfp_ground_add_box(s->ground, v3(0, rise / 2, LIP_Z + 1), v3(2, rise / 2, 1), identity, 0),
                     MFP_OK);
    mfp_context_def def;
    mfp_context_def_default(&def);
    def.raycast = mfp_ground_raycast;
    def.raycast_user = s->ground;
    assert_int_equal(mfp_context_create(&def, &s->ctx), MFP_OK);
    const int32_t left[1] = {MFP_LIMB_LEFT_FOOT};
    s->ch = test_character(s->ctx, left, 1, tune);
    assert_non_null(s->ch);
}

static void stair_close(stair *s) {
    mfp_context_destroy(s->ctx);
    mfp_ground_destroy(s->ground);
}

/* The placed ankle's height with the FK ankle at z, foot_height over the floor. */
static double placed_height(stair *s, double z) {
    mfp_frame_input in = test_frame(DT, v3(0, HEIGHT, z), quat_axis_angle(0, 1, 0, 0));
    mfp_frame_output out = test_output();
    assert_int_equal(mfp_step(s->ch, &in, &out), MFP_OK);
    return dbl(out.limbs[0].ik_position.y);
}

/* Where a sphere of radius r dropped on the line z comes to rest: its centre's height. On the
   floor r; within r of the lip, on the edge (y = rise, z = LIP_Z) when that is higher; on the top
   rise + r. A ray (r = 0) drops straight from one to the other. */
static double resting_centre(double z, double rise, double r) {
    if (z >= LIP_Z) return rise + r;
    const double dz = LIP_Z - z;
    const double on_edge = dz < r ? rise + sqrt(r * r - dz * dz) : -1;
    return on_edge > r ? on_edge : r;
}

/* Across the lip in 1 mm steps the ankle is foot_height above the resting sphere's lowest point
   (centre - r) everywhere, within 1/1024 m: the sphere's contact with the edge is the geometry's. */
static void the_ankle_follows_the_sphere_over_the_edge(void **state) {
    (void)state;
    const double radii[3] = {0, 0.03, 0.05}, rises[2] = {0.02, 0.15};
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 2; ++j) {
            stair s;
            stair_open(&s, rises[j], radii[k], 0);
            for (int i = 0; i <= 200; ++i) {
                const double z = LIP_Z - 0.1 + i * MM;
                const double expected = resting_centre(z, rises[j], radii[k]) - radii[k] + HEIGHT;
                const double got = placed_height(&s, z);
                /* Where the profile jumps (a ray at the lip, a sphere grazing the edge), which side a
                   sample falls on is a matter of rounding. */
                if (fabs(z - LIP_Z) < 2 * MM || fabs(LIP_Z - z - radii[k]) < 2 * MM) continue;
                if (fabs(got - expected) > 1.0 / 1024)
                    fail_msg("radius %g, rise %g, z %.4f: ankle %.5f, geometry %.5f", radii[k], rises[j], z, got,
                             expected);
            }
            stair_close(&s);
        }
}

/* The largest change of the placed ankle's height between neighbouring positions 1 mm apart. */
static double largest_jump(double rise, double radius) {
    stair s;
    stair_open(&s, rise, radius, 0);
    double last = placed_height(&s, LIP_Z - 0.1), jump = 0;
    for (int i = 1; i <= 200; ++i) {
        const double y = placed_height(&s, LIP_Z - 0.1 + i * MM);
        if (fabs(y - last) > jump) jump = fabs(y - last);
        last = y;
    }
    stair_close(&s);
    return jump;
}

/* A 2 cm curb under a 3 cm sphere: no jump at all, the ankle climbs the edge's arc (at most
   2.8 mm per mm of travel, where the arc meets the floor: sqrt(r^2 - (r - rise)^2) / (r - rise)),
   where a ray jumps the whole 2 cm. On a 15 cm stair what is left of the jump is 15 - 3 cm, plus
   the arc's first millimetre (sqrt(r^2 - (r - 1 mm)^2) = 7.7 mm). */
static void a_sphere_takes_the_pop_out_of_a_lip(void **state) {
    (void)state;
    assert_true(largest_jump(0.02, 0) > 0.02 - 2 * ULP);
    assert_true(largest_jump(0.02, 0.03) < 2.9 * MM);
    const double arc = sqrt(0.03 * 0.03 - 0.029 * 0.029);
    assert_near(largest_jump(0.15, 0.03), 0.15 - 0.03 + arc, 0.5 * MM);
}

/* The largest change of the placed ankle's height in one frame, walking at 1.4 m/s (23 mm a frame
   at 60 Hz) onto a 15 cm stair. */
static double largest_frame_change(double radius, double smoothing) {
    stair s;
    stair_open(&s, 0.15, radius, smoothing);
    const double speed = 1.4;
    double last = placed_height(&s, LIP_Z - 0.3), change = 0;
    for (int k = 1; k <= 40; ++k) {
        const double y = placed_height(&s, LIP_Z - 0.3 + speed * DT * k);
        if (fabs(y - last) > change) change = fabs(y - last);
        last = y;
    }
    stair_close(&s);
    return change;
}

/* A ray without smoothing pops the whole 15 cm in one frame. A 3 cm sphere with 0.1 s of height
   smoothing cuts the worst frame by more than 5x (to 23.7 mm: a sixth of the 12.8 cm jump, plus the
   arc), about one frame's animation motion (23.3 mm); from 0.15 s on, no frame moves the ankle
   along up by more than the animation moves the foot (a ray needs more: 25 mm at 0.1 s). */
static void with_smoothing_no_frame_moves_the_ankle_more_than_the_animation(void **state) {
    (void)state;
    const double frame_motion = 1.4 * DT;
    const double pop = largest_frame_change(0, 0);
    assert_near(pop, 0.15, 2 * ULP);
    assert_true(largest_frame_change(0.03, 0.1) < pop / 5);
    assert_true(largest_frame_change(0, 0.1) > frame_motion);
    assert_true(largest_frame_change(0.03, 0.15) <= frame_motion);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_ankle_follows_the_sphere_over_the_edge),
        cmocka_unit_test(a_sphere_takes_the_pop_out_of_a_lip),
        cmocka_unit_test(with_smoothing_no_frame_moves_the_ankle_more_than_the_animation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* Planting on moving ground (docs/DESIGN.md, "Planting", moving ground): a planted foot moves
   with the surface_velocity its hits report, so it stays on the same spot of a platform. The
   platform here is the scene's plane, whose motion the test knows; the drift is measured from the
   output against it. */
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

static double g_release_distance = 0.3;
static void tune(mfp_limb_def *d) { d->disable_plant_distance = fx(g_release_distance); }

/* A platform moving at (vx, 0, vz) m/s, the character riding it (its FK foot carried too, plus a
   slide of `slide` m/s of its own along z, as an animation skates), for `seconds` of engine ticks
   of `tick` s, mfp given dt = tick in Q16.16. The platform's motion is the engine's, in double.
   Out: the planted foot's largest drift from where it touched down on the platform, and how many
   frames it was fully planted. */
typedef struct ride_result {
    double drift;
    int planted_frames, frames;
} ride_result;

static ride_result ride(double vx, double vz, double slide, double tick, double seconds) {
    scene s;
    scene_open_on_floor(&s, LEFT, 1, tune);
    s.world.planes[0].velocity[0] = vx;
    s.world.planes[0].velocity[2] = vz;
    ride_result r = {0, 0, (int)(seconds / tick + 0.5)};
    double touch_down[2] = {0, 0};
    int was_planted = 0;
    for (int k = 0; k < r.frames; ++k) {
        /* The engine moves the platform and the character on it, then steps. */
        const double platform[2] = {vx * tick * k, vz * tick * k};
        mfp_frame_input in = test_frame(tick, v3(0.2 + platform[0], 0.1, 1.0 + platform[1] + slide * tick * k),
                                        quat_axis_angle(0, 1, 0, 0));
        mfp_frame_output out = step(&s, &in);
        const mfp_limb_output *l = &out.limbs[0];
        const int planted =
            (l->flags & MFP_FLAG_PLANTED) && l->plant_weight == MFP_FIXED_ONE && l->ik_weight == MFP_FIXED_ONE;
        if (planted) {
            /* Where on the platform the ankle is. */
            const double on_platform[2] = {dbl(l->ik_position.x) - platform[0], dbl(l->ik_position.z) - platform[1]};
            if (!was_planted) memcpy(touch_down, on_platform, sizeof touch_down);
            const double drift = hypot(on_platform[0] - touch_down[0], on_platform[1] - touch_down[1]);
            if (drift > r.drift) r.drift = drift;
            ++r.planted_frames;
        }
        was_planted = planted;
    }
    scene_close(&s);
    return r;
}

/* At 1 m/s for 5 s (and at 1.48 m/s on a diagonal, whose velocity * dt is no whole number of
   ulps) the planted foot stays on its spot of the platform within 1 mm, though the platform
   carries it 5 to 7 m: the engine's tick, 1/64 s, is exact in Q16.16. */
static void a_plant_rides_a_platform_without_skating(void **state) {
    (void)state;
    g_release_distance = 0.3;
    const double velocities[2][2] = {{1.0, 0}, {1.3, 0.7}};
    for (int v = 0; v < 2; ++v) {
        ride_result r = ride(velocities[v][0], velocities[v][1], 0, 1.0 / 64, 5.0);
        assert_true(r.planted_frames > r.frames - 20); /* planted for all but the first few frames */
        assert_true(r.drift <= 1 * MM);
    }
}

/* The same while the animation slides the foot 5 cm/s along the platform: the plant holds its
   spot until the slide would reach the 0.3 m release distance, after 6 s. */
static void a_sliding_animation_does_not_drag_the_plant(void **state) {
    (void)state;
    g_release_distance = 0.3;
    ride_result r = ride(1.0, 0, 0.05, 1.0 / 64, 5.0);
    assert_true(r.planted_frames > r.frames - 20);
    assert_true(r.drift <= 1 * MM);
}

/* An engine ticking at 1/60 s, which Q16.16 cannot hold, moves its platform by 1/60 m a tick
   while mfp, given dt = 1092 / 65536 s, moves the plant by that: the plant falls behind by the
   difference every tick, 1.22 mm over 5 s at 1 m/s. This is the limit of a velocity times a
   Q16.16 dt (docs/DESIGN.md, "Moving ground"); the expectation is that arithmetic. */
static void a_tick_q16_cannot_hold_drifts_by_its_rounding(void **state) {
    (void)state;
    g_release_distance = 0.3;
    ride_result r = ride(1.0, 0, 0, 1.0 / 60, 5.0);
    const double lag_per_tick = 1.0 / 60 - dbl(fx(1.0 / 60));
    assert_near(r.drift, lag_per_tick * (r.planted_frames - 1), 0.02 * MM);
}

/* Static ground (every velocity 0) keeps the plant where it touched down, as in 1.x: the FK foot
   walking off along x at 1.1 m/s leaves it there, and it is released on the first step the FK
   foot is more than 0.3 m from it (0.3 / (1.1 / 60) = 16.4 steps). */
static void on_static_ground_the_plant_stays_put(void **state) {
    (void)state;
    scene s;
    g_release_distance = 0.3;
    scene_open_on_floor(&s, LEFT, 1, tune);
    mfp_frame_input in = standing_at(0.2, 0.1, 1.0);
    mfp_frame_output out = settle(&s, &in);
    const mfp_fixed plant_x = out.limbs[0].ik_position.x;
    int released_at = -1;
    for (int k = 1; k < 60 && released_at < 0; ++k) {
        in = standing_at(0.2 + 1.1 * DT * k, 0.1, 1.0);
        out = step(&s, &in);
        if (!(out.limbs[0].flags & MFP_FLAG_PLANTED)) released_at = k;
        else assert_int_equal(out.limbs[0].ik_position.x, plant_x);
    }
    assert_int_equal(released_at, 17);
    scene_close(&s);
}

/* The engine's velocities are used as given, so a hostile one (every component at the extreme,
   for 200 steps) must still leave the plant within the coordinate range and the state one that
   saves and loads. */
static int32_t racing_floor(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    int32_t status = test_world_raycast(rays, hits, count, user);
    for (int32_t i = 0; i < count; ++i)
        if (hits[i].hit) hits[i].surface_velocity = (mfp_vec3){INT32_MAX, INT32_MIN, INT32_MAX};
    return status;
}

static void a_hostile_velocity_keeps_the_state_sound(void **state) {
    (void)state;
    test_world w;
    test_world_init(&w);
    test_world_add_plane(&w, 0, 0, 0, 0, 1, 0, 0);
    mfp_context_def def;
    mfp_context_def_default(&def);
    def.raycast = racing_floor;
    def.raycast_user = &w;
    mfp_context *ctx = NULL;
    assert_int_equal(mfp_context_create(&def, &ctx), MFP_OK);
    g_release_distance = 64; /* so the plant is kept however far it runs */
    mfp_character *ch = test_character(ctx, LEFT, 1, tune);
    mfp_frame_input in = standing_at(0, 0.1, 1.0);
    mfp_frame_output out = test_output();
    for (int k = 0; k < 200; ++k) assert_int_equal(mfp_step(ch, &in, &out), MFP_OK);
    unsigned char saved[MFP_STATE_MAX_SIZE];
    size_t written = 0;
    assert_int_equal(mfp_save_state(ch, saved, sizeof saved, &written), MFP_OK);
    assert_int_equal(mfp_load_state(ch, saved, written), MFP_OK);
    const mfp_fixed limit = MFP_MAX_COORDINATE * MFP_FIXED_ONE;
    for (int k = 0; k < 3; ++k) {
        const mfp_fixed c = (&out.limbs[0].ik_position.x)[k];
        assert_true(c >= -limit && c <= limit);
    }
    mfp_context_destroy(ctx);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_plant_rides_a_platform_without_skating),
        cmocka_unit_test(a_sliding_animation_does_not_drag_the_plant),
        cmocka_unit_test(a_tick_q16_cannot_hold_drifts_by_its_rounding),
        cmocka_unit_test(on_static_ground_the_plant_stays_put),
        cmocka_unit_test(a_hostile_velocity_keeps_the_state_sound),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

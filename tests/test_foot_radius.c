/* foot_radius (docs/DESIGN.md, "Rays"): each ray of the limb is a sphere, and the ankle rests
   foot_height above where the sphere stopped, ankle = origin + direction * distance +
   up * (foot_height - foot_radius). Expectations from the scene's analytic planes. */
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
#define RADIUS 0.04

static void tune(mfp_limb_def *d) { d->foot_radius = fx(RADIUS); }

/* Every ray the limb casts carries its radius. */
static void the_rays_are_spheres_of_the_foot_radius(void **state) {
    (void)state;
    scene s;
    scene_open_on_floor(&s, LEFT, 1, tune);
    mfp_frame_input in = standing_at(0, 0.1, 1.0);
    settle(&s, &in);
    assert_true(s.world.last_count == 6); /* planted: three from the foot, three from the plant */
    for (int i = 0; i < s.world.last_count; ++i) assert_int_equal(s.world.last_rays[i].radius, fx(RADIUS));
    scene_close(&s);
}

/* On a 20 degree slope the sphere's centre stops RADIUS from the plane along its normal, which
   is RADIUS / cos 20 above the plane along up; the ankle stands foot_height - RADIUS above that
   centre, with the foot pitched to the slope. The contact, on the plane, is off the ray's axis by
   RADIUS * sin 20 (1.4 cm): a hit a ray could not have, accepted because the ray is a sphere. */
static void on_a_slope_the_ankle_rests_above_the_spheres_centre(void **state) {
    (void)state;
    scene s;
    scene_open(&s, LEFT, 1, tune);
    const double a = 20 * PI / 180, t = tan(a);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1 / sqrt(1 + t * t), -t / sqrt(1 + t * t), 0);
    const double z0 = 1.0, ground = z0 * t;
    mfp_frame_input in = standing_at(0, ground + 0.1, z0);
    mfp_frame_output out = settle(&s, &in);
    const mfp_limb_output *l = &out.limbs[0];
    assert_true(l->flags & MFP_FLAG_GROUNDED);
    assert_int_equal(l->ik_weight, MFP_FIXED_ONE);
    assert_vec_near(l->ik_position, 0, ground + RADIUS / cos(a) + 0.1 - RADIUS, z0, 4 * ULP);
    assert_near(elevation_deg(l->ik_rotation, Z_AXIS, Y_AXIS), 20, ANGLE_TOL);
    /* The contact: the centre moved RADIUS down the plane's normal. */
    assert_vec_near(l->contact_point, 0, ground + RADIUS / cos(a) - RADIUS * cos(a), z0 + RADIUS * sin(a), 4 * ULP);
    scene_close(&s);
}

/* A reported point farther than radius + 1/256 m from the centre contradicts the sphere: a miss. */
static int32_t far_point(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    (void)user;
    for (int32_t i = 0; i < count; ++i) {
        const double d = 0.5; /* the centre at distance 0.5 along the ray */
        hits[i].hit = 1;
        hits[i].distance = fx(d);
        hits[i].point = v3(dbl(rays[i].origin.x) + RADIUS + 0.005, dbl(rays[i].origin.y) - d, dbl(rays[i].origin.z));
        hits[i].normal = v3(0, 1, 0);
    }
    return 0;
}
static int32_t near_point(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    far_point(rays, hits, count, user);
    for (int32_t i = 0; i < count; ++i) hits[i].point.x = fx(dbl(rays[i].origin.x) + RADIUS + 0.003);
    return 0;
}

static int32_t grounded_with(mfp_raycast_fn raycast) {
    mfp_context_def def;
    mfp_context_def_default(&def);
    def.raycast = raycast;
    mfp_context *ctx = NULL;
    assert_int_equal(mfp_context_create(&def, &ctx), MFP_OK);
    mfp_character *ch = test_character(ctx, LEFT, 1, tune);
    mfp_frame_input in = standing_at(0, 0.1, 1.0);
    mfp_frame_output out = test_output();
    assert_int_equal(mfp_step(ch, &in, &out), MFP_OK);
    mfp_context_destroy(ctx);
    return out.limbs[0].flags & MFP_FLAG_GROUNDED;
}

static void a_point_off_the_sphere_is_a_miss(void **state) {
    (void)state;
    assert_false(grounded_with(far_point)); /* 5 mm past the sphere */
    assert_true(grounded_with(near_point)); /* 3 mm past it: within 1/256 m */
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_rays_are_spheres_of_the_foot_radius),
        cmocka_unit_test(on_a_slope_the_ankle_rests_above_the_spheres_centre),
        cmocka_unit_test(a_point_off_the_sphere_is_a_miss),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <cmocka.h>

#include "test_crowd.h"
#include "test_scene.h"

void crowd_tuning(mfp_limb_def *d) {
    d->solve_leg = 1;
    d->leg_soften = fx(0.5);
    d->debug_rays = d->limb == MFP_LIMB_LEFT_FOOT;
    d->auto_extra_ray_distance = 1;
    d->extra_ray_distance_max = fx(0.4);
}

void crowd_world(test_world *w) {
    test_world_init(w);
    test_world_add_plane(w, 0, 0, 0, 0, 1, 0, 0);
    test_world_limit_last(w, -10, 2);
    test_world_add_plane(w, 0, 0, 2, 0, 1, -0.3, 0);
    test_world_limit_last(w, 2, 4);
    test_world_add_plane(w, 0, 0.75, 0, 0, 1, 0, 1);
    test_world_limit_last(w, 4.5, 10);
}

void crowd_open(crowd *c, int count, const mfp_allocator *a) {
    crowd_world(&c->world);
    c->ctx = test_context_with(&c->world, a);
    assert_non_null(c->ctx);
    crowd_populate(c, count);
}

void crowd_populate(crowd *c, int count) {
    c->count = count;
    const int32_t all[4] = {0, 1, 2, 3};
    for (int i = 0; i < count; ++i) {
        c->chars[i] = test_character(c->ctx, all, 2 + i % 3, crowd_tuning); /* 2, 3 or 4 limbs */
        assert_non_null(c->chars[i]);
        mfp_pelvis_def p;
        mfp_pelvis_def_default(&p);
        p.adjust_vertically = i % 2;
        p.max_leg_length = fx(0.85);
        assert_int_equal(mfp_set_pelvis_def(c->chars[i], &p), MFP_OK);
    }
}

mfp_frame_input walker(int i, int frame) {
    double t = frame * DT + 0.37 * i;
    double z = fmod(0.8 * t + 0.11 * i, 9.0) - 1.0, x = 0.3 * (i % 7);
    mfp_frame_input in = test_frame(DT, v3(x, 0, z), quat_axis_angle(0, 1, 0, 0));
    in.root_position = v3(x, 0, z);
    for (int l = 0; l < 4; ++l) {
        double phase = t * 2 * PI + l * PI / 2;
        double lift = sin(phase) > 0 ? 0.15 * sin(phase) : 0;
        double ground = z < 2 ? 0 : (z < 4 ? 0.3 * (z - 2) : (z < 4.5 ? 0.6 : 0.75));
        mfp_vec3 foot = v3(x + (l % 2 ? 0.12 : -0.12), ground + 0.08 + lift, z + 0.25 * cos(phase) + (l >= 2 ? 0.5 : 0));
        test_frame_set_limb(&in, l, foot, quat_axis_angle(0, 1, 0, 10 * sin(phase)));
        in.limbs[l].hip_position.y = fx(ground + 0.9);
    }
    return in;
}

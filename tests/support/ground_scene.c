#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "ground_scene.h"

void ground_scene_open(ground_scene *s, const int32_t *ids, int count, limb_tuner tune) {
    assert_int_equal(mfp_ground_create(NULL, &s->ground), MFP_OK);
    s->shapes = 0;
    mfp_context_def def;
    mfp_context_def_default(&def);
    def.raycast = mfp_ground_raycast;
    def.raycast_user = s->ground;
    assert_int_equal(mfp_context_create(&def, &s->ctx), MFP_OK);
    s->ch = test_character(s->ctx, ids, count, tune);
    assert_non_null(s->ch);
}

void ground_scene_open_on_plane(ground_scene *s, const int32_t *ids, int count, limb_tuner tune, dvec n,
                                mfp_pelvis_def pelvis) {
    ground_scene_open(s, ids, count, tune);
    ground_scene_add_plane(s, dvec_make(0, 0, 0), n);
    set_pelvis_def(s->ch, &pelvis);
}

void ground_scene_close(ground_scene *s) {
    mfp_context_destroy(s->ctx);
    mfp_ground_destroy(s->ground);
}

void ground_scene_add_plane(ground_scene *s, dvec point, dvec normal) {
    assert_int_equal(mfp_ground_add_plane(s->ground, dvec_fixed(point), dvec_fixed(normal), 0), MFP_OK);
    s->shapes++;
}

double plane_height(dvec normal, double x, double z) { return -(normal.x * x + normal.z * z) / normal.y; }

int32_t ground_scene_add_patch(ground_scene *s, dvec normal, double z_from, double z_to) {
    const double xs[4] = {-2, 2, 2, -2}, zs[4] = {z_from, z_from, z_to, z_to};
    mfp_vec3 corners[4];
    for (int i = 0; i < 4; ++i) corners[i] = v3(xs[i], plane_height(normal, xs[i], zs[i]), zs[i]);
    const int32_t triangles[6] = {0, 1, 2, 0, 2, 3};
    assert_int_equal(mfp_ground_add_triangles(s->ground, corners, 4, triangles, 6, 0), MFP_OK);
    return s->shapes++;
}

mfp_pelvis_def aligning_pelvis(double speed, double limit) {
    mfp_pelvis_def p;
    mfp_pelvis_def_default(&p);
    p.align_body = 1;
    p.align_speed = fx(speed);
    p.align_limit = fx(limit);
    return p;
}

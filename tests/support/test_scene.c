#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <cmocka.h>

#include "test_scene.h"

const double X_AXIS[3] = {1, 0, 0}, Y_AXIS[3] = {0, 1, 0}, Z_AXIS[3] = {0, 0, 1};

void scene_open(scene *s, const int32_t *ids, int count, limb_tuner tune) {
    test_world_init(&s->world);
    s->ctx = test_context(&s->world);
    assert_non_null(s->ctx);
    s->ch = test_character(s->ctx, ids, count, tune);
    assert_non_null(s->ch);
}

void scene_open_on_floor(scene *s, const int32_t *ids, int count, limb_tuner tune) {
    scene_open(s, ids, count, tune);
    test_world_add_plane(&s->world, 0, 0, 0, 0, 1, 0, 0);
}

mfp_frame_input standing_at(double x, double y, double z) {
    return test_frame(DT, v3(x, y, z), quat_axis_angle(0, 1, 0, 0));
}

void scene_close(scene *s) { mfp_context_destroy(s->ctx); }

mfp_frame_output step(scene *s, const mfp_frame_input *in) { return step_character(s->ch, in); }

mfp_frame_output step_character(mfp_character *ch, const mfp_frame_input *in) {
    mfp_frame_output out = test_output();
    assert_int_equal(mfp_step(ch, in, &out), MFP_OK);
    return out;
}

mfp_frame_output step_character_n(mfp_character *ch, const mfp_frame_input *in, int n) {
    mfp_frame_output out = test_output();
    for (int i = 0; i < n; ++i) out = step_character(ch, in);
    return out;
}

uint64_t hash_of(const mfp_character *ch) {
    uint64_t h = 0;
    assert_int_equal(mfp_state_hash(ch, &h), MFP_OK);
    return h;
}

void set_pelvis_def(mfp_character *ch, const mfp_pelvis_def *def) {
    assert_int_equal(mfp_set_pelvis_def(ch, def), MFP_OK);
}

mfp_frame_output settle(scene *s, const mfp_frame_input *in) {
    mfp_frame_output out;
    for (int i = 0; i < 30; ++i) out = step(s, in);
    return out;
}

double elevation_deg(mfp_quat q, const double axis[3], const double up[3]) {
    double v[3];
    rotate_d(q, axis, v);
    double d = v[0] * up[0] + v[1] * up[1] + v[2] * up[2];
    double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return asin(d / n) * 180.0 / PI;
}

double yaw_deg(mfp_quat q) {
    double f[3];
    rotate_d(q, Z_AXIS, f);
    return atan2(f[0], f[2]) * 180.0 / PI;
}

void assert_near_at(double got, double expected, double tol, const char *file, int line) {
    if (fabs(got - expected) <= tol) return;
    print_error("got %.9f, expected %.9f (tolerance %.9f)\n", got, expected, tol);
    _fail(file, line);
}

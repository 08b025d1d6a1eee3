/* The reference ground's moving shapes (mfp_ground_set_velocity, mfp_ground_move_shape), through
 * the public C API only.
 *
 * A hit reports the velocity of the shape it hit, and of no other; moving a shape by a delta moves
 * every hit on it by exactly that delta (the ray cast from origin + delta finds the same distance
 * and normal, and the point + delta, bit for bit: the shape tests work on coordinates relative to
 * the ray's origin); a refused move leaves every hit as it was. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "ground_cast.h"
#include "mfp.h"
#include "test_world.h"

#define ONE MFP_FIXED_ONE
#define MAXC ((mfp_fixed)MFP_MAX_COORDINATE * ONE)
#define FAN 49

static const mfp_quat kIdentity = {0, 0, 0, ONE};

static mfp_ray ray_down(mfp_vec3 origin) {
    mfp_ray r;
    memset(&r, 0, sizeof r);
    r.origin = origin;
    r.direction = v3(0, -1, 0);
    r.max_distance = 10 * ONE;
    r.layer_mask = 0xFFFFFFFFu;
    return r;
}
static mfp_vec3 plus(mfp_vec3 a, mfp_vec3 b) {
    mfp_vec3 r = {a.x + b.x, a.y + b.y, a.z + b.z};
    return r;
}
/* A fan of rays over [-1, 1]^2 in x and z, some tilted, each also as a sphere of 0.05 m. */
static mfp_ray fan_ray(int i, mfp_vec3 shift) {
    mfp_ray r = ray_down(plus(v3((i % 7) * 0.3 - 0.9 + 0.013, 3, (i / 7) * 0.3 - 0.9 + 0.007), shift));
    if (i % 3 == 1) r.direction = v3(0.28, -0.96, 0);
    if (i % 2 == 1) r.radius = ONE / 20;
    return r;
}
static void assert_vec_equal(mfp_vec3 a, mfp_vec3 b) {
    assert_int_equal(a.x, b.x);
    assert_int_equal(a.y, b.y);
    assert_int_equal(a.z, b.z);
}

/* Shape 0: a plane at y = 0; 1: a box on it, top at 0.5; 2: a heightfield; 3: a triangle. */
static mfp_ground *make_scene(void) {
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(0, 1, 0), 0), MFP_OK);
    assert_int_equal(mfp_ground_add_box(g, v3(0.5, 0.25, 0.5), v3(0.25, 0.25, 0.25), kIdentity, 1), MFP_OK);
    static const mfp_fixed heights[9] = {0, ONE / 8, 0, ONE / 8, ONE / 4, ONE / 8, 0, ONE / 8, 0};
    assert_int_equal(mfp_ground_add_heightfield(g, v3(-1, 0.0625, -0.5), ONE / 2, 3, 3, heights, 2), MFP_OK);
    const mfp_vec3 tri[3] = {v3(-1, 0.75, 0), v3(0, 0.7, 0), v3(-1, 0.75, 1)};
    static const int32_t idx[3] = {0, 1, 2};
    assert_int_equal(mfp_ground_add_triangles(g, tri, 3, idx, 3, 3), MFP_OK);
    return g;
}

static void test_hits_report_their_shapes_velocity(void **state) {
    (void)state;
    mfp_ground *g = make_scene();
    /* Static by default. */
    mfp_hit h = ground_cast(g, ray_down(v3(0.5, 2, 0.5)));
    assert_int_equal(h.hit, 1);
    assert_vec_equal(h.surface_velocity, v3(0, 0, 0));
    const mfp_vec3 floor_v = v3(1, 0, -0.5), box_v = v3(0, 0.25, 2), tri_v = v3(-3, 0, 0);
    assert_int_equal(mfp_ground_set_velocity(g, 0, floor_v), MFP_OK);
    assert_int_equal(mfp_ground_set_velocity(g, 1, box_v), MFP_OK);
    assert_int_equal(mfp_ground_set_velocity(g, 3, tri_v), MFP_OK);
    /* Over the box: the box (the plane under it is farther). As a sphere too. */
    h = ground_cast(g, ray_down(v3(0.5, 2, 0.5)));
    assert_int_equal(h.hit, 1);
    assert_int_equal(h.distance, fx(1.5));
    assert_vec_equal(h.surface_velocity, box_v);
    mfp_ray sphere = ray_down(v3(0.5, 2, 0.5));
    sphere.radius = ONE / 10;
    h = ground_cast(g, sphere);
    assert_int_equal(h.hit, 1);
    assert_vec_equal(h.surface_velocity, box_v);
    /* Beside it: the plane. */
    h = ground_cast(g, ray_down(v3(1.5, 2, 1.5)));
    assert_int_equal(h.distance, fx(2));
    assert_vec_equal(h.surface_velocity, floor_v);
    /* Without the box's layer, the plane under it. */
    mfp_ray masked = ray_down(v3(0.5, 2, 0.5));
    masked.layer_mask = ~2u;
    h = ground_cast(g, masked);
    assert_int_equal(h.distance, fx(2));
    assert_vec_equal(h.surface_velocity, floor_v);
    /* The triangle (shape 3) lies over the heightfield (shape 2, still static): the nearer wins. */
    h = ground_cast(g, ray_down(v3(-0.9, 2, 0.1)));
    assert_int_equal(h.hit, 1);
    assert_vec_equal(h.surface_velocity, tri_v);
    masked = ray_down(v3(-0.9, 2, 0.1));
    masked.layer_mask = 1u << 2;
    h = ground_cast(g, masked);
    assert_int_equal(h.hit, 1);
    assert_vec_equal(h.surface_velocity, v3(0, 0, 0));
    /* Setting it again replaces it. */
    assert_int_equal(mfp_ground_set_velocity(g, 1, v3(0, 0, 0)), MFP_OK);
    h = ground_cast(g, ray_down(v3(0.5, 2, 0.5)));
    assert_vec_equal(h.surface_velocity, v3(0, 0, 0));
    mfp_ground_destroy(g);
}

/* Shape `shape` alone (the others on layers the rays do not see), before and after moving. */
static void check_move(int shape, mfp_vec3 delta) {
    mfp_ground *g = make_scene();
    const uint32_t mask = 1u << shape; /* shape k is on layer k */
    mfp_hit before[FAN];
    int hits = 0;
    for (int i = 0; i < FAN; ++i) {
        mfp_ray r = fan_ray(i, v3(0, 0, 0));
        r.layer_mask = mask;
        before[i] = ground_cast(g, r);
        hits += before[i].hit;
    }
    assert_true(hits >= 4); /* the fan sees every shape */
    assert_int_equal(mfp_ground_move_shape(g, shape, delta), MFP_OK);
    for (int i = 0; i < FAN; ++i) {
        mfp_ray r = fan_ray(i, delta);
        r.layer_mask = mask;
        const mfp_hit h = ground_cast(g, r);
        assert_int_equal(h.hit, before[i].hit);
        if (!h.hit) continue;
        assert_int_equal(h.distance, before[i].distance);
        assert_vec_equal(h.point, plus(before[i].point, delta));
        assert_vec_equal(h.normal, before[i].normal);
    }
    mfp_ground_destroy(g);
}

static void test_moving_a_shape_moves_its_hits_by_the_delta(void **state) {
    (void)state;
    const mfp_vec3 deltas[3] = {v3(3.25, -0.5, 7), {1, -1, 12345}, v3(-100, 2, -0.001)};
    for (int shape = 0; shape < 4; ++shape)
        for (int k = 0; k < 3; ++k) check_move(shape, deltas[k]);
}

/* Moves that would take a point of the shape out of the world: refused, and every hit as before. */
static void test_refused_moves_change_nothing(void **state) {
    (void)state;
    mfp_ground *g = make_scene();
    /* Near the edge of the world: a plane's point, a box's corner (its centre still inside), the
       heightfield's far corner and the triangle's highest vertex. */
    const mfp_vec3 plane_out = {MAXC, 0, 0}, plane_in = {MAXC - ONE, 0, 0};
    /* The box's centre is at x = 0.5 and its corners reach 0.75: moving by MAXC - 0.6 keeps the
       centre inside and puts the corner 0.15 outside. */
    const mfp_vec3 box_out = {MAXC - fx(0.6), 0, 0}, box_in = {MAXC - fx(0.75), 0, 0};
    /* The heightfield's highest vertex is at y = 0.0625 + 0.25. */
    const mfp_vec3 field_out = {0, MAXC - fx(0.3), 0}, field_in = {0, MAXC - fx(0.3125), 0};
    /* The triangle's lowest z is 0 and its lowest x -1. */
    const mfp_vec3 mesh_out = {-MAXC + fx(0.99), 0, 0}, mesh_in = {-MAXC + ONE, 0, 0};
    const mfp_vec3 out[4] = {plane_out, box_out, field_out, mesh_out};
    const mfp_vec3 in[4] = {plane_in, box_in, field_in, mesh_in};
    mfp_hit before[FAN], after[FAN];
    for (int i = 0; i < FAN; ++i) before[i] = ground_cast(g, fan_ray(i, v3(0, 0, 0)));
    for (int shape = 0; shape < 4; ++shape) {
        mfp_vec3 beyond = out[shape];
        if (shape == 0) beyond.x += 1; /* the plane's point is at 0: MAXC itself is allowed */
        assert_int_equal(mfp_ground_move_shape(g, shape, beyond), MFP_ERR_RANGE);
        /* Any one component out is enough: the other axes too. */
        mfp_vec3 low = {0, -MAXC - ONE, 0};
        assert_int_equal(mfp_ground_move_shape(g, shape, low), MFP_ERR_RANGE);
        for (int i = 0; i < FAN; ++i) after[i] = ground_cast(g, fan_ray(i, v3(0, 0, 0)));
        assert_memory_equal(before, after, sizeof before);
    }
    /* The moves just inside are accepted (so the refusals above were about the range). */
    for (int shape = 0; shape < 4; ++shape) {
        mfp_ground *fresh = make_scene();
        assert_int_equal(mfp_ground_move_shape(fresh, shape, in[shape]), MFP_OK);
        mfp_ground_destroy(fresh);
    }
    mfp_ground_destroy(g);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hits_report_their_shapes_velocity),
        cmocka_unit_test(test_moving_a_shape_moves_its_hits_by_the_delta),
        cmocka_unit_test(test_refused_moves_change_nothing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* The reference ground's swept spheres (mfp_ray.radius > 0) that start in touch with a shape, and
 * rays (radius 0), through the public C API only; tests/test_ground_sphere.c holds the contacts.
 *
 * Every expectation comes from geometry: closed forms worked out in the comments, or the
 * independent double-precision sweep of tests/support/ground_sphere_oracle.c evaluated on the
 * exact fixed-point inputs. Distances and contact points must agree within 1/1024 m, and every hit
 * must pass mfp's own hit check (distance in 0..max_distance, point within radius + 1/256 m of the
 * centre at that distance, a non-zero normal facing the ray). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "ground_cast.h"
#include "ground_checks.h"
#include "mfp.h"
#include "test_world.h"

#define ONE MFP_FIXED_ONE

static const mfp_quat kIdentity = {0, 0, 0, ONE};

/* ------------------------------------------------- starting in touch, radius 0 */

static void test_touching_at_the_start_is_not_a_hit(void **state) {
    (void)state;
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    /* Layer 0: a plane at y = 0; 1: a box whose top is at 1; 2: a triangle at y = 2; 3: a
       heightfield at y = 3. */
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(0, 1, 0), 0), MFP_OK);
    assert_int_equal(mfp_ground_add_box(g, v3(0, 0.5, 0), v3(1, 0.5, 1), kIdentity, 1), MFP_OK);
    const mfp_vec3 tri[3] = {v3(-1, 2, -1), v3(1, 2, -1), v3(0, 2, 1)};
    static const int32_t idx[3] = {0, 1, 2};
    assert_int_equal(mfp_ground_add_triangles(g, tri, 3, idx, 3, 2), MFP_OK);
    const mfp_fixed flat[4] = {0, 0, 0, 0};
    assert_int_equal(mfp_ground_add_heightfield(g, v3(-1, 3, -1), 2 * ONE, 2, 2, flat, 3), MFP_OK);
    for (int layer = 0; layer < 4; ++layer) {
        /* 5 cm over the surface, radius 0.1: already overlapping; moving down it does not hit it. */
        mfp_ray r = ground_sweep(0.1, layer + 0.05, 0.1, down(), 0.1, 5);
        r.layer_mask = 1u << layer;
        assert_int_equal(ground_cast(g, r).hit, 0);
        /* Exactly touching counts as touching. */
        r = ground_sweep(0.1, layer + 0.1, 0.1, down(), 0.1, 5);
        r.layer_mask = 1u << layer;
        assert_int_equal(ground_cast(g, r).hit, 0);
        /* From 1 cm farther, it does: 1 cm along. */
        r = ground_sweep(0.1, layer + 0.11, 0.1, down(), 0.1, 5);
        r.layer_mask = 1u << layer;
        const mfp_hit h = ground_cast(g, r);
        assert_consistent(&r, &h);
        assert_near(dbl(h.distance), 0.01);
    }
    mfp_ground_destroy(g);
}

/* A mesh one of whose triangles the sphere touches at the start is not hit at all, not even on
   another triangle: the shape is what the sphere starts in touch with. */
static void test_touching_one_triangle_hides_the_mesh(void **state) {
    (void)state;
    /* A floor at y = 0 and a small upright triangle in x = 0.05 beside the start. */
    const mfp_vec3 v[6] = {v3(-1, 0, -1), v3(1, 0, -1), v3(0, 0, 1), v3(0.05, 0.9, -0.1), v3(0.05, 1.1, 0), v3(0.05, 0.9, 0.1)};
    static const int32_t both[6] = {0, 1, 2, 3, 4, 5};
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    assert_int_equal(mfp_ground_add_triangles(g, v, 6, both, 6, 0), MFP_OK);
    const mfp_ray r = ground_sweep(0, 1, 0, down(), 0.1, 2);
    assert_int_equal(ground_cast(g, r).hit, 0);
    mfp_ground_destroy(g);
    /* The two triangles as two meshes: the floor is hit, r under the start's 1 m. */
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    assert_int_equal(mfp_ground_add_triangles(g, v, 6, both, 3, 0), MFP_OK);
    assert_int_equal(mfp_ground_add_triangles(g, v, 6, both + 3, 3, 0), MFP_OK);
    assert_hit_at(g, r, 0.9, 0, 0, 0);
    mfp_ground_destroy(g);
}

/* A ray (radius 0) keeps its exact answers: values representable exactly, from geometry. */
static void test_radius_zero_is_the_ray(void **state) {
    (void)state;
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    assert_int_equal(mfp_ground_add_plane(g, v3(0, -1, 0), v3(0, 1, 0), 0), MFP_OK);
    assert_int_equal(mfp_ground_add_box(g, v3(2, 0, 0), v3(0.5, 0.25, 0.5), kIdentity, 0), MFP_OK);
    const mfp_vec3 tri[3] = {v3(-1, 0.5, -1), v3(1, 0.5, -1), v3(0, 0.5, 1)};
    static const int32_t idx[3] = {0, 1, 2};
    assert_int_equal(mfp_ground_add_triangles(g, tri, 3, idx, 3, 0), MFP_OK);
    const mfp_fixed flat[4] = {ONE / 4, ONE / 4, ONE / 4, ONE / 4};
    assert_int_equal(mfp_ground_add_heightfield(g, v3(-3, 0, -1), 2 * ONE, 2, 2, flat, 0), MFP_OK);
    /* x, the surface's y there. */
    const double xs[4] = {0, 2, -2, 5}, ys[4] = {0.5, 0.25, 0.25, -1};
    for (int k = 0; k < 4; ++k) {
        const mfp_ray r = ground_sweep(xs[k], 2, 0, down(), 0, 5);
        const mfp_hit h = ground_cast(g, r);
        assert_int_equal(h.hit, 1);
        assert_int_equal(h.distance, fx(2 - ys[k]));
        assert_int_equal(h.point.x, fx(xs[k]));
        assert_int_equal(h.point.y, fx(ys[k]));
        assert_int_equal(h.point.z, 0);
        assert_int_equal(h.normal.x, 0);
        assert_int_equal(h.normal.y, ONE);
        assert_int_equal(h.normal.z, 0);
    }
    /* A negative radius, or one past MFP_MAX_LENGTH: no sweep, a miss. */
    mfp_ray bad = ground_sweep(0, 2, 0, down(), 0, 5);
    bad.radius = -1;
    assert_int_equal(ground_cast(g, bad).hit, 0);
    bad.radius = MFP_MAX_LENGTH * ONE + 1;
    assert_int_equal(ground_cast(g, bad).hit, 0);
    mfp_ground_destroy(g);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_touching_at_the_start_is_not_a_hit),
        cmocka_unit_test(test_touching_one_triangle_hides_the_mesh),
        cmocka_unit_test(test_radius_zero_is_the_ray),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* The reference ground's swept spheres (mfp_ray.radius > 0), through the public C API only.
 *
 * Every expectation comes from geometry: closed forms worked out in the comments, and for one
 * case the fuzzer found, the independent double-precision sweep of
 * tests/support/ground_sphere_oracle.c as well (random shapes against it:
 * tests/test_ground_sphere_random.c). Distances and contact points must agree within 1/1024 m,
 * and every hit must pass mfp's own hit check (distance in 0..max_distance, point within
 * radius + 1/256 m of the centre at that distance, a non-zero normal facing the ray). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "ground_cast.h"
#include "ground_checks.h"
#include "ground_sphere_oracle.h"
#include "mfp.h"
#include "test_world.h"

#define ONE MFP_FIXED_ONE

static const mfp_quat kIdentity = {0, 0, 0, ONE};

/* ------------------------------------------------------------------ the grate */

/* Five bars 2 cm wide and 2 cm tall, their tops at y = 0.5, 5 cm apart (3 cm slots), 1 m long in
   z, over a floor at y = 0. Slot middles are at x = +-0.025 and +-0.075. */
#define BARS 5
static double bar_x(int k) { return (k - 2) * 0.05; }

static void add_bar_mesh(mfp_ground *g, double x) {
    /* The box [x - 0.01, x + 0.01] x [0.48, 0.5] x [-0.5, 0.5] as twelve triangles. */
    mfp_vec3 v[8];
    for (int k = 0; k < 8; ++k) v[k] = v3(x + (k & 1 ? 0.01 : -0.01), k & 2 ? 0.5 : 0.48, k & 4 ? 0.5 : -0.5);
    static const int32_t idx[36] = {0, 2, 6, 0, 6, 4, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4,
                                    2, 3, 7, 2, 7, 6, 0, 1, 3, 0, 3, 2, 4, 5, 7, 4, 7, 6};
    assert_int_equal(mfp_ground_add_triangles(g, v, 8, idx, 36, 0), MFP_OK);
}

static mfp_ground *make_grate(int as_mesh) {
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(0, 1, 0), 0), MFP_OK);
    for (int k = 0; k < BARS; ++k) {
        if (as_mesh) add_bar_mesh(g, bar_x(k));
        else
            assert_int_equal(mfp_ground_add_box(g, v3(bar_x(k), 0.49, 0), v3(0.01, 0.01, 0.5), kIdentity, 0), MFP_OK);
    }
    return g;
}

static void test_grate(void **state) {
    (void)state;
    const double r = 0.025, half_slot = 0.015;
    /* Resting on the two bar edges 1.5 cm either side, the centre is sqrt(r^2 - 0.015^2) above
       their tops: the sphere sinks r - that into the slot. */
    const double centre_y = 0.5 + sqrt(r * r - half_slot * half_slot);
    for (int as_mesh = 0; as_mesh < 2; ++as_mesh) {
        mfp_ground *g = make_grate(as_mesh);
        const double slots[4] = {-0.075, -0.025, 0.025, 0.075};
        for (int k = 0; k < 4; ++k) {
            /* A ray down the middle of the slot falls through to the floor. */
            mfp_ray ray = ground_sweep(slots[k], 1, 0.1, down(), 0, 2);
            mfp_hit h = ground_cast(g, ray);
            assert_int_equal(h.hit, 1);
            assert_int_equal(h.distance, ONE);
            /* A 5 cm sphere stops on the bars. */
            mfp_ray ball = ground_sweep(slots[k], 1, 0.1, down(), r, 2);
            h = ground_cast(g, ball);
            assert_consistent(&ball, &h);
            assert_near(dbl(h.distance), 1 - centre_y);
            /* On one of the slot's two edges. */
            assert_near(dbl(h.point.y), 0.5);
            assert_near(fabs(dbl(h.point.x) - slots[k]), half_slot);
            assert_near(dbl(h.point.z), 0.1);
        }
        mfp_ground_destroy(g);
    }
}

/* ------------------------------------------------------------ closed forms */

static void test_plane_any_tilt(void **state) {
    (void)state;
    for (int k = 0; k < 7; ++k) {
        /* A plane through (0, 0.2, 0) tilted by k * 11 degrees about z. */
        const double a = k * 11.0 * 3.14159265358979323846 / 180.0;
        const double n[3] = {sin(a), cos(a), 0};
        mfp_ground *g = NULL;
        assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
        assert_int_equal(mfp_ground_add_plane(g, v3(0, 0.2, 0), v3(n[0], n[1], n[2]), 0), MFP_OK);
        /* Straight down from (0.3, 2, 0.1), r = 0.1: the centre is r from the plane when
           n . (c - p) = r, c = o - y t: t = (n . (o - p) - r) / n.y. */
        const double o[3] = {0.3, 2, 0.1}, r = 0.1;
        const double t = (n[0] * o[0] + n[1] * (o[1] - 0.2) - r) / n[1];
        assert_hit_at(g, ground_sweep(o[0], o[1], o[2], down(), r, 5), t, o[0] - n[0] * r, o[1] - t - n[1] * r, o[2]);
        /* And from below, upward: the other side. */
        const double below = (-(n[0] * o[0] + n[1] * (-1 - 0.2)) - r) / n[1];
        assert_hit_at(g, ground_sweep(o[0], -1, o[2], v3(0, 1, 0), r, 5), below, o[0] + n[0] * r, -1 + below + n[1] * r, o[2]);
        mfp_ground_destroy(g);
    }
}

/* A face given by a short normal (a plane's normal of any length, a tiny triangle's cross
   product) is the same face: the contact still lies r below the centre along the unit normal.
   Found by fuzz_ground (fuzz/regressions/ground/, the sphere on a plane with a short normal):
   the contact was r * normal / |normal| with |normal| rounded to an integer. */
static void test_short_normals(void **state) {
    (void)state;
    /* The plane x + y = 0, its normal given as k * (1, 1, 0) raw: (1, 1, 0) / sqrt 2 whatever k.
       The largest radius, 64 m, so that even k = 898 (|normal| 1269.96, not 1270) shows. */
    const int32_t lengths[4] = {1, 3, 898, ONE};
    const double big = MFP_MAX_LENGTH, h = 1 / sqrt(2.0);
    for (int k = 0; k < 4; ++k) {
        mfp_ground *g = NULL;
        assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
        const mfp_vec3 normal = {lengths[k], lengths[k], 0};
        assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), normal, 0), MFP_OK);
        /* Down from (0, 100, 0): the centre (0, 100 - t, 0) is r from the plane when
           (100 - t) h = r, so t = 100 - r sqrt 2; the contact is r along -normal from it. */
        const double t = 100 - big * sqrt(2.0);
        assert_hit_at(g, ground_sweep(0, 100, 0, down(), big, 100), t, -big * h, 100 - t - big * h, 0);
        mfp_ground_destroy(g);
    }
    /* The triangle (0, 0, 0), (1, 1, 0) raw, (0, 0, 1) raw, normal (1, -1, 0) / sqrt 2, swept
       along -normal onto its vertex at the origin from (2, -2, 0): the sphere first touches the
       plane there, at (0, 0, 0), when its centre is r from it, after 2 sqrt 2 - r (over the
       direction's own length, 46341 sqrt 2 raw). */
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    const mfp_vec3 speck[3] = {{0, 0, 0}, {1, 1, 0}, {0, 0, 1}};
    static const int32_t idx[3] = {0, 1, 2};
    assert_int_equal(mfp_ground_add_triangles(g, speck, 3, idx, 3, 0), MFP_OK);
    const mfp_vec3 along = {-46341, 46341, 0};
    const double r = 1;
    const double t = (2 * sqrt(2.0) - r) / (46341 * sqrt(2.0) / ONE);
    assert_hit_at(g, ground_sweep(2, -2, 0, along, r, 4), t, 0, 0, 0);
    mfp_ground_destroy(g);
}

/* A sphere of r = 4.016 m running almost exactly along a box's four x edges (fuzz_ground's
   direction along an edge, off by 5e-6 rad), 4.16 m from the nearest when it starts: it passes
   along the box and beyond, never within r, so it misses. Each edge's line comes within r of its
   path only far behind the start (44 km back at the nearest), or never: found by fuzz_ground
   (fuzz/regressions/ground/, the sphere running along box edges it has passed), which hit the box
   at distance 0 with its contact 5.9 m from the centre, taking that span for a contact at 0. */
static void test_running_along_passed_edges(void **state) {
    (void)state;
    const mfp_vec3 centre = {112031, 112031, 112031}, half = {41150, 41150, 41150};
    const mfp_quat rotation = {37466, 37466, 37386, 9471};
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    assert_int_equal(mfp_ground_add_box(g, centre, half, rotation, 0), MFP_OK);
    mfp_ray ray = ground_sweep(0, 0, 0, down(), 0, 0);
    ray.origin = (mfp_vec3){-196576, 66557, 1028};
    ray.direction = (mfp_vec3){19959, -53645, -31918};
    ray.max_distance = 263172;
    ray.radius = 263173;
    /* The independent sweep says so too (and that the sphere starts clear of the box). */
    const gso_sweep sweep = {{dbl(ray.origin.x), dbl(ray.origin.y), dbl(ray.origin.z)},
                             {dbl(ray.direction.x), dbl(ray.direction.y), dbl(ray.direction.z)},
                             dbl(ray.radius), dbl(ray.max_distance)};
    const double c[3] = {dbl(centre.x), dbl(centre.y), dbl(centre.z)}, h[3] = {dbl(half.x), dbl(half.y), dbl(half.z)};
    const double q[4] = {dbl(rotation.x), dbl(rotation.y), dbl(rotation.z), dbl(rotation.w)};
    gso_hit expected;
    expected.t = sweep.tmax + 1;
    assert_int_equal(gso_box(&sweep, c, h, q, &expected), GSO_MISS);
    assert_int_equal(ground_cast(g, ray).hit, 0);
    mfp_ground_destroy(g);
}

static void test_triangle_face_edge_vertex(void **state) {
    (void)state;
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    /* Flat, on y = 0: (0,0,0), (1,0,0), (0,0,1). */
    const mfp_vec3 flat[3] = {v3(0, 0, 0), v3(1, 0, 0), v3(0, 0, 1)};
    static const int32_t idx[3] = {0, 1, 2};
    assert_int_equal(mfp_ground_add_triangles(g, flat, 3, idx, 3, 0), MFP_OK);
    const double r = 0.1, lift = sqrt(r * r - 0.05 * 0.05); /* 5 cm off an edge or a vertex */
    /* Face: the centre stops r above it. */
    assert_hit_at(g, ground_sweep(0.2, 1, 0.2, down(), r, 2), 0.9, 0.2, 0, 0.2);
    /* Edge z = 0, passed 5 cm outside it: touches the edge, centre lift above it. */
    assert_hit_at(g, ground_sweep(0.5, 1, -0.05, down(), r, 2), 1 - lift, 0.5, 0, 0);
    /* Edge x + z = 1, 5 cm outside along its normal (1, 0, 1) / sqrt 2. */
    const double s = 0.05 / sqrt(2.0);
    assert_hit_at(g, ground_sweep(0.5 + s, 1, 0.5 + s, down(), r, 2), 1 - lift, 0.5, 0, 0.5);
    /* Vertex (0, 0, 0), 5 cm away horizontally (3-4-5). */
    assert_hit_at(g, ground_sweep(-0.03, 1, -0.04, down(), r, 2), 1 - lift, 0, 0, 0);
    /* A horizontal sweep into the edge x = 0 from the side, centre at the triangle's height:
       touches the edge when the centre is r from it. */
    assert_hit_at(g, ground_sweep(-1, 0, 0.3, v3(1, 0, 0), r, 2), 1 - r, 0, 0, 0.3);
    mfp_ground_destroy(g);

    /* Tilted: on the plane y = x / 2 (normal (-1, 2, 0) / sqrt 5), around the origin. */
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    const mfp_vec3 tilted[3] = {v3(-1, -0.5, -1), v3(1, 0.5, -1), v3(0, 0, 1)};
    assert_int_equal(mfp_ground_add_triangles(g, tilted, 3, idx, 3, 0), MFP_OK);
    /* Down the y axis: n . (o - t y) = r with n . y = 2 / sqrt 5: t = 2 - r sqrt 5 / 2; the contact
       is r along -n from the centre. */
    const double k5 = sqrt(5.0), t = 2 - r * k5 / 2;
    assert_hit_at(g, ground_sweep(0, 2, 0, down(), r, 3), t, r / k5, 2 - t - 2 * r / k5, 0);
    mfp_ground_destroy(g);
}

static void test_box_face_edge_corner(void **state) {
    (void)state;
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    /* [-0.5, 0.5] x [-0.25, 0.25] x [-0.5, 0.5]. */
    assert_int_equal(mfp_ground_add_box(g, v3(0, 0, 0), v3(0.5, 0.25, 0.5), kIdentity, 0), MFP_OK);
    const double r = 0.1, lift = sqrt(r * r - 0.05 * 0.05);
    assert_hit_at(g, ground_sweep(0.1, 2, 0.1, down(), r, 3), 2 - 0.25 - r, 0.1, 0.25, 0.1);
    assert_hit_at(g, ground_sweep(0.55, 2, 0, down(), r, 3), 2 - 0.25 - lift, 0.5, 0.25, 0);
    assert_hit_at(g, ground_sweep(0.53, 2, 0.54, down(), r, 3), 2 - 0.25 - lift, 0.5, 0.25, 0.5);
    /* From the side, onto the x = -0.5 face. */
    assert_hit_at(g, ground_sweep(-2, 0.1, 0.2, v3(1, 0, 0), r, 3), 1.5 - r, -0.5, 0.1, 0.2);
    /* Past the corner by more than r: a miss. */
    assert_int_equal(ground_cast(g, ground_sweep(0.58, 2, 0.58, down(), r, 3)).hit, 0);
    mfp_ground_destroy(g);
}

static void test_heightfield(void **state) {
    (void)state;
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    /* 5 x 5 vertices, 0.5 m apart from (-1, 0, -1), on the plane y = 0.2 x + 0.1 z + 0.3: every
       triangle lies in it, so inside it a sphere meets it as it meets the plane. */
    mfp_fixed heights[25];
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 5; ++c) heights[r * 5 + c] = fx(0.2 * (-1 + 0.5 * c) + 0.1 * (-1 + 0.5 * r));
    assert_int_equal(mfp_ground_add_heightfield(g, v3(-1, 0.3, -1), ONE / 2, 5, 5, heights, 0), MFP_OK);
    const double len = sqrt(0.04 + 1 + 0.01), n[3] = {-0.2 / len, 1 / len, -0.1 / len}, r = 0.05;
    const double o[3] = {0.13, 2, -0.21};
    /* n . (c - p) = r, c = o - y t, p = (0, 0.3, 0): t = (n . (o - p) - r) / n.y. */
    const double t = (n[0] * o[0] + n[1] * (o[1] - 0.3) + n[2] * o[2] - r) / n[1];
    assert_hit_at(g, ground_sweep(o[0], o[1], o[2], down(), r, 3), t, o[0] - n[0] * r, o[1] - t - n[1] * r, o[2] - n[2] * r);
    /* Over a cell corner and along a cell edge too. */
    const double o2[3] = {0, 2, 0.5};
    const double t2 = (n[0] * o2[0] + n[1] * (o2[1] - 0.3) + n[2] * o2[2] - r) / n[1];
    assert_hit_at(g, ground_sweep(o2[0], o2[1], o2[2], down(), r, 3), t2, o2[0] - n[0] * r, o2[1] - t2 - n[1] * r,
                  o2[2] - n[2] * r);
    mfp_ground_destroy(g);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grate),
        cmocka_unit_test(test_plane_any_tilt),
        cmocka_unit_test(test_short_normals),
        cmocka_unit_test(test_running_along_passed_edges),
        cmocka_unit_test(test_triangle_face_edge_vertex),
        cmocka_unit_test(test_box_face_edge_corner),
        cmocka_unit_test(test_heightfield),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* The reference ground's geometry (mfp_ground_*), through the public C API
 * only; its bad input and memory are tests/test_ground_bad_input.c's.
 *
 * Every expected value comes from the geometry of the case, worked out by
 * hand in the comments (or, for oblique rays, by the textbook ray-plane
 * formula evaluated in double on the exact fixed-point inputs), never from
 * running the ray caster. Distances and points are checked to a few Q16.16
 * ulps (1 ulp = 1/65536 m), normals likewise; every hit is also checked
 * against the raycast callback contract of mfp.h (0 <= distance <=
 * max_distance, point within 1/256 m of origin + direction * distance, unit
 * normal facing the ray). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "mfp.h"

/* ------------------------------------------------------------ utilities */

#define ONE MFP_FIXED_ONE
#define ULP (1.0 / 65536.0)
#define MAXC ((mfp_fixed)MFP_MAX_COORDINATE * ONE)
#define DOWN v3r(0, -ONE, 0)
#define ALL 0xFFFFFFFFu

static const double kPi = 3.14159265358979323846;

static mfp_fixed fx(double v) { return mfp_fixed_from_double(v); }
static double dbl(mfp_fixed v) { return mfp_fixed_to_double(v); }
static mfp_vec3 v3(double x, double y, double z) {
    mfp_vec3 r = {fx(x), fx(y), fx(z)};
    return r;
}
static mfp_vec3 v3r(mfp_fixed x, mfp_fixed y, mfp_fixed z) {
    mfp_vec3 r = {x, y, z};
    return r;
}
/* A unit direction, rounded to fixed point. */
static mfp_vec3 dir3(double x, double y, double z) {
    double n = sqrt(x * x + y * y + z * z);
    return v3(x / n, y / n, z / n);
}
static mfp_quat quat_axis(double ax, double ay, double az, double degrees) {
    double n = sqrt(ax * ax + ay * ay + az * az), h = degrees * kPi / 360.0, s = sin(h) / n;
    mfp_quat q = {fx(ax * s), fx(ay * s), fx(az * s), fx(cos(h))};
    return q;
}
static const mfp_quat kIdentity = {0, 0, 0, ONE};

static mfp_ray make_ray(mfp_vec3 origin, mfp_vec3 direction, double max_distance) {
    mfp_ray r;
    memset(&r, 0, sizeof r);
    r.origin = origin;
    r.direction = direction;
    r.max_distance = fx(max_distance);
    r.layer_mask = ALL;
    return r;
}

static mfp_ground *new_ground(void) {
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    assert_non_null(g);
    return g;
}

/* The callback contract of mfp.h for one hit. */
static void check_contract(const mfp_ray *r, const mfp_hit *h) {
    assert_int_equal(h->hit, 1);
    assert_true(h->distance >= 0);
    assert_true(h->distance <= r->max_distance);
    double t = dbl(h->distance), err = 0;
    const mfp_fixed *o = &r->origin.x, *d = &r->direction.x, *p = &h->point.x, *n = &h->normal.x;
    double len2 = 0;
    int64_t facing = 0;
    for (int i = 0; i < 3; ++i) {
        double e = dbl(o[i]) + dbl(d[i]) * t - dbl(p[i]);
        err += e * e;
        len2 += dbl(n[i]) * dbl(n[i]);
        facing += (int64_t)n[i] * d[i];
    }
    if (sqrt(err) > 1.0 / 256) fail_msg("hit point %.9f m off the ray", sqrt(err));
    if (fabs(len2 - 1) > 8 * ULP) fail_msg("normal not unit: |n|^2 = %.9f", len2);
    if (facing >= 0) fail_msg("normal does not face the ray");
}

static mfp_hit cast(mfp_ground *g, mfp_ray r) {
    mfp_hit h;
    memset(&h, 0xA5, sizeof h);
    assert_int_equal(mfp_ground_raycast(&r, &h, 1, g), 0);
    if (h.hit) check_contract(&r, &h);
    else assert_int_equal(h.hit, 0);
    return h;
}

static void near_(double actual, double expected, double ulps, const char *what, int line) {
    if (fabs(actual - expected) > ulps * ULP)
        fail_msg("line %d: %s = %.9f, expected %.9f (+- %g ulps, off by %.2f)", line, what, actual, expected, ulps,
                 (actual - expected) / ULP);
}
#define NEAR(a, e, ulps) near_((a), (e), (ulps), #a, __LINE__)

/* A hit at distance t, at point p, with normal n (expected unit), each to
   `ulps`. */
#define EXPECT_HIT(h, t, px, py, pz, nx, ny, nz, ulps) expect_hit_((h), t, px, py, pz, nx, ny, nz, ulps, __LINE__)
static void expect_hit_(mfp_hit hv, double t, double px, double py, double pz, double nx, double ny, double nz,
                        double ulps, int line) {
    const mfp_hit *h = &hv;
    if (h->hit != 1) fail_msg("line %d: expected a hit, got a miss", line);
    near_(dbl(h->distance), t, ulps, "distance", line);
    near_(dbl(h->point.x), px, ulps, "point.x", line);
    near_(dbl(h->point.y), py, ulps, "point.y", line);
    near_(dbl(h->point.z), pz, ulps, "point.z", line);
    near_(dbl(h->normal.x), nx, ulps, "normal.x", line);
    near_(dbl(h->normal.y), ny, ulps, "normal.y", line);
    near_(dbl(h->normal.z), nz, ulps, "normal.z", line);
}
#define EXPECT_MISS(h) expect_miss_((h), __LINE__)
static void expect_miss_(mfp_hit h, int line) {
    if (h.hit != 0) fail_msg("line %d: expected a miss, got a hit at %.6f", line, dbl(h.distance));
}

/* Parameter t of the ray's hit with the plane through p with normal n, in
   double, from the fixed-point ray as given: n.(p - o) / n.d. */
static double plane_t(const mfp_ray *r, const double p[3], const double n[3]) {
    const mfp_fixed *o = &r->origin.x, *d = &r->direction.x;
    double num = 0, den = 0;
    for (int i = 0; i < 3; ++i) {
        num += n[i] * (p[i] - dbl(o[i]));
        den += n[i] * dbl(d[i]);
    }
    return num / den;
}
static double ray_at(const mfp_ray *r, int axis, double t) {
    return dbl((&r->origin.x)[axis]) + dbl((&r->direction.x)[axis]) * t;
}

/* ---------------------------------------------------------------- planes */

/* The plane y = tan(20 deg) z: through the origin, normal (0, cos20, -sin20). */
static void test_plane_tilted(void **state) {
    (void)state;
    const double a = 20 * kPi / 180, c = cos(a), s = sin(a), tn = tan(a);
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(0, c, -s), 0), MFP_OK);

    /* Straight down from (0, 5, 1): y = tan20 * 1 at z = 1, 5 - tan20 below. */
    mfp_hit h = cast(g, make_ray(v3(0, 5, 1), DOWN, 10));
    EXPECT_HIT(h, 5 - tn, 0, tn, 1, 0, c, -s, 3);

    /* From below, straight up: the same point, the normal flipped to face it. */
    h = cast(g, make_ray(v3(0, -5, 1), v3(0, 1, 0), 10));
    EXPECT_HIT(h, 5 + tn, 0, tn, 1, 0, -c, s, 3);

    /* At z = -3 the plane is at y = -3 tan20. */
    h = cast(g, make_ray(v3(7, 2, -3), DOWN, 10));
    EXPECT_HIT(h, 2 + 3 * tn, 7, -3 * tn, -3, 0, c, -s, 3);

    /* Too short by a little: the plane is 5 - tan20 away. */
    EXPECT_MISS(cast(g, make_ray(v3(0, 5, 1), DOWN, 5 - tn - 8 * ULP)));
    /* Pointing away from it. */
    EXPECT_MISS(cast(g, make_ray(v3(0, 5, 1), v3(0, 1, 0), 100)));
    /* Parallel to it, above it: along x, or up the slope (0, sin20, cos20),
       built from the fixed-point normal so that it is exactly parallel. */
    EXPECT_MISS(cast(g, make_ray(v3(0, 5, 1), v3(1, 0, 0), 100)));
    const mfp_vec3 n = v3(0, c, -s);
    EXPECT_MISS(cast(g, make_ray(v3(0, 1, 0), v3r(0, -n.z, n.y), 100)));
    mfp_ground_destroy(g);
}

/* Exact cases on y = 0: the distance is exact in fixed point. */
static void test_plane_exact(void **state) {
    (void)state;
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_plane(g, v3(3, 0, -2), v3r(0, 1, 0), 0), MFP_OK); /* 1 raw: any length */

    /* Exactly long enough: a hit at max_distance; one ulp shorter: a miss. */
    mfp_hit h = cast(g, make_ray(v3(0.25, 1, 0.5), DOWN, 1));
    assert_int_equal(h.hit, 1);
    assert_int_equal(h.distance, ONE);
    assert_int_equal(h.point.y, 0);
    assert_int_equal(h.normal.y, ONE);
    mfp_ray r = make_ray(v3(0.25, 1, 0.5), DOWN, 1);
    r.max_distance = ONE - 1;
    EXPECT_MISS(cast(g, r));

    /* An origin on the plane: a hit at distance 0, even with max_distance 0. */
    r = make_ray(v3(9, 0, 9), DOWN, 0);
    h = cast(g, r);
    assert_int_equal(h.hit, 1);
    assert_int_equal(h.distance, 0);
    assert_int_equal(h.point.x, fx(9));
    assert_int_equal(h.point.y, 0);

    /* A ray lying in the plane is parallel to it: a miss. */
    EXPECT_MISS(cast(g, make_ray(v3(9, 0, 9), v3(0, 0, 1), 10)));

    /* A negative max_distance and a zero direction never hit. */
    r = make_ray(v3(0, 1, 0), DOWN, 1);
    r.max_distance = -1;
    EXPECT_MISS(cast(g, r));
    EXPECT_MISS(cast(g, make_ray(v3(0, 1, 0), v3(0, 0, 0), 10)));
    mfp_ground_destroy(g);
}

/* A wall x = 0 with normal +X, cast at horizontally (up = +X). */
static void test_plane_wall(void **state) {
    (void)state;
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(1, 0, 0), 0), MFP_OK);

    mfp_hit h = cast(g, make_ray(v3(0.5, 1, 3), v3(-1, 0, 0), 1));
    EXPECT_HIT(h, 0.5, 0, 1, 3, 1, 0, 0, 1);

    /* 30 degrees off the wall's normal, in the xz plane: t = 2 / cos30. */
    const double c = cos(kPi / 6), s = sin(kPi / 6);
    mfp_ray r = make_ray(v3(2, 1, 0), dir3(-c, 0, s), 5);
    const double p[3] = {0, 0, 0}, n[3] = {1, 0, 0};
    double t = plane_t(&r, p, n); /* = 2 / cos30 up to the direction's rounding */
    NEAR(t, 2 / c, 4);
    h = cast(g, r);
    EXPECT_HIT(h, t, 0, 1, ray_at(&r, 2, t), 1, 0, 0, 3);

    /* The same wall from behind (the ray travels +X from x < 0). */
    h = cast(g, make_ray(v3(-4, 1, 3), v3(1, 0, 0), 10));
    EXPECT_HIT(h, 4, 0, 1, 3, -1, 0, 0, 1);
    mfp_ground_destroy(g);
}

/* The normal's length does not matter, from 1 raw to 32767 m. */
static void test_plane_normal_scale(void **state) {
    (void)state;
    const mfp_vec3 normals[4] = {{0, 1, 2}, {0, ONE, 2 * ONE}, {0, 1 << 28, 1 << 29}, {0, 0x3FFFFFFF, 0x7FFFFFFE}};
    /* Plane y + 2z = 1 (through (0, 1, 0)): under (0.5, 5, 0.25), y = 0.5. */
    const double k = sqrt(5.0);
    for (int i = 0; i < 4; ++i) {
        mfp_ground *g = new_ground();
        assert_int_equal(mfp_ground_add_plane(g, v3(0, 1, 0), normals[i], 0), MFP_OK);
        mfp_hit h = cast(g, make_ray(v3(0.5, 5, 0.25), DOWN, 10));
        EXPECT_HIT(h, 4.5, 0.5, 0.5, 0.25, 0, 1 / k, 2 / k, 2);
        mfp_ground_destroy(g);
    }
}

/* ----------------------------------------------------------------- boxes */

static void test_box_axis_aligned(void **state) {
    (void)state;
    mfp_ground *g = new_ground();
    /* x, z in [-1, 1], y in [0, 2]. */
    assert_int_equal(mfp_ground_add_box(g, v3(0, 1, 0), v3(1, 1, 1), kIdentity, 0), MFP_OK);

    mfp_hit h = cast(g, make_ray(v3(0.5, 5, 0.25), DOWN, 10));
    EXPECT_HIT(h, 3, 0.5, 2, 0.25, 0, 1, 0, 0);
    /* From below: the bottom face y = 0. */
    h = cast(g, make_ray(v3(-0.5, -3, 0.75), v3(0, 1, 0), 10));
    EXPECT_HIT(h, 3, -0.5, 0, 0.75, 0, -1, 0, 0);
    /* Horizontal rays hit the side faces. */
    h = cast(g, make_ray(v3(-5, 1, 0), v3(1, 0, 0), 10));
    EXPECT_HIT(h, 4, -1, 1, 0, -1, 0, 0, 0);
    h = cast(g, make_ray(v3(0.375, 0.25, 6), v3(0, 0, -1), 10));
    EXPECT_HIT(h, 5, 0.375, 0.25, 1, 0, 0, 1, 0);

    /* Misses: beside it, too short, pointing away. */
    EXPECT_MISS(cast(g, make_ray(v3(1.5, 5, 0), DOWN, 10)));
    EXPECT_MISS(cast(g, make_ray(v3(0, 5, 0), DOWN, 3 - 8 * ULP)));
    EXPECT_MISS(cast(g, make_ray(v3(0, 5, 0), v3(0, 1, 0), 10)));
    /* A horizontal ray above it. */
    EXPECT_MISS(cast(g, make_ray(v3(-5, 2 + ULP, 0), v3(1, 0, 0), 10)));
    mfp_ground_destroy(g);
}

/* A box rotated 30 degrees about z: its top face has the normal
   u = (-sin30, cos30, 0) and is the plane u.p = 1 (half height 1). Straight
   down at x = 0.5: -0.5 * 0.5 + cos30 y = 1, so y = 1.25 / cos30; the local x
   there, 0.5 cos30 + y sin30 = 1.155, is inside the half width 2. */
static void test_box_rotated(void **state) {
    (void)state;
    const double c = cos(kPi / 6), s = sin(kPi / 6);
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_box(g, v3(0, 0, 0), v3(2, 1, 2), quat_axis(0, 0, 1, 30), 0), MFP_OK);
    const double y = 1.25 / c;
    mfp_hit h = cast(g, make_ray(v3(0.5, 10, 0), DOWN, 20));
    EXPECT_HIT(h, 10 - y, 0.5, y, 0, -s, c, 0, 3);

    /* With a centre offset (3, 4, 5), the same hit shifts by it. */
    assert_int_equal(mfp_ground_add_box(g, v3(3, 4, 5), v3(2, 1, 2), quat_axis(0, 0, 1, 30), 1), MFP_OK);
    mfp_ray r = make_ray(v3(3.5, 10, 5), DOWN, 20);
    r.layer_mask = 1u << 1;
    h = cast(g, r);
    EXPECT_HIT(h, 6 - y, 3.5, 4 + y, 5, -s, c, 0, 3);

    /* A horizontal ray along +x at y = -1 meets the face u_x.p = -2 with
       u_x = (cos30, sin30, 0) where x cos30 - sin30 = -2: x = -1.5 / cos30,
       and there the local y, -sin30 x - cos30 = 0, is inside. Normal -u_x. */
    h = cast(g, make_ray(v3(-10, -1, 0), v3(1, 0, 0), 20));
    EXPECT_HIT(h, 10 - 1.5 / c, -1.5 / c, -1, 0, -c, -s, 0, 3);
    mfp_ground_destroy(g);
}

/* Touching an edge or a corner counts as a hit. */
static void test_box_edges(void **state) {
    (void)state;
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_box(g, v3(0, 0, 0), v3(1, 1, 1), kIdentity, 0), MFP_OK);

    /* Down exactly along the face x = 1: it touches the top edge (1, 1, 0). */
    mfp_hit h = cast(g, make_ray(v3(1, 5, 0), DOWN, 10));
    EXPECT_HIT(h, 4, 1, 1, 0, 0, 1, 0, 0);
    /* Along the vertical edge x = z = 1: the top corner. */
    h = cast(g, make_ray(v3(1, 5, 1), DOWN, 10));
    EXPECT_HIT(h, 4, 1, 1, 1, 0, 1, 0, 0);
    /* One ulp outside: a miss. */
    EXPECT_MISS(cast(g, make_ray(v3r(ONE + 1, 5 * ONE, 0), DOWN, 10)));

    /* At 45 degrees in the xy plane, (46341, 46341, 0) raw, from (-2, 0, 0):
       it grazes the edge x = -1, y = 1 (s = 1 along (1, 1, 0)), entering the
       x slab exactly as it leaves the y slab: t = 65536 / 46341 in units of
       the direction. The normal is the x face's (first axis at an edge). */
    const double t45 = 65536.0 / 46341.0;
    h = cast(g, make_ray(v3(-2, 0, 0), v3r(46341, 46341, 0), 5));
    EXPECT_HIT(h, t45, -1, 1, 0, -1, 0, 0, 2);
    /* From (-2, 2, 0) down the diagonal it enters through that edge. */
    h = cast(g, make_ray(v3(-2, 2, 0), v3r(46341, -46341, 0), 5));
    EXPECT_HIT(h, t45, -1, 1, 0, -1, 0, 0, 2);
    /* One ulp higher it passes above the edge. */
    EXPECT_MISS(cast(g, make_ray(v3r(-2 * ONE, 1, 0), v3r(46341, 46341, 0), 5)));
    mfp_ground_destroy(g);
}

/* A ray that starts inside a box (or on it, heading out) does not hit it. */
static void test_box_inside(void **state) {
    (void)state;
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_box(g, v3(0, 0, 0), v3(1, 1, 1), kIdentity, 0), MFP_OK);
    EXPECT_MISS(cast(g, make_ray(v3(0, 0, 0), DOWN, 10)));
    EXPECT_MISS(cast(g, make_ray(v3(0.9, -0.9, 0.9), v3(1, 0, 0), 10)));
    /* On the top face: heading out, a miss; heading in, a hit at 0. */
    EXPECT_MISS(cast(g, make_ray(v3(0.5, 1, 0.5), v3(0, 1, 0), 10)));
    mfp_hit h = cast(g, make_ray(v3(0.5, 1, 0.5), DOWN, 10));
    EXPECT_HIT(h, 0, 0.5, 1, 0.5, 0, 1, 0, 0);

    /* With a plane y = -5 under it, a ray from inside the box sees the plane. */
    assert_int_equal(mfp_ground_add_plane(g, v3(0, -5, 0), v3(0, 1, 0), 0), MFP_OK);
    h = cast(g, make_ray(v3(0.25, 0.5, 0), DOWN, 10));
    EXPECT_HIT(h, 5.5, 0.25, -5, 0, 0, 1, 0, 0);
    mfp_ground_destroy(g);
}

/* ----------------------------------------------------------- heightfields */

/* 3 x 3 vertices, cell 2, at the origin; heights by row (z):
     r = 0: 0    1    2
     r = 1: 0    0.5  1
     r = 2: 1    1    1
   In cell (c, r), with u = x / 2 - c and v = z / 2 - r, the first triangle
   (u >= v) is y = h00 + u (h10 - h00) + v (h11 - h10) and the second (v >= u)
   is y = h00 + u (h11 - h01) + v (h01 - h00); the up normal of y = a + b x +
   c z is (-b, 1, -c) normalised. */
static const mfp_fixed kGrid[9] = {0, ONE, 2 * ONE, 0, ONE / 2, ONE, ONE, ONE, ONE};

static mfp_ground *grid_ground(mfp_vec3 origin) {
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_heightfield(g, origin, 2 * ONE, 3, 3, kGrid, 0), MFP_OK);
    return g;
}

static void test_heightfield_cells(void **state) {
    (void)state;
    mfp_ground *g = grid_ground(v3(0, 0, 0));
    /* (0.5, 1.5): cell (0, 0), u = 0.25, v = 0.75, second triangle:
       y = 0 + 0.25 (0.5 - 0) + 0.75 (0 - 0) = 0.125; slope x 0.25, z 0. */
    double k = sqrt(1 + 0.25 * 0.25);
    mfp_hit h = cast(g, make_ray(v3(0.5, 10, 1.5), DOWN, 20));
    EXPECT_HIT(h, 9.875, 0.5, 0.125, 1.5, -0.25 / k, 1 / k, 0, 3);
    /* (1.5, 0.5): u = 0.75, v = 0.25, first triangle:
       y = 0.75 * 1 + 0.25 (0.5 - 1) = 0.625; slope x 0.5, z -0.25. */
    k = sqrt(1 + 0.25 + 0.0625);
    h = cast(g, make_ray(v3(1.5, 10, 0.5), DOWN, 20));
    EXPECT_HIT(h, 9.375, 1.5, 0.625, 0.5, -0.5 / k, 1 / k, 0.25 / k, 3);
    /* (3.5, 2.5): cell (1, 1): h00 = 0.5, h10 = 1, h01 = 1, h11 = 1; u = 0.75,
       v = 0.25, first triangle: y = 0.5 + 0.75 * 0.5 + 0 = 0.875; slope x 0.25. */
    k = sqrt(1 + 0.0625);
    h = cast(g, make_ray(v3(3.5, 10, 2.5), DOWN, 20));
    EXPECT_HIT(h, 9.125, 3.5, 0.875, 2.5, -0.25 / k, 1 / k, 0, 3);
    /* From below: same point, normal flipped. */
    h = cast(g, make_ray(v3(3.5, -10, 2.5), v3(0, 1, 0), 20));
    EXPECT_HIT(h, 10.875, 3.5, 0.875, 2.5, 0.25 / k, -1 / k, 0, 3);
    mfp_ground_destroy(g);
}

/* Cell boundaries, the diagonal, the last column and row, and just outside. */
static void test_heightfield_edges(void **state) {
    (void)state;
    /* Offset origin (-3, 1, 7): world = grid + offset. */
    mfp_ground *g = grid_ground(v3(-3, 1, 7));
    struct {
        double x, z, y; /* grid coordinates, expected grid height */
    } on[] = {
        {2, 1, 0.75},   /* column boundary x = 2, between v(1,0) = 1 and v(1,1) = 0.5 */
        {1, 2, 0.25},   /* row boundary z = 2, between v(0,1) = 0 and v(1,1) = 0.5 */
        {2, 2, 0.5},    /* the vertex (1, 1), shared by six triangles */
        {3, 3, 0.75},   /* the diagonal of cell (1, 1): half way from 0.5 to 1 */
        {1, 1, 0.25},   /* the diagonal of cell (0, 0): half way from 0 to 0.5 */
        {0, 0, 0},      /* the first vertex */
        {4, 1, 1.5},    /* the last column, between v(2,0) = 2 and v(2,1) = 1 */
        {1, 4, 1},      /* the last row */
        {4, 4, 1},      /* the last vertex */
        {4, 0, 2},      /* the corner (2, 0) */
    };
    for (size_t i = 0; i < sizeof on / sizeof on[0]; ++i) {
        mfp_hit h = cast(g, make_ray(v3(on[i].x - 3, 11, on[i].z + 7), DOWN, 20));
        if (!h.hit) fail_msg("case %d (%g, %g): a miss", (int)i, on[i].x, on[i].z);
        NEAR(dbl(h.point.y), on[i].y + 1, 2);
        NEAR(dbl(h.distance), 10 - on[i].y, 2);
    }
    /* One ulp past the last column or row, or before the first: misses. */
    EXPECT_MISS(cast(g, make_ray(v3r(fx(1) + 1, fx(11), fx(8)), DOWN, 20)));
    EXPECT_MISS(cast(g, make_ray(v3r(fx(-2), fx(11), fx(11) + 1), DOWN, 20)));
    EXPECT_MISS(cast(g, make_ray(v3r(fx(-3) - 1, fx(11), fx(8)), DOWN, 20)));
    EXPECT_MISS(cast(g, make_ray(v3r(fx(-2), fx(11), fx(7) - 1), DOWN, 20)));
    /* Far outside; and above it, too short. */
    EXPECT_MISS(cast(g, make_ray(v3(10, 11, 10), DOWN, 20)));
    EXPECT_MISS(cast(g, make_ray(v3(-2, 11, 8), DOWN, 9)));
    mfp_ground_destroy(g);
}

/* A planar heightfield y = 1 + 0.2 x - 0.1 z (heights rounded to the
   nearest ulp, so within half an ulp of the plane), 41 x 41 vertices of 0.5 m
   from (-10, 0, -10): oblique rays crossing many cells before they land. */
static void test_heightfield_oblique(void **state) {
    (void)state;
    enum { N = 41 };
    static mfp_fixed heights[N * N];
    for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c) heights[r * N + c] = fx(1 + 0.2 * (-10 + 0.5 * c) - 0.1 * (-10 + 0.5 * r));
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_heightfield(g, v3(-10, 0, -10), ONE / 2, N, N, heights, 0), MFP_OK);
    const double p[3] = {0, 1, 0}, n[3] = {-0.2, 1, 0.1};
    const double k = sqrt(0.04 + 1 + 0.01);
    const struct {
        double o[3], d[3];
    } rays[] = {
        {{-9, 8, -9}, {1, -0.45, 1}},    /* across the whole grid diagonally */
        {{9, 6, 9}, {-1, -0.35, -1}},    /* the other way */
        {{-9.5, 3, 4}, {1, -0.1, 0}},    /* along a row */
        {{2, 4, -9.75}, {0, -0.2, 1}},   /* along a column */
        {{0.3, 5, 0.7}, {0.1, -1, 0.3}}, /* steep */
        {{5, 0, 5}, {-1, 0.15, -0.6}},   /* from below, rising */
    };
    for (size_t i = 0; i < sizeof rays / sizeof rays[0]; ++i) {
        mfp_ray r = make_ray(v3(rays[i].o[0], rays[i].o[1], rays[i].o[2]),
                             dir3(rays[i].d[0], rays[i].d[1], rays[i].d[2]), 40);
        double t = plane_t(&r, p, n);
        mfp_hit h = cast(g, r);
        if (!h.hit) fail_msg("ray %d: a miss", (int)i);
        double side = n[0] * dbl(r.direction.x) + n[1] * dbl(r.direction.y) + n[2] * dbl(r.direction.z) < 0 ? 1 : -1;
        EXPECT_HIT(h, t, ray_at(&r, 0, t), ray_at(&r, 1, t), ray_at(&r, 2, t), side * n[0] / k, side * n[1] / k,
                   side * n[2] / k, 4);
    }
    mfp_ground_destroy(g);
}

/* Horizontal rays (a wall climber, up = +X): a steep heightfield y = 2x
   (columns at x = 0, 1, 2, 3) and one rising along z, y = z. */
static void test_heightfield_horizontal(void **state) {
    (void)state;
    static const mfp_fixed steep[8] = {0, 2 * ONE, 4 * ONE, 6 * ONE, 0, 2 * ONE, 4 * ONE, 6 * ONE};
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_heightfield(g, v3(0, 0, 0), ONE, 4, 2, steep, 0), MFP_OK);
    /* At y = 1 the surface is at x = 0.5; the ray comes from +x, under the
       surface, so the normal is -(-2, 1, 0)/sqrt5. */
    const double k = sqrt(5.0);
    mfp_hit h = cast(g, make_ray(v3(10, 1, 0.5), v3(-1, 0, 0), 20));
    EXPECT_HIT(h, 9.5, 0.5, 1, 0.5, 2 / k, -1 / k, 0, 3);
    /* At y = 5: x = 2.5, the last cell. */
    h = cast(g, make_ray(v3(10, 5, 0.25), v3(-1, 0, 0), 20));
    EXPECT_HIT(h, 7.5, 2.5, 5, 0.25, 2 / k, -1 / k, 0, 3);
    mfp_ground_destroy(g);

    /* y = z, 2 columns x 8 rows of 1 m: from z = -5 at y = 2.5 along +z the
       ray meets it at z = 2.5, 7.5 m on, normal (0, 1, -1)/sqrt2. */
    static mfp_fixed ramp[16];
    for (int r = 0; r < 8; ++r) ramp[2 * r] = ramp[2 * r + 1] = r * ONE;
    g = new_ground();
    assert_int_equal(mfp_ground_add_heightfield(g, v3(0, 0, 0), ONE, 2, 8, ramp, 0), MFP_OK);
    const double s = sqrt(0.5);
    h = cast(g, make_ray(v3(0.5, 2.5, -5), v3(0, 0, 1), 20));
    EXPECT_HIT(h, 7.5, 0.5, 2.5, 2.5, 0, s, -s, 3);
    /* Along a row boundary height (y = 3 at z = 3 exactly). */
    h = cast(g, make_ray(v3(0.5, 3, -5), v3(0, 0, 1), 20));
    EXPECT_HIT(h, 8, 0.5, 3, 3, 0, s, -s, 3);
    mfp_ground_destroy(g);
}

/* No cracks: rays aimed exactly at shared vertices, edge midpoints and
   diagonal midpoints of a bumpy heightfield, from many directions, all hit,
   at or before the aimed point. The directions are small integer vectors
   (any non-zero direction is allowed; distance is in units of it), so the
   aimed point T = origin + 2 * direction exactly. */
static void test_heightfield_watertight(void **state) {
    (void)state;
    enum { C = 6, R = 5 };
    static mfp_fixed heights[C * R];
    for (int i = 0; i < C * R; ++i) heights[i] = 2 * (((i * 7919) % 97) * 1000 - 40000); /* even raw */
    mfp_ground *g = new_ground();
    const mfp_fixed cell = ONE / 2;
    assert_int_equal(mfp_ground_add_heightfield(g, v3(-1, 0, -1), cell, C, R, heights, 0), MFP_OK);
    static const mfp_fixed dirs[][3] = {
        {0, -ONE, 0},         {1000, -ONE, 3000},   {-7000, -20000, 3},    {12345, -54321, -23456},
        {-ONE, -ONE / 2, 17}, {ONE, -1, 0},         {0, -3, ONE},          {40000, -2, -40000},
        {-5, -ONE, 5},        {30001, -30000, 29999},
    };
    int cases = 0;
    for (int r = 0; r < R; ++r)
        for (int c = 0; c < C; ++c)
            for (int kind = 0; kind < 4; ++kind) {
                /* kind 0: vertex; 1: edge to (c+1, r); 2: edge to (c, r+1); 3: diagonal to (c+1, r+1) */
                int c2 = c + (kind == 1 || kind == 3), r2 = r + (kind == 2 || kind == 3);
                if (c2 >= C || r2 >= R) continue;
                mfp_fixed tx = fx(-1) + (mfp_fixed)((c + c2) * cell / 2);
                mfp_fixed tz = fx(-1) + (mfp_fixed)((r + r2) * cell / 2);
                mfp_fixed ty = (heights[r * C + c] + heights[r2 * C + c2]) / 2;
                for (size_t d = 0; d < sizeof dirs / sizeof dirs[0]; ++d) {
                    mfp_ray ray = make_ray(v3r(tx - 2 * dirs[d][0], ty - 2 * dirs[d][1], tz - 2 * dirs[d][2]),
                                           v3r(dirs[d][0], dirs[d][1], dirs[d][2]), 3);
                    mfp_hit h = cast(g, ray);
                    if (!h.hit || h.distance > 2 * ONE + 2)
                        fail_msg("aimed at (%d,%d) kind %d, direction %d: %s", c, r, kind, (int)d,
                                 h.hit ? "hit beyond the aimed point" : "fell through");
                    ++cases;
                }
            }
    assert_true(cases > 500);
    mfp_ground_destroy(g);
}

/* -------------------------------------------------------------- triangles */

/* (0,0,0), (2,0,0), (0,1,2): N = (2,0,0) x (0,1,2) = (0,-4,2), the plane
   y = z / 2, up normal (0, 2, -1)/sqrt5; over the xz triangle x + z <= 2. */
static mfp_ground *tilted_triangle(void) {
    static const mfp_vec3 v[3] = {{0, 0, 0}, {2 * ONE, 0, 0}, {0, ONE, 2 * ONE}};
    static const int32_t idx[3] = {0, 1, 2};
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_triangles(g, v, 3, idx, 3, 0), MFP_OK);
    return g;
}

static void test_triangle(void **state) {
    (void)state;
    const double k = sqrt(5.0);
    mfp_ground *g = tilted_triangle();
    mfp_hit h = cast(g, make_ray(v3(0.5, 5, 1), DOWN, 10));
    EXPECT_HIT(h, 4.5, 0.5, 0.5, 1, 0, 2 / k, -1 / k, 2);
    /* The back face, from below. */
    h = cast(g, make_ray(v3(0.5, -5, 1), v3(0, 1, 0), 10));
    EXPECT_HIT(h, 5.5, 0.5, 0.5, 1, 0, -2 / k, 1 / k, 2);
    /* Horizontally along +z at y = 0.25 (x = 0.5): z = 0.5. */
    h = cast(g, make_ray(v3(0.5, 0.25, -4), v3(0, 0, 1), 10));
    EXPECT_HIT(h, 4.5, 0.5, 0.25, 0.5, 0, 2 / k, -1 / k, 2);
    /* Misses: outside (x + z > 2), too short, away, in its plane. */
    EXPECT_MISS(cast(g, make_ray(v3(1.5, 5, 1), DOWN, 10)));
    EXPECT_MISS(cast(g, make_ray(v3(0.5, 5, 1), DOWN, 4.5 - 8 * ULP)));
    EXPECT_MISS(cast(g, make_ray(v3(0.5, 5, 1), v3(0, 1, 0), 10)));
    EXPECT_MISS(cast(g, make_ray(v3(0.5, -1, -2), dir3(0, 1, 2), 10)));
    mfp_ground_destroy(g);
}

static void test_triangle_edges(void **state) {
    (void)state;
    mfp_ground *g = tilted_triangle();
    /* On the hypotenuse x + z = 2 at (1, 1): y = 0.5. */
    mfp_hit h = cast(g, make_ray(v3(1, 5, 1), DOWN, 10));
    assert_int_equal(h.hit, 1);
    NEAR(dbl(h.point.y), 0.5, 1);
    /* On the edge z = 0 at x = 1, and on x = 0 at z = 1. */
    h = cast(g, make_ray(v3(1, 5, 0), DOWN, 10));
    assert_int_equal(h.hit, 1);
    NEAR(dbl(h.point.y), 0, 1);
    h = cast(g, make_ray(v3(0, 5, 1), DOWN, 10));
    assert_int_equal(h.hit, 1);
    NEAR(dbl(h.point.y), 0.5, 1);
    /* The three vertices. */
    h = cast(g, make_ray(v3(0, 5, 0), DOWN, 10));
    EXPECT_HIT(h, 5, 0, 0, 0, 0, 2 / sqrt(5.0), -1 / sqrt(5.0), 2);
    h = cast(g, make_ray(v3(2, 5, 0), DOWN, 10));
    assert_int_equal(h.hit, 1);
    h = cast(g, make_ray(v3(0, 5, 2), DOWN, 10));
    assert_int_equal(h.hit, 1);
    NEAR(dbl(h.point.y), 1, 1);
    /* One ulp outside each edge. */
    EXPECT_MISS(cast(g, make_ray(v3r(ONE + 1, 5 * ONE, ONE), DOWN, 10)));
    EXPECT_MISS(cast(g, make_ray(v3r(ONE, 5 * ONE, -1), DOWN, 10)));
    EXPECT_MISS(cast(g, make_ray(v3r(-1, 5 * ONE, ONE), DOWN, 10)));
    mfp_ground_destroy(g);
}

/* A non-planar quad split along its diagonal (0,0,0)-(4,0,4), vertex (4, 1, 0)
   raised: rays aimed at exact points of the shared diagonal, from many
   oblique directions, never fall through. */
static void test_mesh_watertight(void **state) {
    (void)state;
    static const mfp_vec3 v[4] = {{0, 0, 0}, {4 * ONE, ONE, 0}, {4 * ONE, 0, 4 * ONE}, {0, 0, 4 * ONE}};
    static const int32_t idx[6] = {0, 1, 2, 0, 2, 3};
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_triangles(g, v, 4, idx, 6, 0), MFP_OK);
    int cases = 0;
    for (int i = 1; i < 64; ++i) {
        mfp_fixed s = (mfp_fixed)(i * (4 * ONE / 64) + i * 37); /* (s, 0, s) is on the diagonal */
        for (int j = 0; j < 16; ++j) {
            mfp_fixed d[3] = {(mfp_fixed)((j * 9973) % 60000 - 30000), -ONE + j * 1111,
                              (mfp_fixed)((j * 7717) % 50000 - 25000)};
            mfp_ray r = make_ray(v3r(s - 2 * d[0], -2 * d[1], s - 2 * d[2]), v3r(d[0], d[1], d[2]), 3);
            mfp_hit h = cast(g, r);
            if (!h.hit) fail_msg("diagonal point %d, direction %d: fell through", i, j);
            NEAR(dbl(h.distance), 2, 2);
            ++cases;
        }
    }
    assert_int_equal(cases, 63 * 16);
    mfp_ground_destroy(g);
}

/* The nearest triangle of a mesh; the mesh's box; degenerate triangles. */
static void test_mesh_nearest_and_misses(void **state) {
    (void)state;
    /* Two horizontal triangles over x, z in [0, 1]: y = 0 listed first, y = 1 second. */
    static const mfp_vec3 v[9] = {{0, 0, 0},   {ONE, 0, 0},   {0, 0, ONE},   {0, ONE, 0},    {ONE, ONE, 0},
                                  {0, ONE, ONE}, {0, 5 * ONE, 0}, {ONE, 5 * ONE, ONE}, {2 * ONE, 5 * ONE, 2 * ONE}};
    static const int32_t idx[12] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 6, 6, 7}; /* the last two are degenerate */
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_triangles(g, v, 9, idx, 12, 0), MFP_OK);
    mfp_hit h = cast(g, make_ray(v3(0.25, 3, 0.25), DOWN, 10));
    EXPECT_HIT(h, 2, 0.25, 1, 0.25, 0, 1, 0, 0);
    h = cast(g, make_ray(v3(0.25, -3, 0.25), v3(0, 1, 0), 10));
    EXPECT_HIT(h, 3, 0.25, 0, 0.25, 0, -1, 0, 0);
    /* Through the degenerate triangles' line (x = z, y = 5): nothing. */
    EXPECT_MISS(cast(g, make_ray(v3(0.5, 8, 0.5), DOWN, 3.5)));
    EXPECT_MISS(cast(g, make_ray(v3(-1, 5, -1), dir3(1, 0, 1), 10)));
    /* Outside the mesh's box. */
    EXPECT_MISS(cast(g, make_ray(v3(50, 3, 50), DOWN, 10)));
    EXPECT_MISS(cast(g, make_ray(v3(0.25, 30, 0.25), DOWN, 20)));
    mfp_ground_destroy(g);
}

/* -------------------------------------- several shapes, ties, layers, batches */

static void test_nearest_of_several(void **state) {
    (void)state;
    mfp_ground *g = new_ground();
    static const mfp_fixed flat[4] = {ONE / 4, ONE / 4, ONE / 4, ONE / 4};
    static const mfp_vec3 tri[3] = {{-10 * ONE, ONE / 2, -10 * ONE}, {10 * ONE, ONE / 2, -10 * ONE},
                                    {0, ONE / 2, 10 * ONE}};
    static const int32_t idx[3] = {0, 1, 2};
    /* Added far to near under (0, 5, 0): plane 0, heightfield 0.25, triangle 0.5, box top 1. */
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(0, 1, 0), 0), MFP_OK);
    assert_int_equal(mfp_ground_add_heightfield(g, v3(-4, 0, -4), 8 * ONE, 2, 2, flat, 0), MFP_OK);
    assert_int_equal(mfp_ground_add_triangles(g, tri, 3, idx, 3, 0), MFP_OK);
    assert_int_equal(mfp_ground_add_box(g, v3(0, 0.5, 0), v3(0.5, 0.5, 0.5), kIdentity, 0), MFP_OK);
    EXPECT_HIT(cast(g, make_ray(v3(0, 5, 0), DOWN, 10)), 4, 0, 1, 0, 0, 1, 0, 0);
    /* Beside the box: the triangle; outside the triangle: the heightfield;
       outside that: the plane. */
    EXPECT_HIT(cast(g, make_ray(v3(2, 5, 0), DOWN, 10)), 4.5, 2, 0.5, 0, 0, 1, 0, 0);
    EXPECT_HIT(cast(g, make_ray(v3(3.875, 5, 3.875), DOWN, 10)), 4.75, 3.875, 0.25, 3.875, 0, 1, 0, 0);
    EXPECT_HIT(cast(g, make_ray(v3(6, 5, 6), DOWN, 10)), 5, 6, 0, 6, 0, 1, 0, 0);
    /* From below, the plane is the nearest. */
    EXPECT_HIT(cast(g, make_ray(v3(0, -1, 0), v3(0, 1, 0), 10)), 1, 0, 0, 0, 0, -1, 0, 0);
    mfp_ground_destroy(g);
}

/* At exactly equal distance the shape added first wins: a box top y = 1 and
   the plane y - 1 = tan20 z through (0, 1, 0) meet a ray down at x = z = 0
   both at exactly 4 m. */
static void test_ties(void **state) {
    (void)state;
    const double a = 20 * kPi / 180, c = cos(a), s = sin(a);
    for (int order = 0; order < 2; ++order) {
        mfp_ground *g = new_ground();
        for (int k = 0; k < 2; ++k) {
            if ((k == 0) == (order == 0))
                assert_int_equal(mfp_ground_add_box(g, v3(0, 0, 0), v3(1, 1, 1), kIdentity, 0), MFP_OK);
            else
                assert_int_equal(mfp_ground_add_plane(g, v3(0, 1, 0), v3(0, c, -s), 0), MFP_OK);
        }
        mfp_hit h = cast(g, make_ray(v3(0, 5, 0), DOWN, 10));
        assert_int_equal(h.hit, 1);
        assert_int_equal(h.distance, 4 * ONE);
        if (order == 0) EXPECT_HIT(h, 4, 0, 1, 0, 0, 1, 0, 0);
        else EXPECT_HIT(h, 4, 0, 1, 0, 0, c, -s, 2);
        mfp_ground_destroy(g);
    }
}

static void test_layers(void **state) {
    (void)state;
    mfp_ground *g = new_ground();
    /* Near shapes on layers 3 and 31, a far plane on layer 0. */
    assert_int_equal(mfp_ground_add_box(g, v3(0, 2, 0), v3(1, 1, 1), kIdentity, 3), MFP_OK);
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 1, 0), v3(0, 1, 0), 31), MFP_OK);
    assert_int_equal(mfp_ground_add_plane(g, v3(0, -1, 0), v3(0, 1, 0), 0), MFP_OK);
    mfp_ray r = make_ray(v3(0, 10, 0), DOWN, 20);
    r.layer_mask = ALL;
    EXPECT_HIT(cast(g, r), 7, 0, 3, 0, 0, 1, 0, 0);
    r.layer_mask = ~(1u << 3);
    EXPECT_HIT(cast(g, r), 9, 0, 1, 0, 0, 1, 0, 0);
    r.layer_mask = 1u << 31;
    EXPECT_HIT(cast(g, r), 9, 0, 1, 0, 0, 1, 0, 0);
    r.layer_mask = 1u;
    EXPECT_HIT(cast(g, r), 11, 0, -1, 0, 0, 1, 0, 0);
    r.layer_mask = 1u << 3;
    EXPECT_HIT(cast(g, r), 7, 0, 3, 0, 0, 1, 0, 0);
    r.layer_mask = (1u << 30) | (1u << 4) | (1u << 2);
    EXPECT_MISS(cast(g, r));
    r.layer_mask = 0;
    EXPECT_MISS(cast(g, r));

    /* Every kind of shape honours its layer. */
    mfp_ground_destroy(g);
    g = new_ground();
    static const mfp_fixed hf[4] = {0, 0, 0, 0};
    static const mfp_vec3 tri[3] = {{-ONE, 0, -ONE}, {ONE, 0, -ONE}, {0, 0, ONE}};
    static const int32_t idx[3] = {0, 1, 2};
    assert_int_equal(mfp_ground_add_heightfield(g, v3(-1, 0, -1), 2 * ONE, 2, 2, hf, 7), MFP_OK);
    assert_int_equal(mfp_ground_add_triangles(g, tri, 3, idx, 3, 8), MFP_OK);
    r = make_ray(v3(0, 1, 0), DOWN, 2);
    r.layer_mask = 1u << 7;
    EXPECT_HIT(cast(g, r), 1, 0, 0, 0, 0, 1, 0, 0);
    r.layer_mask = 1u << 8;
    EXPECT_HIT(cast(g, r), 1, 0, 0, 0, 0, 1, 0, 0);
    r.layer_mask = ~((1u << 7) | (1u << 8));
    EXPECT_MISS(cast(g, r));
    mfp_ground_destroy(g);
}

/* Many rays in one call, each answered on its own; count 0. */
static void test_batch(void **state) {
    (void)state;
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(0, 1, 0), 0), MFP_OK);
    mfp_ray rays[8];
    mfp_hit hits[8];
    for (int i = 0; i < 8; ++i) rays[i] = make_ray(v3(i, 1 + i, 0), DOWN, i % 2 ? 20 : 0.5);
    memset(hits, 0xA5, sizeof hits);
    assert_int_equal(mfp_ground_raycast(rays, hits, 8, g), 0);
    for (int i = 0; i < 8; ++i) {
        if (i % 2) {
            check_contract(&rays[i], &hits[i]);
            assert_int_equal(hits[i].distance, (1 + i) * ONE);
        } else {
            assert_int_equal(hits[i].hit, 0);
        }
    }
    assert_int_equal(mfp_ground_raycast(rays, hits, 0, g), 0);
    assert_int_equal(mfp_ground_raycast(NULL, NULL, 0, g), 0);
    mfp_ground_destroy(g);
}

/* Directions that are not unit: the distance is in units of the direction
   (point = origin + direction * distance, as the contract reads). */
static void test_direction_scale(void **state) {
    (void)state;
    mfp_ground *g = new_ground();
    assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(0, 1, 0), 0), MFP_OK);
    /* (0, -2, 0) from y = 5: t = 2.5. */
    mfp_hit h = cast(g, make_ray(v3(1, 5, 1), v3(0, -2, 0), 10));
    EXPECT_HIT(h, 2.5, 1, 0, 1, 0, 1, 0, 0);
    /* (0, -1/256, 0): t = 1280. */
    h = cast(g, make_ray(v3(1, 5, 1), v3r(0, -256, 0), 2000));
    EXPECT_HIT(h, 1280, 1, 0, 1, 0, 1, 0, 0);
    /* (0, -1 raw, 0) cannot reach 5 m within 32767 units of 1/65536 m. */
    EXPECT_MISS(cast(g, make_ray(v3(1, 5, 1), v3r(0, -1, 0), 32767)));
    /* Huge: (0, -4096 m, 0): t = 5/4096 m, i.e. 80 raw exactly. */
    h = cast(g, make_ray(v3(1, 5, 1), v3(0, -4096, 0), 1));
    assert_int_equal(h.hit, 1);
    assert_int_equal(h.distance, 80);
    assert_int_equal(h.point.y, 0);
    /* The largest direction there is, oblique. */
    h = cast(g, make_ray(v3(1, 5, 1), v3r(INT32_MAX, INT32_MIN + 1, INT32_MAX), 1));
    assert_int_equal(h.hit, 1);
    NEAR(dbl(h.point.y), 0, 2);
    mfp_ground_destroy(g);
}

/* Shapes at the edge of the world, and long rays across it. */
static void test_world_extremes(void **state) {
    (void)state;
    mfp_ground *g = new_ground();
    /* A triangle spanning the world, y = 0. */
    static const mfp_vec3 tri[3] = {{-MAXC, 0, -MAXC}, {MAXC, 0, -MAXC}, {0, 0, MAXC}};
    static const int32_t idx[3] = {0, 1, 2};
    assert_int_equal(mfp_ground_add_triangles(g, tri, 3, idx, 3, 0), MFP_OK);
    /* A 2 x 2 heightfield of 16384 m cells from -16384 (x, z in -16384..0),
       y = 0.5 + (x + 16384) / 16384 (on layer 1). */
    static const mfp_fixed hf[4] = {ONE / 2, 3 * ONE / 2, ONE / 2, 3 * ONE / 2};
    assert_int_equal(mfp_ground_add_heightfield(g, v3(-16384, 0, -16384), MAXC, 2, 2, hf, 1), MFP_OK);
    /* A box the size of the world on layer 2, a plane y = -16384 on layer 3. */
    assert_int_equal(mfp_ground_add_box(g, v3(0, 0, 0), v3r(MAXC, MAXC, MAXC), kIdentity, 2), MFP_OK);
    assert_int_equal(mfp_ground_add_plane(g, v3r(0, -MAXC, 0), v3(0, 1, 0), 3), MFP_OK);

    mfp_ray r = make_ray(v3(100.25, 50, 100.5), DOWN, 100);
    r.layer_mask = 1u << 0;
    EXPECT_HIT(cast(g, r), 50, 100.25, 0, 100.5, 0, 1, 0, 0);
    r.origin = v3(-16383, 50, 16383); /* beside the apex: the edge is at x = -0.5 there */
    EXPECT_MISS(cast(g, r));
    /* The heightfield at x = -8192: 0.5 + 8192 / 16384 = 1; slope 1 / 16384. */
    r = make_ray(v3(-8192, 50, -3), DOWN, 100);
    r.layer_mask = 1u << 1;
    {
        mfp_hit h = cast(g, r);
        const double k = sqrt(1 + 1.0 / (16384.0 * 16384.0));
        EXPECT_HIT(h, 49, -8192, 1, -3, -1.0 / 16384 / k, 1 / k, 0, 2);
    }
    /* The world box from outside its top corner, along the diagonal. */
    r = make_ray(v3r(MAXC + ONE * 2, MAXC + ONE * 2, MAXC + ONE * 2), dir3(-1, -1, -1), 10);
    r.layer_mask = 1u << 2;
    {
        mfp_hit h = cast(g, r);
        assert_int_equal(h.hit, 1);
        NEAR(dbl(h.distance), 2 * sqrt(3.0), 8);
    }
    /* The far plane from the top of the world: 32767 m down. */
    r = make_ray(v3r(MAXC, MAXC - ONE, -MAXC), DOWN, 32767.5);
    r.layer_mask = 1u << 3;
    EXPECT_HIT(cast(g, r), 32767, 16384, -16384, -16384, 0, 1, 0, 0);
    r.max_distance = fx(32766.5);
    EXPECT_MISS(cast(g, r));
    /* A ray from the far corner of the int32 range toward the world. */
    r = make_ray(v3r(INT32_MAX, INT32_MAX, INT32_MAX), dir3(-1, -1, -1), 32767);
    r.layer_mask = ALL;
    {
        mfp_hit h = cast(g, r);
        assert_int_equal(h.hit, 1);
    }
    mfp_ground_destroy(g);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plane_tilted),
        cmocka_unit_test(test_plane_exact),
        cmocka_unit_test(test_plane_wall),
        cmocka_unit_test(test_plane_normal_scale),
        cmocka_unit_test(test_box_axis_aligned),
        cmocka_unit_test(test_box_rotated),
        cmocka_unit_test(test_box_edges),
        cmocka_unit_test(test_box_inside),
        cmocka_unit_test(test_heightfield_cells),
        cmocka_unit_test(test_heightfield_edges),
        cmocka_unit_test(test_heightfield_oblique),
        cmocka_unit_test(test_heightfield_horizontal),
        cmocka_unit_test(test_heightfield_watertight),
        cmocka_unit_test(test_triangle),
        cmocka_unit_test(test_triangle_edges),
        cmocka_unit_test(test_mesh_watertight),
        cmocka_unit_test(test_mesh_nearest_and_misses),
        cmocka_unit_test(test_nearest_of_several),
        cmocka_unit_test(test_ties),
        cmocka_unit_test(test_layers),
        cmocka_unit_test(test_batch),
        cmocka_unit_test(test_direction_scale),
        cmocka_unit_test(test_world_extremes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

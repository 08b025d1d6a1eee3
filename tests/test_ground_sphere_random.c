/* The reference ground's swept spheres on random shapes, against the independent double-precision
 * sweep of tests/support/ground_sphere_oracle.c (which never calls the library), evaluated on the
 * exact fixed-point inputs. Seeded, so every run sweeps the same shapes.
 *
 * Planes, boxes (any rotation), heightfields and triangle meshes; radii 0.005..0.2 m; rays aimed
 * from every side, tilted. Where both hit, the distance and the contact point agree within
 * 1/1024 m and the hit passes mfp's hit check. Where they disagree on hitting at all, the oracle
 * itself must change its mind within 1/1024 m of radius or length (a graze). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ground_sphere_oracle.h"
#include "mfp.h"
#include "test_world.h"

#define ONE MFP_FIXED_ONE
#define TOL (1.0 / 1024.0)
#ifndef SWEEPS_PER_KIND
#define SWEEPS_PER_KIND 1500 /* more with -DSWEEPS_PER_KIND=... */
#endif
#define FIELD 4

static uint64_t rng = 0x9E3779B97F4A7C15u;
static double uniform(double lo, double hi) {
    rng = rng * 6364136223846793005u + 1442695040888963407u;
    return lo + (hi - lo) * (double)(rng >> 11) / 9007199254740992.0;
}
/* The double value of a fixed-point conversion: what the library is given. */
static double q(double v) { return dbl(fx(v)); }
static void to_d(mfp_vec3 v, double out[3]) {
    out[0] = dbl(v.x), out[1] = dbl(v.y), out[2] = dbl(v.z);
}

enum { PLANE, BOX, FIELD_KIND, MESH };

typedef struct shape {
    int kind;
    mfp_vec3 point, normal;              /* plane */
    mfp_vec3 centre, half;               /* box */
    mfp_quat rotation;
    mfp_vec3 origin;                     /* heightfield */
    mfp_fixed cell, heights[FIELD * FIELD];
    mfp_vec3 vertices[6];                /* mesh: two triangles */
} shape;

static void random_shape(int kind, shape *s) {
    memset(s, 0, sizeof *s);
    s->kind = kind;
    if (kind == PLANE) {
        s->point = v3(uniform(-0.5, 0.5), uniform(-0.5, 0.5), uniform(-0.5, 0.5));
        s->normal = v3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        if (s->normal.x == 0 && s->normal.y == 0 && s->normal.z == 0) s->normal.y = ONE;
    } else if (kind == BOX) {
        s->centre = v3(uniform(-0.3, 0.3), uniform(-0.3, 0.3), uniform(-0.3, 0.3));
        s->half = v3(uniform(0.05, 0.6), uniform(0.05, 0.6), uniform(0.05, 0.6));
        double c[4], len = 0;
        for (int i = 0; i < 4; ++i) c[i] = uniform(-1, 1), len += c[i] * c[i];
        len = sqrt(len);
        const mfp_quat rot = {fx(c[0] / len), fx(c[1] / len), fx(c[2] / len), fx(c[3] / len)};
        s->rotation = rot;
    } else if (kind == FIELD_KIND) {
        s->cell = fx(uniform(0.2, 0.6));
        const double extent = dbl(s->cell) * (FIELD - 1);
        s->origin = v3(-extent / 2 + uniform(-0.2, 0.2), uniform(-0.3, 0.3), -extent / 2 + uniform(-0.2, 0.2));
        for (int k = 0; k < FIELD * FIELD; ++k) s->heights[k] = fx(uniform(-0.3, 0.3));
    } else {
        for (int k = 0; k < 6; ++k) s->vertices[k] = v3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    }
}

static mfp_ground *build(const shape *s) {
    mfp_ground *g = NULL;
    assert_int_equal(mfp_ground_create(NULL, &g), MFP_OK);
    static const int32_t idx[6] = {0, 1, 2, 3, 4, 5};
    mfp_status st = MFP_OK;
    if (s->kind == PLANE) st = mfp_ground_add_plane(g, s->point, s->normal, 0);
    if (s->kind == BOX) st = mfp_ground_add_box(g, s->centre, s->half, s->rotation, 0);
    if (s->kind == FIELD_KIND) st = mfp_ground_add_heightfield(g, s->origin, s->cell, FIELD, FIELD, s->heights, 0);
    if (s->kind == MESH) st = mfp_ground_add_triangles(g, s->vertices, 6, idx, 6, 0);
    assert_int_equal(st, MFP_OK);
    return g;
}

/* Each triangle's own first contact, from the last oracle() call: where two triangles of a crease
   are touched within rounding of the same distance, either contact is right. */
static gso_hit alternatives[2 * (FIELD - 1) * (FIELD - 1)];
static int alternative_count;

/* The oracle's sweep of the shape: GSO_TOUCHING, GSO_MISS or GSO_HIT (*hit filled). */
static int oracle(const shape *s, const gso_sweep *sw, gso_hit *hit) {
    hit->t = sw->tmax + 1;
    if (s->kind == PLANE) {
        double p[3], n[3];
        to_d(s->point, p), to_d(s->normal, n);
        return gso_plane(sw, p, n, hit);
    }
    if (s->kind == BOX) {
        double c[3], h[3];
        to_d(s->centre, c), to_d(s->half, h);
        const double rot[4] = {dbl(s->rotation.x), dbl(s->rotation.y), dbl(s->rotation.z), dbl(s->rotation.w)};
        return gso_box(sw, c, h, rot, hit);
    }
    /* Triangles: touching any one means the shape is not hit. */
    double tri[2 * (FIELD - 1) * (FIELD - 1)][3][3];
    int count = 0;
    if (s->kind == MESH) {
        for (int k = 0; k < 6; ++k) to_d(s->vertices[k], tri[k / 3][k % 3]);
        count = 2;
    } else {
        for (int r = 0; r + 1 < FIELD; ++r)
            for (int c = 0; c + 1 < FIELD; ++c) {
                double v[4][3];
                const int cc[4] = {c, c + 1, c + 1, c}, rr[4] = {r, r, r + 1, r + 1};
                for (int k = 0; k < 4; ++k) {
                    v[k][0] = dbl(s->origin.x) + cc[k] * dbl(s->cell);
                    v[k][1] = dbl(s->origin.y) + dbl(s->heights[rr[k] * FIELD + cc[k]]);
                    v[k][2] = dbl(s->origin.z) + rr[k] * dbl(s->cell);
                }
                memcpy(tri[count][0], v[0], sizeof v[0]), memcpy(tri[count][1], v[1], sizeof v[0]);
                memcpy(tri[count][2], v[2], sizeof v[0]), ++count;
                memcpy(tri[count][0], v[0], sizeof v[0]), memcpy(tri[count][1], v[2], sizeof v[0]);
                memcpy(tri[count][2], v[3], sizeof v[0]), ++count;
            }
    }
    int result = GSO_MISS;
    alternative_count = 0;
    for (int k = 0; k < count; ++k) {
        gso_hit own;
        own.t = sw->tmax + 1;
        const int one = gso_triangle(sw, tri[k][0], tri[k][1], tri[k][2], &own);
        if (one == GSO_TOUCHING) return GSO_TOUCHING;
        if (one != GSO_HIT) continue;
        alternatives[alternative_count++] = own;
        if (own.t < hit->t) *hit = own;
        result = GSO_HIT;
    }
    return result;
}

static double point_error(const double p[3], const gso_hit *h) {
    double e = 0;
    for (int i = 0; i < 3; ++i) e = fmax(e, fabs(p[i] - h->point[i]));
    return e;
}

static int oracle_hits(const shape *s, gso_sweep sw, double dr, double dl) {
    gso_hit h;
    sw.r += dr;
    sw.tmax += dl;
    return oracle(s, &sw, &h) == GSO_HIT;
}

static void test_random_shapes_match_the_oracle(void **state) {
    (void)state;
    int sweeps = 0, both = 0, neither = 0, grazes = 0;
    double worst_t = 0, worst_point = 0;
    for (int kind = 0; kind < 4; ++kind) {
        shape s;
        mfp_ground *g = NULL;
        for (int k = 0; k < SWEEPS_PER_KIND; ++k) {
            if (k % 25 == 0) {
                if (g) mfp_ground_destroy(g);
                random_shape(kind, &s);
                g = build(&s);
            }
            /* From 2.5 m away on a random side (half of them from above), at a point near the
               shape. */
            double from[3] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)}, len = 0;
            if (k % 2 == 0) from[1] = fabs(from[1]) + 1;
            for (int i = 0; i < 3; ++i) len += from[i] * from[i];
            len = sqrt(len);
            double o[3], aim[3], d[3], dl = 0;
            for (int i = 0; i < 3; ++i) {
                o[i] = q(2.5 * from[i] / len);
                aim[i] = uniform(-0.6, 0.6);
                d[i] = aim[i] - o[i];
                dl += d[i] * d[i];
            }
            dl = sqrt(dl);
            mfp_ray ray;
            memset(&ray, 0, sizeof ray);
            ray.origin = v3(o[0], o[1], o[2]);
            ray.direction = v3(d[0] / dl, d[1] / dl, d[2] / dl);
            ray.max_distance = fx(uniform(1.5, 4.5));
            ray.radius = fx(uniform(0.005, 0.2));
            ray.layer_mask = 1;
            gso_sweep sw;
            to_d(ray.origin, sw.o), to_d(ray.direction, sw.d);
            sw.r = dbl(ray.radius), sw.tmax = dbl(ray.max_distance);
            gso_hit want;
            const int expected = oracle(&s, &sw, &want);
            mfp_hit got;
            memset(&got, 0, sizeof got);
            assert_int_equal(mfp_ground_raycast(&ray, &got, 1, g), 0);
            ++sweeps;
            if ((expected == GSO_HIT) != (got.hit == 1)) {
                /* A graze: the oracle's own verdict flips within the tolerance. */
                const int lo = oracle_hits(&s, sw, -TOL, -TOL), hi = oracle_hits(&s, sw, TOL, TOL);
                const int lo2 = oracle_hits(&s, sw, -TOL, TOL), hi2 = oracle_hits(&s, sw, TOL, -TOL);
                if (lo == hi && lo2 == hi2 && lo == lo2)
                    fail_msg("kind %d sweep %d: library %s, oracle %d (t %.6f)", kind, k, got.hit ? "hits" : "misses",
                             expected, want.t);
                ++grazes;
                continue;
            }
            if (!got.hit) {
                ++neither;
                continue;
            }
            ++both;
            const double dt = fabs(dbl(got.distance) - want.t);
            double p[3];
            to_d(got.point, p);
            double dp = point_error(p, &want);
            /* Triangles: the contact of any triangle touched as early (within the tolerance). */
            if (s.kind == FIELD_KIND || s.kind == MESH)
                for (int a = 0; a < alternative_count; ++a)
                    if (fabs(alternatives[a].t - want.t) <= TOL) dp = fmin(dp, point_error(p, &alternatives[a]));
            worst_t = fmax(worst_t, dt);
            worst_point = fmax(worst_point, dp);
            if (dt > TOL || dp > TOL)
                fail_msg("kind %d sweep %d: distance %.6f vs %.6f, point off by %.6f", kind, k, dbl(got.distance), want.t,
                         dp);
            /* mfp's hit check. */
            double gap = 0, facing = 0;
            const double n[3] = {dbl(got.normal.x), dbl(got.normal.y), dbl(got.normal.z)};
            for (int i = 0; i < 3; ++i) {
                const double c = sw.o[i] + sw.d[i] * dbl(got.distance);
                gap += (p[i] - c) * (p[i] - c);
                facing += n[i] * sw.d[i];
            }
            assert_true(sqrt(gap) <= sw.r + 1.0 / 256.0);
            assert_true(facing <= 0 && (n[0] != 0 || n[1] != 0 || n[2] != 0));
        }
        mfp_ground_destroy(g);
    }
    printf("%d sweeps: %d hits agree (worst distance %.2e m, point %.2e m), %d misses agree, %d grazes\n", sweeps,
           both, worst_t, worst_point, neither, grazes);
    assert_true(both > sweeps / 3);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_shapes_match_the_oracle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

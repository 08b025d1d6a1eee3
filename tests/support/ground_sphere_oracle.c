/* See ground_sphere_oracle.h. */
#include "ground_sphere_oracle.h"

#include <math.h>
#include <string.h>

static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void sub(const double a[3], const double b[3], double out[3]) {
    for (int i = 0; i < 3; ++i) out[i] = a[i] - b[i];
}
static void cross(const double a[3], const double b[3], double out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}
static void at(const gso_sweep *s, double t, double out[3]) {
    for (int i = 0; i < 3; ++i) out[i] = s->o[i] + s->d[i] * t;
}
static double distance(const double a[3], const double b[3]) {
    double v[3];
    sub(a, b, v);
    return sqrt(dot(v, v));
}

/* The closest point of segment ab to p. */
static void closest_on_segment(const double a[3], const double b[3], const double p[3], double out[3]) {
    double e[3], m[3];
    sub(b, a, e);
    sub(p, a, m);
    const double ee = dot(e, e);
    double u = ee > 0 ? dot(m, e) / ee : 0;
    u = u < 0 ? 0 : (u > 1 ? 1 : u);
    for (int i = 0; i < 3; ++i) out[i] = a[i] + e[i] * u;
}

/* Keeps the contact at t with point p when nearer; the normal from p toward the centre. */
static void keep(const gso_sweep *s, double t, const double p[3], gso_hit *best) {
    if (!(t < best->t) || t < 0 || t > s->tmax) return;
    double c[3];
    at(s, t, c);
    double n[3];
    sub(c, p, n);
    const double len = sqrt(dot(n, n));
    best->t = t;
    memcpy(best->point, p, sizeof best->point);
    for (int i = 0; i < 3; ++i) best->normal[i] = len > 0 ? n[i] / len : 0;
}

/* The smaller root of |m + v t|^2 = r^2, if any. */
static int entry_root(const double m[3], const double v[3], double r, double *t) {
    const double a = dot(v, v), b = dot(m, v), c = dot(m, m) - r * r;
    const double disc = b * b - a * c;
    if (a <= 0 || disc < 0) return 0;
    *t = (-b - sqrt(disc)) / a;
    return 1;
}

static void vertex(const gso_sweep *s, const double p[3], gso_hit *best) {
    double m[3], t;
    sub(s->o, p, m);
    if (entry_root(m, s->d, s->r, &t)) keep(s, t, p, best);
}

/* The infinite cylinder around ab, kept when the contact's foot is on the segment. */
static void edge(const gso_sweep *s, const double a[3], const double b[3], gso_hit *best) {
    double e[3], m[3], mp[3], dp[3];
    sub(b, a, e);
    const double len = sqrt(dot(e, e));
    if (len <= 0) return;
    for (int i = 0; i < 3; ++i) e[i] /= len;
    sub(s->o, a, m);
    const double me = dot(m, e), de = dot(s->d, e);
    for (int i = 0; i < 3; ++i) {
        mp[i] = m[i] - e[i] * me;
        dp[i] = s->d[i] - e[i] * de;
    }
    double t;
    if (!entry_root(mp, dp, s->r, &t)) return;
    const double u = me + de * t;
    if (u < 0 || u > len) return;
    double foot[3];
    for (int i = 0; i < 3; ++i) foot[i] = a[i] + e[i] * u;
    keep(s, t, foot, best);
}

/* Where the centre comes within r of the plane through p with unit normal n, from its side. */
static int plane_time(const gso_sweep *s, const double p[3], const double n[3], double *t, double *side) {
    double m[3];
    sub(s->o, p, m);
    *side = dot(m, n);
    const double v = dot(s->d, n);
    if (fabs(*side) <= s->r || v == 0 || (*side > 0) == (v > 0)) return 0;
    *t = (fabs(*side) - s->r) / fabs(v);
    return 1;
}

int gso_plane(const gso_sweep *s, const double point[3], const double normal[3], gso_hit *best) {
    double n[3];
    const double len = sqrt(dot(normal, normal));
    for (int i = 0; i < 3; ++i) n[i] = normal[i] / len;
    double m[3];
    sub(s->o, point, m);
    if (fabs(dot(m, n)) <= s->r) return GSO_TOUCHING;
    double t, side;
    if (!plane_time(s, point, n, &t, &side) || t > s->tmax) return GSO_MISS;
    const double before = best->t;
    double c[3], p[3];
    at(s, t, c);
    for (int i = 0; i < 3; ++i) p[i] = c[i] - n[i] * (side > 0 ? s->r : -s->r);
    keep(s, t, p, best);
    return best->t < before ? GSO_HIT : GSO_MISS;
}

/* Whether p, in the plane of abc (unit normal n), lies in the triangle. */
static int inside(const double a[3], const double b[3], const double c[3], const double n[3], const double p[3]) {
    const double *v[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
        double e[3], m[3], x[3];
        sub(v[(k + 1) % 3], v[k], e);
        sub(p, v[k], m);
        cross(e, m, x);
        if (dot(x, n) < 0) return 0;
    }
    return 1;
}

int gso_triangle(const gso_sweep *s, const double a[3], const double b[3], const double c[3], gso_hit *best) {
    double e1[3], e2[3], n[3];
    sub(b, a, e1);
    sub(c, a, e2);
    cross(e1, e2, n);
    const double len = sqrt(dot(n, n));
    const double *v[3] = {a, b, c};
    /* Touching at the start: the closest point of the triangle to o within r. */
    double nearest = INFINITY;
    for (int k = 0; k < 3; ++k) {
        double q[3];
        closest_on_segment(v[k], v[(k + 1) % 3], s->o, q);
        const double dist = distance(q, s->o);
        if (dist < nearest) nearest = dist;
    }
    if (len > 0) {
        for (int i = 0; i < 3; ++i) n[i] /= len;
        double m[3], foot[3];
        sub(s->o, a, m);
        const double side = dot(m, n);
        for (int i = 0; i < 3; ++i) foot[i] = s->o[i] - n[i] * side;
        if (inside(a, b, c, n, foot) && fabs(side) < nearest) nearest = fabs(side);
    }
    if (nearest <= s->r) return GSO_TOUCHING;
    const double before = best->t;
    if (len > 0) {
        double t, side;
        if (plane_time(s, a, n, &t, &side)) {
            double centre[3], p[3];
            at(s, t, centre);
            for (int i = 0; i < 3; ++i) p[i] = centre[i] - n[i] * (side > 0 ? s->r : -s->r);
            if (inside(a, b, c, n, p)) keep(s, t, p, best);
        }
    }
    for (int k = 0; k < 3; ++k) {
        edge(s, v[k], v[(k + 1) % 3], best);
        vertex(s, v[k], best);
    }
    return best->t < before ? GSO_HIT : GSO_MISS;
}

/* The columns of the rotation matrix of q / |q|: the box's axes. */
static void box_axes(const double q[4], double axis[3][3]) {
    const double l = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double x = q[0] / l, y = q[1] / l, z = q[2] / l, w = q[3] / l;
    const double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                            {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                            {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
    for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 3; ++i) axis[a][i] = m[i][a];
}

/* A box is its six faces as pairs of triangles: the same sweep, touching included. */
int gso_box(const gso_sweep *s, const double centre[3], const double half[3], const double q[4], gso_hit *best) {
    double axis[3][3], corner[8][3];
    box_axes(q, axis);
    for (int k = 0; k < 8; ++k)
        for (int i = 0; i < 3; ++i) {
            corner[k][i] = centre[i];
            for (int a = 0; a < 3; ++a) corner[k][i] += ((k >> a) & 1 ? 1 : -1) * half[a] * axis[a][i];
        }
    /* Inside the box at the start: touching too. */
    int inside_box = 1;
    for (int a = 0; a < 3; ++a) {
        double m[3];
        sub(s->o, centre, m);
        if (fabs(dot(m, axis[a])) > half[a]) inside_box = 0;
    }
    if (inside_box) return GSO_TOUCHING;
    /* Each face: the corners with bit a fixed, in cyclic order. */
    static const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    gso_hit local = *best;
    for (int f = 0; f < 6; ++f) {
        const double *p[4] = {corner[faces[f][0]], corner[faces[f][1]], corner[faces[f][2]], corner[faces[f][3]]};
        if (gso_triangle(s, p[0], p[1], p[2], &local) == GSO_TOUCHING ||
            gso_triangle(s, p[0], p[2], p[3], &local) == GSO_TOUCHING)
            return GSO_TOUCHING;
    }
    const int hit = local.t < best->t;
    if (hit) *best = local;
    return hit ? GSO_HIT : GSO_MISS;
}

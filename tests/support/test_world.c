#include "test_world.h"

#include <math.h>
#include <string.h>

#define TEST_PI 3.14159265358979323846

void test_world_init(test_world *w) {
    memset(w, 0, sizeof *w);
    w->gap_begin = w->gap_end = 0;
}

void test_world_add_plane(test_world *w, double px, double py, double pz, double nx, double ny, double nz,
                          int layer) {
    test_plane *p = &w->planes[w->plane_count++];
    double len = sqrt(nx * nx + ny * ny + nz * nz);
    p->point[0] = px, p->point[1] = py, p->point[2] = pz;
    p->normal[0] = nx / len, p->normal[1] = ny / len, p->normal[2] = nz / len;
    p->layer = layer;
    p->zmin = p->zmax = 0;
    p->velocity[0] = p->velocity[1] = p->velocity[2] = 0;
}

void test_world_limit_last(test_world *w, double zmin, double zmax) {
    test_plane *p = &w->planes[w->plane_count - 1];
    p->zmin = zmin;
    p->zmax = zmax;
}

static double dot_d(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

int32_t test_world_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    test_world *w = (test_world *)user;
    w->calls++;
    w->last_count = count;
    for (int32_t i = 0; i < count && i < TEST_WORLD_MAX_RAYS; ++i) w->last_rays[i] = rays[i];
    if (w->fail) return w->fail;
    for (int32_t i = 0; i < count; ++i) {
        const mfp_ray *r = &rays[i];
        double o[3] = {dbl(r->origin.x), dbl(r->origin.y), dbl(r->origin.z)};
        double d[3] = {dbl(r->direction.x), dbl(r->direction.y), dbl(r->direction.z)};
        double max = dbl(r->max_distance);
        double radius = dbl(r->radius);
        double best = max + 1;
        const test_plane *hit = NULL;
        memset(&hits[i], 0, sizeof hits[i]);
        if (o[2] >= w->gap_begin && o[2] < w->gap_end) continue;
        for (int p = 0; p < w->plane_count; ++p) {
            const test_plane *pl = &w->planes[p];
            if (!(r->layer_mask & (1u << pl->layer))) continue;
            if (pl->zmax > pl->zmin && (o[2] < pl->zmin || o[2] >= pl->zmax)) continue;
            double denom = dot_d(d, pl->normal);
            if (fabs(denom) < 1e-12) continue;
            double diff[3] = {o[0] - pl->point[0], o[1] - pl->point[1], o[2] - pl->point[2]};
            double start = dot_d(diff, pl->normal); /* the centre's height over the plane at t = 0 */
            if (fabs(start) < radius) continue;     /* starts overlapping it */
            double side = start >= 0 ? 1 : -1;
            double t = (side * radius - start) / denom;
            if (t < 0 || t > max || t >= best) continue;
            best = t;
            hit = pl;
        }
        if (!hit) continue;
        double sign = dot_d(d, hit->normal) > 0 ? -1 : 1;
        hits[i].hit = 1;
        hits[i].distance = fx(best);
        hits[i].point = v3(o[0] + d[0] * best - sign * hit->normal[0] * radius,
                           o[1] + d[1] * best - sign * hit->normal[1] * radius,
                           o[2] + d[2] * best - sign * hit->normal[2] * radius);
        hits[i].normal = v3(sign * hit->normal[0], sign * hit->normal[1], sign * hit->normal[2]);
        hits[i].surface_velocity = v3(hit->velocity[0], hit->velocity[1], hit->velocity[2]);
    }
    return 0;
}

mfp_fixed fx(double v) { return mfp_fixed_from_double(v); }
double dbl(mfp_fixed v) { return mfp_fixed_to_double(v); }
mfp_vec3 v3(double x, double y, double z) {
    mfp_vec3 v = {fx(x), fx(y), fx(z)};
    return v;
}

mfp_quat quat_axis_angle(double ax, double ay, double az, double degrees) {
    double len = sqrt(ax * ax + ay * ay + az * az);
    double h = degrees * TEST_PI / 360.0;
    double s = sin(h) / len;
    mfp_quat q = {fx(ax * s), fx(ay * s), fx(az * s), fx(cos(h))};
    return q;
}

void rotate_d(mfp_quat q, const double v[3], double out[3]) {
    double x = dbl(q.x), y = dbl(q.y), z = dbl(q.z), w = dbl(q.w);
    double n = sqrt(x * x + y * y + z * z + w * w);
    x /= n, y /= n, z /= n, w /= n;
    /* t = 2 u x v; v' = v + w t + u x t */
    double t[3] = {2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])};
    out[0] = v[0] + w * t[0] + (y * t[2] - z * t[1]);
    out[1] = v[1] + w * t[1] + (z * t[0] - x * t[2]);
    out[2] = v[2] + w * t[2] + (x * t[1] - y * t[0]);
}

double angle_between_deg(const double a[3], const double b[3]) {
    double c = dot_d(a, b) / sqrt(dot_d(a, a) * dot_d(b, b));
    if (c > 1) c = 1;
    if (c < -1) c = -1;
    return acos(c) * 180.0 / TEST_PI;
}

mfp_context *test_context(test_world *w) { return test_context_with(w, NULL); }

mfp_context *test_context_with(test_world *w, const mfp_allocator *a) {
    mfp_context_def def;
    mfp_context_def_default(&def);
    def.raycast = test_world_raycast;
    def.raycast_user = w;
    def.allocator = a;
    mfp_context *ctx = NULL;
    if (mfp_context_create(&def, &ctx) != MFP_OK) return NULL;
    return ctx;
}

mfp_character *test_character(mfp_context *ctx, const int32_t *ids, int count, limb_tuner tune) {
    mfp_limb_def limbs[MFP_LIMB_COUNT];
    for (int i = 0; i < count; ++i) {
        mfp_limb_def_default(&limbs[i], ids[i]);
        if (tune) tune(&limbs[i]);
    }
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.limb_count = count;
    def.limbs = limbs;
    mfp_character *ch = NULL;
    if (mfp_character_create(ctx, &def, &ch) != MFP_OK) return NULL;
    return ch;
}

void test_frame_set_limb(mfp_frame_input *in, int limb, mfp_vec3 foot, mfp_quat rot) {
    mfp_limb_pose *p = &in->limbs[limb];
    p->foot_position = foot;
    p->foot_rotation = rot;
    p->knee_position = foot;
    p->knee_position.y += fx(0.45);
    p->hip_position = foot;
    p->hip_position.y += fx(0.9);
}

mfp_frame_input test_frame(double dt, mfp_vec3 foot, mfp_quat rot) {
    mfp_frame_input in;
    memset(&in, 0, sizeof in);
    in.struct_size = sizeof in;
    in.dt = fx(dt);
    in.root_rotation.w = MFP_FIXED_ONE;
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) test_frame_set_limb(&in, l, foot, rot);
    return in;
}

mfp_frame_output test_output(void) {
    mfp_frame_output out;
    memset(&out, 0, sizeof out);
    out.struct_size = sizeof out;
    return out;
}

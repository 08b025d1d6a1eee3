/* An analytic test ground for scenario tests: planes intersected in double
   precision, so expectations come from geometry, not from mfp's own ray
   caster. Also records what the library asked for. */
#ifndef MFP_TEST_WORLD_H
#define MFP_TEST_WORLD_H

#include "mfp.h"

#define TEST_WORLD_MAX_PLANES 8
#define TEST_WORLD_MAX_RAYS 64

typedef struct test_plane {
    double point[3];
    double normal[3]; /* unit */
    int layer;
    /* When zmax > zmin, only rays whose origin z is in [zmin, zmax) see it. */
    double zmin, zmax;
    double velocity[3]; /* reported as every hit's surface_velocity (0 unless set) */
} test_plane;

typedef struct test_world {
    test_plane planes[TEST_WORLD_MAX_PLANES];
    int plane_count;
    /* Rays whose origin z lies in [gap_begin, gap_end) see no ground. */
    double gap_begin, gap_end;
    int fail; /* non-zero: the callback returns this */
    /* What the last call asked. */
    int calls;
    int last_count;
    mfp_ray last_rays[TEST_WORLD_MAX_RAYS];
} test_world;

void test_world_init(test_world *w);
/* A plane through point with the given normal (normalised here). */
void test_world_add_plane(test_world *w, double px, double py, double pz, double nx, double ny, double nz,
                          int layer);
/* Limits the last plane added to rays starting at z in [zmin, zmax). */
void test_world_limit_last(test_world *w, double zmin, double zmax);
/* Rays and spheres (mfp_ray.radius > 0), in double: a sphere stops where it first touches a plane
   (one it overlaps at the start is not seen), its hit point the contact on the plane. */
int32_t test_world_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user);

/* Conversions for expectations. */
mfp_fixed fx(double v);
double dbl(mfp_fixed v);
mfp_vec3 v3(double x, double y, double z);
mfp_quat quat_axis_angle(double ax, double ay, double az, double degrees);
/* q * v * conj(q), in double. */
void rotate_d(mfp_quat q, const double v[3], double out[3]);
double angle_between_deg(const double a[3], const double b[3]);

/* A context on w with allocator a (NULL: malloc/free; tests count with
   counting_allocator.h). */
mfp_context *test_context_with(test_world *w, const mfp_allocator *a);

/* A context on w and a character with limbs[0..count) (ids given), every
   limb at its defaults except what `tune` changes (may be NULL). */
typedef void (*limb_tuner)(mfp_limb_def *def);
mfp_context *test_context(test_world *w);
mfp_character *test_character(mfp_context *ctx, const int32_t *ids, int count, limb_tuner tune);

/* A frame with dt, root at the origin (identity rotation) and every limb's
   ankle at `foot` with rotation `rot`, knee 0.45 above it, hip 0.9 above. */
mfp_frame_input test_frame(double dt, mfp_vec3 foot, mfp_quat rot);
void test_frame_set_limb(mfp_frame_input *in, int limb, mfp_vec3 foot, mfp_quat rot);
mfp_frame_output test_output(void);

#endif

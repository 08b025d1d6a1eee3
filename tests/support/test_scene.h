/* A test world, a context on it and one character: the fixture of the
   scenario tests, with geometric assertions. Include after <cmocka.h>. */
#ifndef MFP_TEST_SCENE_H
#define MFP_TEST_SCENE_H

#include "mfp.h"
#include "test_world.h"

#define DT (1.0 / 60.0)
#define PI 3.14159265358979323846
#define ULP (1.0 / 65536.0)
/* Angles from the fixed-point pipeline: the quaternions carry 2^-16
   resolution, so a few thousandths of a degree; the spec asks for 0.1. */
#define ANGLE_TOL 0.1

extern const double X_AXIS[3], Y_AXIS[3], Z_AXIS[3];

typedef struct scene {
    test_world world;
    mfp_context *ctx;
    mfp_character *ch;
} scene;

void scene_open(scene *s, const int32_t *ids, int count, limb_tuner tune);
/* The same on the floor y = 0 (layer 0), the scene most tests stand on. */
void scene_open_on_floor(scene *s, const int32_t *ids, int count, limb_tuner tune);
/* A frame of DT with every ankle at (x, y, z), unturned. */
mfp_frame_input standing_at(double x, double y, double z);
void scene_close(scene *s);
/* One mfp_step, asserting MFP_OK. */
mfp_frame_output step(scene *s, const mfp_frame_input *in);
/* One mfp_step of ch, asserting MFP_OK. */
mfp_frame_output step_character(mfp_character *ch, const mfp_frame_input *in);
/* n steps with the same input; the last output. */
mfp_frame_output step_character_n(mfp_character *ch, const mfp_frame_input *in, int n);
/* Replaces the character's pelvis definition, asserting MFP_OK. */
void set_pelvis_def(mfp_character *ch, const mfp_pelvis_def *def);
/* The character's state hash, asserting MFP_OK. */
uint64_t hash_of(const mfp_character *ch);
/* 30 steps: long enough for any default transition to finish. */
mfp_frame_output settle(scene *s, const mfp_frame_input *in);

/* Elevation in degrees of q * axis out of the plane normal to up. */
double elevation_deg(mfp_quat q, const double axis[3], const double up[3]);
/* Heading in degrees of q * (0,0,1) about +Y (0 = +Z, 90 = +X). */
double yaw_deg(mfp_quat q);

void assert_near_at(double got, double expected, double tol, const char *file, int line);
#define assert_near(got, expected, tol) assert_near_at((got), (expected), (tol), __FILE__, __LINE__)
#define assert_vec_near(v, ex, ey, ez, tol)      \
    do {                                         \
        assert_near(dbl((v).x), (ex), (tol));    \
        assert_near(dbl((v).y), (ey), (tol));    \
        assert_near(dbl((v).z), (ez), (tol));    \
    } while (0)

#endif

/* One context on the reference ground (mfp_ground) and a character on it: the fixture of the
   body alignment tests, whose ground is the library's own ray caster (its planes and triangles
   are exact to Q16.16, so the contacts lie on the geometry the tests compute in double).
   Include after <cmocka.h>. */
#ifndef MFP_GROUND_SCENE_H
#define MFP_GROUND_SCENE_H

#include "double_quat.h"
#include "mfp.h"
#include "test_scene.h"
#include "test_world.h"

typedef struct ground_scene {
    mfp_ground *ground;
    mfp_context *ctx;
    mfp_character *ch;
    int32_t shapes; /* how many shapes the ground holds: the next one's number */
} ground_scene;

/* An empty ground, a context casting into it and a character of limbs ids[0..count), each at its
   defaults but what `tune` changes (may be NULL). */
void ground_scene_open(ground_scene *s, const int32_t *ids, int count, limb_tuner tune);
/* The same on the plane through the origin with normal n, with the given pelvis definition. */
void ground_scene_open_on_plane(ground_scene *s, const int32_t *ids, int count, limb_tuner tune, dvec n,
                                mfp_pelvis_def pelvis);
void ground_scene_close(ground_scene *s);

/* The plane through `point` with the given normal (any length). */
void ground_scene_add_plane(ground_scene *s, dvec point, dvec normal);
/* The part of the plane through the origin with that normal (y not 0) over x in -2..2 and z in
   [z_from, z_to], as two triangles; returns its shape number (for mfp_ground_move_shape). */
int32_t ground_scene_add_patch(ground_scene *s, dvec normal, double z_from, double z_to);
/* The height of that plane over (x, z). */
double plane_height(dvec normal, double x, double z);

/* The default pelvis with align_body on, turning at `speed` deg/s up to `limit` degrees. */
mfp_pelvis_def aligning_pelvis(double speed, double limit);

#endif

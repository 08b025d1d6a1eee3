/* The scene both callers of the growth test step: the characters' settings and their walking
   poses, frame by frame. Each translation unit compiles these static functions against its own
   mfp.h (caller_2_0.c the real one, test_growth.c the generated future one), so the 2.0 caller's
   short structs and the future caller's long ones get the same values field by field. */
#ifndef MFP_GROWTH_SCENE_H
#define MFP_GROWTH_SCENE_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "mfp.h"

#define SCENE_CHARACTERS 3
#define SCENE_FRAMES 420
#define SCENE_RETUNE_FRAME 200 /* both callers re-tune a limb and a pelvis here */
#define SCENE_DT (1.0 / 60.0)
#define SCENE_MAX_RAYS (6 * MFP_LIMB_COUNT * SCENE_CHARACTERS)

/* Character 0: a biped with the pelvis, the leg solve and the 2.0 limb settings; 1: a quadruped
   aligning its body, with sphere casts; 2: three limbs aligning fast and far, planting off. */
static const int32_t kSceneLimbs[SCENE_CHARACTERS][MFP_LIMB_COUNT] = {{0, 1}, {0, 1, 2, 3}, {0, 1, 2}};
static const int kSceneLimbCount[SCENE_CHARACTERS] = {2, 4, 3};

static inline mfp_fixed scene_fx(double v) { return mfp_fixed_from_double(v); }

/* Room for any struct of the library, whatever header it was built with. */
typedef union scene_scratch {
    mfp_context_def context;
    mfp_limb_def limb;
    mfp_pelvis_def pelvis;
    mfp_character_def character;
    unsigned char bytes[1024];
} scene_scratch;

/* A struct of the caller's own size filled with every default: the library's *_default functions
   write only the 2.0 part (and struct_size the 2.0 size; test_growth.c checks they write nothing
   past it), so they fill zeroed scratch room and the caller keeps its own part, with its own
   struct_size (every struct_size is the first field): the appended field's default is 0. */
static inline void scene_keep(void *own, uint32_t own_size, const scene_scratch *filled) {
    memcpy(own, filled, own_size);
    memcpy(own, &own_size, sizeof own_size);
}
static inline void scene_context_default(mfp_context_def *d) {
    scene_scratch s;
    memset(&s, 0, sizeof s);
    mfp_context_def_default(&s.context);
    scene_keep(d, sizeof *d, &s);
}
static inline void scene_limb_default(mfp_limb_def *d, int32_t limb) {
    scene_scratch s;
    memset(&s, 0, sizeof s);
    mfp_limb_def_default(&s.limb, limb);
    scene_keep(d, sizeof *d, &s);
}
static inline void scene_pelvis_default(mfp_pelvis_def *d) {
    scene_scratch s;
    memset(&s, 0, sizeof s);
    mfp_pelvis_def_default(&s.pelvis);
    scene_keep(d, sizeof *d, &s);
}
static inline void scene_character_default(mfp_character_def *d) {
    scene_scratch s;
    memset(&s, 0, sizeof s);
    mfp_character_def_default(&s.character);
    scene_keep(d, sizeof *d, &s);
}

/* Limb i of character c: defaults, then what that character turns on. */
static inline void scene_limb(mfp_limb_def *d, int c, int i) {
    const int32_t id = kSceneLimbs[c][i];
    scene_limb_default(d, id);
    if (c == 0) {
        d->solve_leg = 1;
        d->leg_soften = scene_fx(0.3);
        d->sole_on_slope = 1;
        d->height_smoothing_time = scene_fx(0.05);
        d->rotation_smoothing_time = scene_fx(0.08);
        d->disable_plant_speed = scene_fx(3.0);
        d->transition_curve = 1;
        d->debug_rays = id == MFP_LIMB_LEFT_FOOT;
    } else if (c == 1) {
        d->foot_radius = scene_fx(0.03);
        d->solve_leg = id < MFP_LIMB_LEFT_HAND;
        d->auto_extra_ray_distance = 1;
    } else {
        d->plant_foot = 0;
        d->ik_hint_offset = (mfp_vec3){0, 0, scene_fx(0.2)};
    }
}

static inline void scene_pelvis(mfp_pelvis_def *d, int c) {
    scene_pelvis_default(d);
    d->adjust_vertically = 1;
    d->max_leg_length = scene_fx(0.8); /* shorter than the legs of scene_pose: the pelvis lowers */
    if (c == 0) {
        d->damp = 1;
        d->damp_time = scene_fx(0.1);
        d->max_offset = scene_fx(0.06);
    } else {
        d->align_body = 1;
        d->align_speed = scene_fx(c == 1 ? 120 : 3600);
        d->align_limit = scene_fx(c == 1 ? 20 : 45);
    }
}

/* What both callers change at SCENE_RETUNE_FRAME: character 0's left foot, character 1's pelvis. */
static inline void scene_retuned_limb(mfp_limb_def *d) {
    scene_limb(d, 0, 0);
    d->foot_rotation_limit = scene_fx(30);
    d->extra_ray_distance = scene_fx(0.1);
}
static inline void scene_retuned_pelvis(mfp_pelvis_def *d) {
    scene_pelvis(d, 1);
    d->align_limit = scene_fx(10);
    d->damp = 1;
    d->damp_time = 0;
}

static inline mfp_vec3 scene_point(double x, double y, double z) {
    return (mfp_vec3){scene_fx(x), scene_fx(y), scene_fx(z)};
}

/* Character c's pose at frame f, every field but struct_size: its lane is x = 1.5 c; it walks
   along +z at 1.5 m/s in a trot (diagonal limbs together), each limb swinging 0.5 m and lifting
   0.15 m, from a hip 0.85 m above its sole. */
static inline void scene_pose(mfp_frame_input *in, int c, int f) {
    const double pi = 3.14159265358979323846;
    const double t = f * SCENE_DT, x = 1.5 * c, z = 0.3 + 1.5 * t;
    const double yaw = c == 2 ? 0.2 * sin(t) : 0; /* the third one weaves */
    in->dt = scene_fx(SCENE_DT);
    in->root_position = scene_point(x, 0.95, z);
    in->root_rotation = (mfp_quat){0, scene_fx(sin(yaw / 2)), 0, scene_fx(cos(yaw / 2))};
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        const double side = l % 2 == 0 ? 0.12 : -0.12;
        const double along = c == 0 ? 0 : l < MFP_LIMB_LEFT_HAND ? -0.4 : 0.4;
        const double phase = 2 * pi * (1.4 * t + (l == 1 || l == 2 ? 0.5 : 0));
        const double lift = 0.15 * fmax(0, sin(phase));
        const double foot_z = z + along + 0.25 * cos(phase);
        mfp_limb_pose *p = &in->limbs[l];
        p->hip_position = scene_point(x + side, 0.95, z + along);
        p->foot_position = scene_point(x + side, 0.1 + lift, foot_z);
        p->knee_position = scene_point(x + side, 0.525 + lift / 2, (z + along + foot_z) / 2 + 0.1);
        p->foot_rotation = (mfp_quat){scene_fx(sin(-lift)), 0, 0, scene_fx(cos(-lift))};
    }
}

/* A context over the reference ground, into the caller's struct. */
static inline void scene_context(mfp_context_def *d, mfp_ground *ground) {
    scene_context_default(d);
    d->raycast = mfp_ground_raycast;
    d->raycast_user = ground;
}

/* Character c's definition, into storage the caller provides (limbs: room for kSceneLimbCount[c]). */
static inline void scene_character(mfp_character_def *def, mfp_limb_def *limbs, mfp_pelvis_def *pelvis, int c) {
    scene_character_default(def);
    for (int i = 0; i < kSceneLimbCount[c]; ++i) scene_limb(&limbs[i], c, i);
    scene_pelvis(pelvis, c);
    def->limb_count = kSceneLimbCount[c];
    def->limbs = limbs;
    def->pelvis = pelvis;
}

/* The ground every lane crosses, on layer 0: a floor, a ramp (a box tilted 10 degrees), a 12 cm
   step and a bumpy heightfield. NULL if any of it failed. */
static inline mfp_ground *scene_ground(void) {
    const double pi = 3.14159265358979323846, tilt = 10 * pi / 180;
    mfp_fixed heights[24 * 10];
    for (int r = 0; r < 10; ++r)
        for (int col = 0; col < 24; ++col) heights[r * 24 + col] = scene_fx(0.06 + 0.06 * sin(col * 0.9) * cos(r * 1.3));
    mfp_ground *g = NULL;
    if (mfp_ground_create(NULL, &g) != MFP_OK) return NULL;
    const mfp_quat ramp = {scene_fx(sin(tilt / 2)), 0, 0, scene_fx(cos(tilt / 2))}, level = {0, 0, 0, MFP_FIXED_ONE};
    const int failed = mfp_ground_add_plane(g, scene_point(0, 0, 0), scene_point(0, 1, 0), 0) ||
                       mfp_ground_add_box(g, scene_point(1.5, -0.4, 3.5), scene_point(3, 0.5, 1.2), ramp, 0) ||
                       mfp_ground_add_box(g, scene_point(1.5, 0.06, 6.2), scene_point(3, 0.06, 0.5), level, 0) ||
                       mfp_ground_add_heightfield(g, scene_point(-1, 0, 7.5), scene_fx(0.25), 24, 10, heights, 0);
    if (failed) mfp_ground_destroy(g);
    return failed ? NULL : g;
}

#endif

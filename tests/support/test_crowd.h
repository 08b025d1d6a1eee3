/* A crowd of walkers for the batch tests: 2-, 3- and 4-limbed characters with every feature on
   (the leg solve, soften, debug rays, the automatic extra ray, the pelvis on every other one)
   walking at their own phases over a flat stretch, a slope, a gap and a step. Include after
   <cmocka.h>. */
#ifndef MFP_TEST_CROWD_H
#define MFP_TEST_CROWD_H

#include "mfp.h"
#include "test_world.h"

#define MAX_CROWD 100

typedef struct crowd {
    test_world world;
    mfp_context *ctx;
    mfp_character *chars[MAX_CROWD];
    int count;
} crowd;

/* The crowd's limb settings (every feature on). */
void crowd_tuning(mfp_limb_def *d);
/* The world every crowd walks: the same for all, so crowds can be compared. */
void crowd_world(test_world *w);
/* count characters on a new context over the crowd's world, with allocator a (NULL: malloc). */
void crowd_open(crowd *c, int count, const mfp_allocator *a);
/* The crowd's count characters, on c->ctx (a context the caller made). */
void crowd_populate(crowd *c, int count);
/* Character i's pose in a given frame: it walks along +z at its own phase. */
mfp_frame_input walker(int i, int frame);

#endif

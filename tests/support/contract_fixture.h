/* The world every cell of the bad-input contract (tests/test_contract.c) runs
   in: a context with a switchable ray source, a stepped biped and a second
   character, a reference ground, a frame input and output, and a saved state.
   A snapshot holds everything a failed call must leave alone. */
#ifndef MFP_CONTRACT_FIXTURE_H
#define MFP_CONTRACT_FIXTURE_H

#include <stddef.h>
#include <stdint.h>

#include "mfp.h"

enum ray_source {
    RAYS_GROUND = 0,  /* the reference ground: a plane at y = 0 */
    RAYS_MISS = 1,    /* every ray misses */
    RAYS_HOSTILE = 2, /* hits that contradict their rays (each kind in turn) */
    RAYS_FAIL = 3     /* the callback returns non-zero */
};

typedef struct fixture {
    mfp_context *ctx;
    mfp_character *ch;    /* left and right foot, stepped 20 frames on the ground */
    mfp_character *other; /* one foot, same context */
    mfp_ground *ground;   /* one plane through the origin, normal +y */
    int rays;             /* enum ray_source */
    mfp_frame_input in;   /* the standing biped's pose */
    mfp_frame_output out;
    mfp_frame_input inputs[2];
    mfp_frame_output outputs[2];
    uint8_t state[MFP_STATE_MAX_SIZE]; /* ch's state, saved */
    size_t state_size;
    /* What a create call would write: must stay this sentinel on failure. */
    void *created;
    /* What mfp_fixed_from_double_checked would write: likewise. */
    mfp_fixed converted;
    /* Set by a cell whose failed call wrote its (fixture-less) output anyway. */
    int output_written;
} fixture;

#define CONTRACT_SENTINEL ((void *)0x5A5A)
#define CONTRACT_FIXED_SENTINEL 0x5A5A5A5A

void fixture_open(fixture *f);
void fixture_close(fixture *f);
/* The standing pose (also what in and inputs[] start as). */
void fixture_pose(mfp_frame_input *in);

typedef struct snapshot {
    uint64_t hash_ch, hash_other;
    uint8_t state[MFP_STATE_MAX_SIZE];
    size_t state_size;
    int32_t debug_rays;
    mfp_hit probe[4]; /* the ground's answers to four fixed rays */
    mfp_frame_output out, outputs[2];
    void *created;
    mfp_fixed converted;
    int output_written;
} snapshot;

void take_snapshot(const fixture *f, snapshot *s);
/* NULL when equal, else what differs. */
const char *snapshot_difference(const snapshot *a, const snapshot *b);

#endif

/* The world every cell of the bad-input contract (tests/test_contract.c) runs
   in: a context with a switchable ray source and a counting allocator, a
   biped with some history and a second character, a reference ground, frame
   inputs and outputs, and a saved state. A snapshot holds everything a failed
   call must leave alone. */
#ifndef MFP_CONTRACT_FIXTURE_H
#define MFP_CONTRACT_FIXTURE_H

#include <stddef.h>
#include <stdint.h>

#include "counting_allocator.h"
#include "mfp.h"

enum ray_source {
    RAYS_GROUND = 0,  /* the reference ground: a plane at y = 0 */
    RAYS_MISS = 1,    /* every ray misses */
    RAYS_HOSTILE = 2, /* hits that contradict their rays (fixture.hostile says how) */
    RAYS_SOUND = 3,   /* a consistent hit half way along every ray, with a normal of length 3 */
    RAYS_FAIL = 4     /* the callback scribbles on the hits and returns fail_code */
};

/* How a hostile hit contradicts its ray: each is the sound hit with one defect. */
enum hit_defect {
    HIT_7, HIT_MINUS_1,                                          /* hit not 0 or 1 */
    BEHIND_1_M, BEHIND_10_CM, BEHIND_1_RAW,                      /* distance < 0, point consistent */
    PAST_1_M, PAST_10_CM, PAST_1_RAW,                            /* distance > max_distance, point consistent */
    POINT_1_M_BESIDE, POINT_2_CM_BESIDE, POINT_2_CM_ALONG,       /* point off origin + direction * distance */
    NORMAL_ZERO, NORMAL_AWAY, NORMAL_AWAY_LONG,                  /* zero, or facing away from the ray */
    HIT_DEFECT_COUNT,
    HIT_DEFECTS_MIXED = HIT_DEFECT_COUNT                        /* ray i gets defect i, cycling */
};

/* The biped's limbs: the left foot and the right hand draw debug rays, the
   right foot does not plant (and is switched off once stepped), the hand
   fades in over 0.1 s; the left hand is absent. */
#define FIXTURE_LIMBS 3
#define FIXTURE_ABSENT_LIMB MFP_LIMB_LEFT_HAND
extern const int32_t kFixtureLimbs[FIXTURE_LIMBS];
void fixture_limb_def(mfp_limb_def *d, int32_t limb);
/* A character of the first `limbs` of kFixtureLimbs, fresh (NULL if refused). */
mfp_character *fixture_new_character(mfp_context *ctx, int limbs);

typedef struct fixture {
    counting_allocator memory; /* the context's and the ground's */
    mfp_allocator allocator;
    mfp_context *ctx;
    mfp_character *ch;    /* kFixtureLimbs, stepped on the ground, then given history (see fixture_open) */
    mfp_character *other; /* the left foot alone, same context */
    mfp_character *extra; /* NULL, or a character a cell adds: compared like ch */
    mfp_frame_output extra_out;
    mfp_ground *ground;   /* one plane through the origin, normal +y */
    int rays;             /* enum ray_source */
    int hostile;          /* RAYS_HOSTILE: an enum hit_defect, or HIT_DEFECTS_MIXED */
    int32_t fail_code;    /* RAYS_FAIL: what the callback returns */
    int ray_calls;        /* calls of the callback */
    mfp_frame_input in;   /* the standing biped's pose */
    mfp_frame_output out; /* 0xA5 bytes after its struct_size, as are outputs[] */
    mfp_frame_input inputs[2];
    mfp_frame_output outputs[2];
    uint8_t state[MFP_STATE_MAX_SIZE]; /* ch's state, saved */
    size_t state_size;
    /* What a create call would write: must stay this sentinel on failure. */
    void *created;
    /* What mfp_fixed_from_double_checked would write: likewise. */
    mfp_fixed converted;
    /* Set by a cell whose failed call wrote an argument it watches: an out-parameter of its
       own, or a const input. */
    int argument_written;
    /* What the sub-case breaks, when the cell names it (for the failure message). */
    const char *what;
    int setup_failures; /* calls of fixture_open that did not succeed: must be 0 */
} fixture;

#define CONTRACT_SENTINEL ((void *)0x5A5A)
#define CONTRACT_FIXED_SENTINEL 0x5A5A5A5A

void fixture_open(fixture *f);
/* NULL, or what is wrong with the memory the fixture's allocator saw. */
const char *fixture_close(fixture *f);
/* The standing pose (also what in and inputs[] start as), and the same moved
   `frame` * 3 cm along z. */
void fixture_pose(mfp_frame_input *in);
void fixture_pose_moved(mfp_frame_input *in, int frame);
/* 0xA5 bytes after a right struct_size. */
void fixture_blank_output(mfp_frame_output *out);

/* The character as its getters read it. */
typedef struct readback {
    mfp_status limb_status[MFP_LIMB_COUNT], active_status[MFP_LIMB_COUNT], weight_status[MFP_LIMB_COUNT];
    mfp_limb_def limb[MFP_LIMB_COUNT];
    int32_t active[MFP_LIMB_COUNT];
    mfp_fixed weight[MFP_LIMB_COUNT];
    mfp_status pelvis_status, mask_status, rays_status;
    mfp_pelvis_def pelvis;
    uint32_t mask;
    int32_t ray_count;
    mfp_debug_ray rays[6 * MFP_LIMB_COUNT];
} readback;

typedef struct snapshot {
    uint64_t hash_ch, hash_other, hash_extra;
    uint8_t state[MFP_STATE_MAX_SIZE];
    size_t state_size;
    readback getters, extra_getters;
    mfp_hit probe[4]; /* the ground's answers to four fixed rays */
    mfp_frame_output out, outputs[2], extra_out;
    void *created;
    mfp_fixed converted;
    int argument_written;
    int ray_calls;
    int live_blocks;
    long live_bytes, bad_frees;
} snapshot;

void take_snapshot(const fixture *f, snapshot *s);
/* NULL when equal, else what differs. */
const char *snapshot_difference(const snapshot *a, const snapshot *b);
/* a and b must step on alike (both characters, four frames, every ray on
   the ground). NULL, or what differs. */
const char *fixtures_step_alike(fixture *a, fixture *b);
/* After a failed call: f and a fresh twin must step on alike. */
const char *fixture_steps_like_a_twin(fixture *f);

#endif

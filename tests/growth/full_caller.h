/* The future caller's own characters (test_growth.c): the scene's, created and stepped with
   structs of the full size, the reference that the 2.0 caller and every accepted struct_size
   must match; and twins, two such sets on one context, one to try a call on and one to follow
   it with full structs. Include after <cmocka.h>. */
#ifndef MFP_GROWTH_FULL_CALLER_H
#define MFP_GROWTH_FULL_CALLER_H

#include "grown.h"
#include "scene.h"

typedef struct full_set {
    mfp_character *chars[SCENE_CHARACTERS];
} full_set;

static mfp_context *full_context(mfp_ground *ground) {
    mfp_context_def def;
    scene_context(&def, ground);
    mfp_context *ctx = NULL;
    assert_int_equal(mfp_context_create(&def, &ctx), MFP_OK);
    return ctx;
}

static mfp_status full_create(full_set *set, mfp_context *ctx) {
    mfp_status s = MFP_OK;
    for (int c = 0; c < SCENE_CHARACTERS && s == MFP_OK; ++c) {
        mfp_limb_def limbs[MFP_LIMB_COUNT];
        mfp_pelvis_def pelvis;
        mfp_character_def def;
        scene_character(&def, limbs, &pelvis, c);
        s = mfp_character_create(ctx, &def, &set->chars[c]);
    }
    return s;
}

/* Character c's input at frame f, its appended field poisoned (the library knows nothing of it). */
static mfp_frame_input full_input(int c, int f) {
    mfp_frame_input in;
    memset(&in, 0, sizeof in);
    scene_pose(&in, c, f);
    in.struct_size = sizeof in;
    in.appended_for_test = POISON_WORD;
    return in;
}
static mfp_frame_output blank_output(void) {
    mfp_frame_output out;
    memset(&out, BLANK_BYTE, sizeof out);
    out.struct_size = sizeof out;
    return out;
}

static void full_step(const full_set *set, int f, mfp_frame_output *out) {
    for (int c = 0; c < SCENE_CHARACTERS; ++c) {
        const mfp_frame_input in = full_input(c, f);
        out[c] = blank_output();
        assert_int_equal(mfp_step(set->chars[c], &in, &out[c]), MFP_OK);
    }
}

static void full_retune(const full_set *set) {
    mfp_limb_def limb;
    mfp_pelvis_def pelvis;
    scene_retuned_limb(&limb);
    scene_retuned_pelvis(&pelvis);
    assert_int_equal(mfp_set_limb_def(set->chars[0], &limb), MFP_OK);
    assert_int_equal(mfp_set_pelvis_def(set->chars[1], &pelvis), MFP_OK);
}

static uint64_t hash_of(const mfp_character *ch) {
    uint64_t h = 0;
    assert_int_equal(mfp_state_hash(ch, &h), MFP_OK);
    return h;
}

/* Two sets on one context, stepped alike for WARM_FRAMES so that their limbs are grounded,
   planted and their bodies turned: `subject` takes the call under test, `reference` its
   full-size equivalent when the size is accepted, nothing otherwise. */
#define WARM_FRAMES 45
typedef struct twins {
    mfp_ground *ground;
    mfp_context *ctx;
    full_set subject, reference;
    int frame; /* the scene's next frame */
} twins;

static void twins_open(twins *t, mfp_ground *ground) {
    t->ground = ground;
    t->ctx = full_context(ground);
    assert_int_equal(full_create(&t->subject, t->ctx), MFP_OK);
    assert_int_equal(full_create(&t->reference, t->ctx), MFP_OK);
    mfp_frame_output out[SCENE_CHARACTERS];
    for (t->frame = 0; t->frame < WARM_FRAMES; ++t->frame) {
        full_step(&t->subject, t->frame, out);
        full_step(&t->reference, t->frame, out);
    }
}
static void twins_close(twins *t) { mfp_context_destroy(t->ctx); }

/* Every subject's state equals its reference's, now and after one more frame of both. */
static int twins_agree(twins *t) {
    mfp_frame_output a[SCENE_CHARACTERS], b[SCENE_CHARACTERS];
    for (int pass = 0; pass < 2; ++pass) {
        for (int c = 0; c < SCENE_CHARACTERS; ++c)
            if (hash_of(t->subject.chars[c]) != hash_of(t->reference.chars[c])) return 0;
        if (pass == 1) break;
        full_step(&t->subject, t->frame, a);
        full_step(&t->reference, t->frame, b);
        ++t->frame;
        if (memcmp(a, b, sizeof a)) return 0;
    }
    return 1;
}

#endif

/* The size checks of the definitions (test_growth.c): contexts, characters, their limbs and
   pelvis, set and read back, at one struct_size each. Include after <cmocka.h>. */
#ifndef MFP_GROWTH_DEF_SIZES_H
#define MFP_GROWTH_DEF_SIZES_H

#include "size_checks.h"

static void context_def_sized(mfp_ground *g, uint32_t size) {
    CHECK_OF("mfp_context_create", G_CONTEXT_DEF);
    mfp_context_def def;
    scene_context(&def, g);
    def.appended_for_test = POISON_WORD;
    def.struct_size = size;
    char sentinel;
    mfp_context *ctx = (mfp_context *)&sentinel;
    const void *in = input_at(&def, size, in_range);
    EXPECT(mfp_context_create(in, &ctx) == WANT);
    input_done(in, &def);
    if (!in_range) {
        EXPECT(ctx == (mfp_context *)&sentinel);
        return;
    }
    full_set set; /* the context works */
    EXPECT(full_create(&set, ctx) == MFP_OK);
    mfp_context_destroy(ctx);
}

/* Creates a character from def (with the size under test in it) and, when accepted, one from
   full (the same at full size) beside it: the two states must be equal; when refused, nothing. */
static void created_as(const char *call, uint32_t size, int in_range, mfp_ground *g, const mfp_character_def *def,
                       const mfp_character_def *full) {
    mfp_context *ctx = full_context(g);
    char sentinel;
    mfp_character *ch = (mfp_character *)&sentinel, *reference = NULL;
    EXPECT(mfp_character_create(ctx, def, &ch) == WANT);
    if (in_range) {
        EXPECT(mfp_character_create(ctx, full, &reference) == MFP_OK);
        EXPECT(hash_of(ch) == hash_of(reference));
    } else {
        EXPECT(ch == (mfp_character *)&sentinel);
    }
    mfp_context_destroy(ctx);
}

/* The quadruped's definition at full size, every appended field poisoned. */
typedef struct quadruped {
    mfp_limb_def limbs[MFP_LIMB_COUNT];
    mfp_pelvis_def pelvis;
    mfp_character_def def;
} quadruped;
static void quadruped_init(quadruped *q) {
    scene_character(&q->def, q->limbs, &q->pelvis, 1);
    for (int i = 0; i < MFP_LIMB_COUNT; ++i) q->limbs[i].appended_for_test = POISON_WORD;
    q->pelvis.appended_for_test = POISON_WORD;
    q->def.appended_for_test = POISON_WORD;
}

/* The quadruped created with its character definition (which: G_CHARACTER_DEF) or its pelvis
   definition (G_PELVIS_DEF) at `size`. */
static void created_with_one_sized(const char *call, enum grown which, mfp_ground *g, uint32_t size) {
    const int in_range = size_accepted(which, size);
    quadruped q;
    quadruped_init(&q);
    mfp_character_def def = q.def;
    mfp_pelvis_def pelvis = q.pelvis;
    void *sized = which == G_PELVIS_DEF ? (void *)&pelvis : (void *)&def;
    memcpy(sized, &size, sizeof size); /* struct_size, the first field */
    const void *in = input_at(sized, size, in_range);
    if (which == G_PELVIS_DEF) def.pelvis = in;
    created_as(call, size, in_range, g, which == G_PELVIS_DEF ? &def : in, &q.def);
    input_done(in, sized);
}
static void character_def_sized(mfp_ground *g, uint32_t size) {
    created_with_one_sized("mfp_character_create", G_CHARACTER_DEF, g, size);
}
static void pelvis_sized(mfp_ground *g, uint32_t size) {
    created_with_one_sized("mfp_character_create's pelvis", G_PELVIS_DEF, g, size);
}

static void limbs_sized(mfp_ground *g, uint32_t size) {
    CHECK_OF("mfp_character_create's limbs", G_LIMB_DEF);
    quadruped q;
    quadruped_init(&q);
    packed p;
    pack(p.bytes, q.limbs, sizeof q.limbs[0], MFP_LIMB_COUNT, size, POISON_BYTE);
    const void *limbs = input_at(p.bytes, MFP_LIMB_COUNT * size, in_range);
    mfp_character_def def = q.def;
    def.limbs = limbs;
    created_as(call, size, in_range, g, &def, &q.def);
    input_done(limbs, p.bytes);
}

/* A definition set at `size` on the twins' subject (character c) and, when accepted, at full
   size on its reference: the two must agree after, whether or not it was accepted. */
typedef mfp_status (*def_setter)(mfp_character *ch, const void *def);
static mfp_status set_limb(mfp_character *ch, const void *def) { return mfp_set_limb_def(ch, def); }
static mfp_status set_pelvis(mfp_character *ch, const void *def) { return mfp_set_pelvis_def(ch, def); }
static void set_sized(const char *call, enum grown g, mfp_ground *ground, uint32_t size, int c, def_setter set,
                      const void *full) {
    const int in_range = size_accepted(g, size);
    twins t;
    twins_open(&t, ground);
    scene_scratch def;
    memset(&def, POISON_BYTE, sizeof def);
    memcpy(&def, full, kGrown[g].size);
    memcpy(&def, &size, sizeof size); /* struct_size, every struct's first field */
    const void *in = input_at(&def, size, in_range);
    EXPECT(set(t.subject.chars[c], in) == WANT);
    input_done(in, &def);
    if (in_range) EXPECT(set(t.reference.chars[c], full) == MFP_OK);
    EXPECT(twins_agree(&t));
    twins_close(&t);
}
static void set_limb_sized(mfp_ground *g, uint32_t size) {
    mfp_limb_def full;
    scene_retuned_limb(&full);
    full.appended_for_test = POISON_WORD;
    set_sized("mfp_set_limb_def", G_LIMB_DEF, g, size, 0, set_limb, &full);
}
static void set_pelvis_sized(mfp_ground *g, uint32_t size) {
    mfp_pelvis_def full;
    scene_retuned_pelvis(&full);
    full.appended_for_test = POISON_WORD;
    set_sized("mfp_set_pelvis_def", G_PELVIS_DEF, g, size, 1, set_pelvis, &full);
}

/* A definition read at `size` from the twins' subject (character c), against the reference's
   read at full size: accepted, the first size bytes written and nothing after them; refused,
   nothing written. */
typedef mfp_status (*def_getter)(const mfp_character *ch, void *out);
static mfp_status get_hand(const mfp_character *ch, void *out) { return mfp_get_limb_def(ch, MFP_LIMB_RIGHT_HAND, out); }
static mfp_status get_pelvis(const mfp_character *ch, void *out) { return mfp_get_pelvis_def(ch, out); }
static void get_sized(const char *call, enum grown g, mfp_ground *ground, uint32_t size, int c, def_getter get) {
    const int in_range = size_accepted(g, size);
    twins t;
    twins_open(&t, ground);
    scene_scratch got, before, want;
    memset(&got, BLANK_BYTE, sizeof got);
    memcpy(&got, &size, sizeof size);
    before = got;
    memset(&want, 0, sizeof want);
    memcpy(&want, &kGrown[g].size, sizeof kGrown[g].size);
    EXPECT(get(t.subject.chars[c], &got) == WANT);
    EXPECT(get(t.reference.chars[c], &want) == MFP_OK);
    if (in_range) EXPECT(written_as(&got, &want, size, sizeof got));
    else EXPECT(!memcmp(&got, &before, sizeof got));
    EXPECT(twins_agree(&t));
    twins_close(&t);
}
static void get_limb_sized(mfp_ground *g, uint32_t size) { get_sized("mfp_get_limb_def", G_LIMB_DEF, g, size, 1, get_hand); }
static void get_pelvis_sized(mfp_ground *g, uint32_t size) { get_sized("mfp_get_pelvis_def", G_PELVIS_DEF, g, size, 2, get_pelvis); }

#endif

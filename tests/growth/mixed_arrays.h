/* Arrays whose elements carry different struct_sizes, each of them accepted on its own (the 2.0
   size and the full one): mfp.h ("Conventions") strides an array by its first element's size
   and wants every element to carry it, so each such array gives MFP_ERR_STRUCT_SIZE and changes
   nothing. Include after <cmocka.h>. */
#ifndef MFP_GROWTH_MIXED_ARRAYS_H
#define MFP_GROWTH_MIXED_ARRAYS_H

#include "def_sizes.h"

/* Element sizes of a mixed array, first the 2.0 size then the full one (stride the first's),
   or the other way round (`reversed`). */
static size_t mixed_sizes(enum grown g, int reversed, uint32_t *sizes) {
    const uint32_t first = reversed ? kGrown[g].size : kGrown[g].size_2_0;
    const uint32_t rest = reversed ? kGrown[g].size_2_0 : kGrown[g].size;
    for (int i = 0; i < MFP_LIMB_COUNT; ++i) sizes[i] = i == 0 ? first : rest;
    return first;
}

/* So that EXPECT names the array and the order. */
#define MIXED_CHECK(name) \
    const char *call = name; \
    const uint32_t size = sizes[0]; \
    const int in_range = 0

static void mixed_limbs(mfp_ground *g, int reversed) {
    uint32_t sizes[MFP_LIMB_COUNT];
    const size_t stride = mixed_sizes(G_LIMB_DEF, reversed, sizes);
    MIXED_CHECK("mfp_character_create's limbs, mixed");
    quadruped q;
    quadruped_init(&q);
    packed p;
    pack_sizes(p.bytes, q.limbs, sizeof q.limbs[0], MFP_LIMB_COUNT, stride, sizes, POISON_BYTE);
    mfp_character_def def = q.def;
    def.limbs = p.limbs;
    created_as(call, size, in_range, g, &def, &q.def);
}

/* mfp_step_many (two_phases 0) or a two-phase step (1), its inputs (outputs 0) or its outputs
   (outputs 1) mixed. */
static void mixed_batch(mfp_ground *g, int reversed, int two_phases, int outputs) {
    uint32_t sizes[MFP_LIMB_COUNT];
    const size_t stride = mixed_sizes(outputs ? G_FRAME_OUTPUT : G_FRAME_INPUT, reversed, sizes);
    MIXED_CHECK(outputs ? two_phases ? "mfp_step_end's outputs, mixed" : "mfp_step_many's outputs, mixed"
                        : two_phases ? "mfp_step_begin's inputs, mixed" : "mfp_step_many's inputs, mixed");
    twins t;
    twins_open(&t, g);
    mfp_frame_input in[SCENE_CHARACTERS];
    mfp_frame_output out[SCENE_CHARACTERS];
    scene_frame(t.frame, in, out);
    packed p, before;
    if (outputs) pack_sizes(p.bytes, out, sizeof out[0], SCENE_CHARACTERS, stride, sizes, BLANK_BYTE);
    else pack_sizes(p.bytes, in, sizeof in[0], SCENE_CHARACTERS, stride, sizes, POISON_BYTE);
    before = p;
    const void *inputs = outputs ? (const void *)in : p.bytes;
    void *written = outputs ? (void *)p.bytes : out;
    EXPECT((two_phases ? two_phase_step(&t, t.subject.chars, inputs, written)
                       : mfp_step_many(t.ctx, t.subject.chars, inputs, written, SCENE_CHARACTERS)) == MFP_ERR_STRUCT_SIZE);
    EXPECT(!memcmp(&p, &before, sizeof p));
    if (!outputs) {
        const mfp_frame_output blank = blank_output();
        for (int c = 0; c < SCENE_CHARACTERS; ++c) EXPECT(!memcmp(&out[c], &blank, sizeof blank));
    }
    EXPECT(twins_agree(&t));
    twins_close(&t);
}

#endif

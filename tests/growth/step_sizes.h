/* The size checks of stepping (test_growth.c): frame inputs and outputs at one struct_size each,
   alone (mfp_step) and in arrays (mfp_step_many, mfp_step_begin, mfp_step_end), on twins whose
   reference steps with full structs when the size is accepted. Include after <cmocka.h>. */
#ifndef MFP_GROWTH_STEP_SIZES_H
#define MFP_GROWTH_STEP_SIZES_H

#include "size_checks.h"

static void step_input_sized(mfp_ground *g, uint32_t size) {
    CHECK_OF("mfp_step's input", G_FRAME_INPUT);
    twins t;
    twins_open(&t, g);
    mfp_frame_input in = full_input(1, t.frame);
    in.struct_size = size;
    mfp_frame_output out = blank_output(), before = out, want = out;
    const void *block = input_at(&in, size, in_range);
    EXPECT(mfp_step(t.subject.chars[1], block, &out) == WANT);
    input_done(block, &in);
    if (in_range) {
        const mfp_frame_input full = full_input(1, t.frame);
        EXPECT(mfp_step(t.reference.chars[1], &full, &want) == MFP_OK);
    }
    EXPECT(!memcmp(&out, in_range ? &want : &before, sizeof out));
    EXPECT(twins_agree(&t));
    twins_close(&t);
}

static void step_output_sized(mfp_ground *g, uint32_t size) {
    CHECK_OF("mfp_step's output", G_FRAME_OUTPUT);
    twins t;
    twins_open(&t, g);
    const mfp_frame_input in = full_input(0, t.frame);
    mfp_frame_output out = blank_output(), before, want = blank_output();
    out.struct_size = size;
    before = out;
    EXPECT(mfp_step(t.subject.chars[0], &in, &out) == WANT);
    if (in_range) {
        EXPECT(mfp_step(t.reference.chars[0], &in, &want) == MFP_OK);
        EXPECT(written_as(&out, &want, size, sizeof out));
    } else {
        EXPECT(!memcmp(&out, &before, sizeof out));
    }
    EXPECT(twins_agree(&t));
    twins_close(&t);
}

/* mfp_step_many (two_phases 0) or mfp_step_begin and _end (1) with every input at size. */
static void batch_inputs_sized(mfp_ground *g, uint32_t size, int two_phases) {
    CHECK_OF(two_phases ? "mfp_step_begin's inputs" : "mfp_step_many's inputs", G_FRAME_INPUT);
    twins t;
    twins_open(&t, g);
    mfp_frame_input in[SCENE_CHARACTERS];
    mfp_frame_output out[SCENE_CHARACTERS], before[SCENE_CHARACTERS], want[SCENE_CHARACTERS];
    scene_frame(t.frame, in, out);
    memcpy(before, out, sizeof out);
    packed p;
    pack(p.bytes, in, sizeof in[0], SCENE_CHARACTERS, size, POISON_BYTE);
    const void *inputs = input_at(p.bytes, SCENE_CHARACTERS * size, in_range);
    EXPECT((two_phases ? two_phase_step(&t, t.subject.chars, inputs, out)
                       : mfp_step_many(t.ctx, t.subject.chars, inputs, out, SCENE_CHARACTERS)) == WANT);
    input_done(inputs, p.bytes);
    if (in_range) reference_steps(&t, want);
    EXPECT(!memcmp(out, in_range ? want : before, sizeof out));
    EXPECT(twins_agree(&t));
    twins_close(&t);
}
static void step_many_inputs_sized(mfp_ground *g, uint32_t size) { batch_inputs_sized(g, size, 0); }
static void step_begin_inputs_sized(mfp_ground *g, uint32_t size) { batch_inputs_sized(g, size, 1); }

/* mfp_step_many (two_phases 0) or mfp_step_end (1) with every output at size. */
static void batch_outputs_sized(mfp_ground *g, uint32_t size, int two_phases) {
    CHECK_OF(two_phases ? "mfp_step_end's outputs" : "mfp_step_many's outputs", G_FRAME_OUTPUT);
    twins t;
    twins_open(&t, g);
    mfp_frame_input in[SCENE_CHARACTERS];
    mfp_frame_output blank[SCENE_CHARACTERS], want[SCENE_CHARACTERS];
    scene_frame(t.frame, in, blank);
    packed p, before;
    pack(p.bytes, blank, sizeof blank[0], SCENE_CHARACTERS, size, BLANK_BYTE);
    before = p;
    EXPECT((two_phases ? two_phase_step(&t, t.subject.chars, in, p.bytes)
                       : mfp_step_many(t.ctx, t.subject.chars, in, p.outputs, SCENE_CHARACTERS)) == WANT);
    if (in_range) {
        reference_steps(&t, want);
        EXPECT(all_written_as(p.bytes, want, SCENE_CHARACTERS, size));
    } else {
        EXPECT(!memcmp(&p, &before, sizeof p));
    }
    EXPECT(twins_agree(&t));
    twins_close(&t);
}
static void step_many_outputs_sized(mfp_ground *g, uint32_t size) { batch_outputs_sized(g, size, 0); }
static void step_end_outputs_sized(mfp_ground *g, uint32_t size) { batch_outputs_sized(g, size, 1); }

#endif

/* What the size checks of test_growth.c share: a check is one call with one struct_size, which
   must do exactly what the full size does when the size is accepted, and give
   MFP_ERR_STRUCT_SIZE and change nothing otherwise. Include after <cmocka.h>. */
#ifndef MFP_GROWTH_SIZE_CHECKS_H
#define MFP_GROWTH_SIZE_CHECKS_H

#include <stdlib.h>

#include "full_caller.h"

/* In a check: `call` names it, `size` is the struct_size tried, `in_range` whether it is accepted. */
#define CHECK_OF(name, grown) \
    const char *call = name;  \
    const int in_range = size_accepted(grown, size)
#define WANT (in_range ? MFP_OK : MFP_ERR_STRUCT_SIZE)
#define EXPECT(cond)                                                                                        \
    do {                                                                                                    \
        if (!(cond))                                                                                        \
            fail_msg("%s, struct_size %u (%s): not %s", call, (unsigned)size, in_range ? "accepted" : "refused", \
                     #cond);                                                                                \
    } while (0)

/* Returned by two_phase_step when a refused mfp_step_end closed the step. */
#define STEP_CLOSED 1002

/* An input of `size` bytes for the library: when accepted, a heap block of exactly that size
   (AddressSanitizer sees a read past it); otherwise the bytes as they are (room for the full
   size and poison after it). Give it back to input_done. */
static const void *input_at(const void *bytes, uint32_t size, int in_range) {
    if (!in_range) return bytes;
    void *block = malloc(size);
    assert_non_null(block);
    memcpy(block, bytes, size);
    return block;
}
static void input_done(const void *block, const void *bytes) {
    if (block != bytes) free((void *)block);
}

/* An output the library wrote with struct_size `size` into `got` (room bytes, BLANK_BYTE
   before): its struct_size kept, its bytes up to size those of the full-size `want`, none after. */
static int written_as(const void *got, const void *want, uint32_t size, size_t room) {
    const unsigned char *g = got;
    uint32_t kept;
    memcpy(&kept, got, sizeof kept);
    if (kept != size || memcmp(g + 4, (const unsigned char *)want + 4, size - 4)) return 0;
    for (size_t i = size; i < room; ++i)
        if (g[i] != BLANK_BYTE) return 0;
    return 1;
}

/* Packed outputs (pack()) each written as the full-size want[i]. */
static int all_written_as(const unsigned char *got, const mfp_frame_output *want, int count, uint32_t size) {
    for (int i = 0; i < count; ++i)
        if (!written_as(got + i * size, &want[i], size, i + 1 < count ? size : size + TAIL_BYTES)) return 0;
    return 1;
}

/* The scene's inputs (appended fields poisoned) and blank outputs for every character at frame f. */
static void scene_frame(int f, mfp_frame_input *in, mfp_frame_output *out) {
    for (int c = 0; c < SCENE_CHARACTERS; ++c) in[c] = full_input(c, f), out[c] = blank_output();
}

/* The reference's step of the twins' frame, every struct at full size. */
static void reference_steps(twins *t, mfp_frame_output *out) {
    mfp_frame_input in[SCENE_CHARACTERS];
    scene_frame(t->frame, in, out);
    assert_int_equal(mfp_step_many(t->ctx, t->reference.chars, in, out, SCENE_CHARACTERS), MFP_OK);
}

/* A two-phase step of chars with inputs, answered by the reference ground, into outputs. */
static mfp_status two_phase_step(twins *t, mfp_character *const *chars, const void *inputs, void *outputs) {
    mfp_ray rays[SCENE_MAX_RAYS];
    mfp_hit hits[SCENE_MAX_RAYS];
    int32_t n = 0;
    mfp_status s = mfp_step_begin(t->ctx, chars, inputs, SCENE_CHARACTERS, rays, SCENE_MAX_RAYS, &n);
    if (s != MFP_OK) return s;
    mfp_ground_raycast(rays, hits, n, t->ground);
    s = mfp_step_end(t->ctx, hits, n, outputs);
    /* A refused mfp_step_end leaves the step open, and the context refuses to grow meanwhile. */
    if (s != MFP_OK && mfp_context_reserve(t->ctx, 1) != MFP_ERR_IN_STEP) return STEP_CLOSED;
    mfp_step_cancel(t->ctx);
    return s;
}

#endif

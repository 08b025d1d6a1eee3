/* The future caller's view of the six structs with struct_size (test_growth.c, built against the
   generated header): their 2.0 sizes, their full sizes, which sizes the library must accept, and
   how a caller lays out an array of them at a given struct_size. */
#ifndef MFP_GROWTH_GROWN_H
#define MFP_GROWTH_GROWN_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "caller_2_0.h"
#include "mfp.h"

#define POISON_BYTE 0xFF         /* where the library must not read */
#define POISON_WORD (-1)         /* appended_for_test of an input: the library must not read it */
#define BLANK_BYTE 0x5A          /* an output before the library writes it */
#define TAIL_BYTES 16            /* poison or blank bytes after a packed array */

typedef struct grown_struct {
    const char *name;
    uint32_t size_2_0;   /* MFP_SIZE_2_0_*: the smallest struct_size accepted */
    uint32_t size;       /* sizeof in this (future) header: the largest */
    int32_t type_id;     /* its MFP_TYPE_* */
    size_t appended_at;  /* offsetof its appended_for_test */
} grown_struct;

#define GROWN(type, size_2_0, id) {#type, size_2_0, sizeof(type), id, offsetof(type, appended_for_test)}
static const grown_struct kGrown[G_COUNT] = {
    [G_CONTEXT_DEF] = GROWN(mfp_context_def, MFP_SIZE_2_0_CONTEXT_DEF, MFP_TYPE_CONTEXT_DEF),
    [G_LIMB_DEF] = GROWN(mfp_limb_def, MFP_SIZE_2_0_LIMB_DEF, MFP_TYPE_LIMB_DEF),
    [G_PELVIS_DEF] = GROWN(mfp_pelvis_def, MFP_SIZE_2_0_PELVIS_DEF, MFP_TYPE_PELVIS_DEF),
    [G_CHARACTER_DEF] = GROWN(mfp_character_def, MFP_SIZE_2_0_CHARACTER_DEF, MFP_TYPE_CHARACTER_DEF),
    [G_FRAME_INPUT] = GROWN(mfp_frame_input, MFP_SIZE_2_0_FRAME_INPUT, MFP_TYPE_FRAME_INPUT),
    [G_FRAME_OUTPUT] = GROWN(mfp_frame_output, MFP_SIZE_2_0_FRAME_OUTPUT, MFP_TYPE_FRAME_OUTPUT),
};

/* mfp.h, "Conventions": from the 2.0 size to the library's sizeof, in multiples of 4. */
static int size_accepted(enum grown g, uint32_t size) {
    return size >= kGrown[g].size_2_0 && size <= kGrown[g].size && size % 4 == 0;
}

/* The sizes each check tries: 0, 1, every size from 8 below the 2.0 size to 8 past the full
   size, and 0xFFFFFFFF. Returns how many (sizes has room for SWEEP_MAX). */
#define SWEEP_MAX 160
static int sweep_sizes(enum grown g, uint32_t *sizes) {
    int n = 0;
    sizes[n++] = 0, sizes[n++] = 1, sizes[n++] = 0xFFFFFFFFu;
    for (uint32_t s = kGrown[g].size_2_0 - 8; s <= kGrown[g].size + 8 && n < SWEEP_MAX; ++s) sizes[n++] = s;
    return n;
}

/* count structs of elem_size bytes (elems) as a caller lays them out: at `stride`, element i's
   bytes up to the stride, `filler` after them (POISON_BYTE for inputs, BLANK_BYTE for outputs),
   and its struct_size sizes[i]; then TAIL_BYTES of filler. Returns the bytes used. */
static size_t pack_sizes(unsigned char *buf, const void *elems, size_t elem_size, int count, size_t stride,
                         const uint32_t *sizes, unsigned char filler) {
    memset(buf, filler, count * stride + TAIL_BYTES);
    for (int i = 0; i < count; ++i) {
        unsigned char *e = buf + i * stride;
        memcpy(e, (const unsigned char *)elems + i * elem_size, stride < elem_size ? stride : elem_size);
        memcpy(e, &sizes[i], sizeof sizes[i]);
    }
    return count * stride + TAIL_BYTES;
}

/* The same, every element at struct_size `size`, strided by it when a library could stride by it
   (a multiple of 4, at most 8 past the full size), by the full size otherwise. */
static size_t pack(unsigned char *buf, const void *elems, size_t elem_size, int count, uint32_t size,
                   unsigned char filler) {
    const uint32_t sizes[MFP_LIMB_COUNT] = {size, size, size, size};
    const size_t stride = size >= 4 && size % 4 == 0 && size <= elem_size + 8 ? size : elem_size;
    return pack_sizes(buf, elems, elem_size, count, stride, sizes, filler);
}

/* Room for a packed array of up to four structs, aligned for any of them. */
typedef union packed {
    mfp_frame_output outputs[MFP_LIMB_COUNT + 1];
    mfp_limb_def limbs[MFP_LIMB_COUNT + 1];
    unsigned char bytes[MFP_LIMB_COUNT * (sizeof(mfp_frame_output) + 8) + TAIL_BYTES];
} packed;

#endif

/* The 2.0 caller of the growth test: built against the real capi/include/mfp.h, so its structs
   have their 2.0 sizes, and linked with a library built against a header where each of them is
   longer (caller_2_0.h). */
#include "caller_2_0.h"

#include <stdlib.h>
#include <string.h>

#include "scene.h"

/* A caller built against capi/include/mfp.h has the 2.0 sizes, or the test proves nothing. */
#define SAME_SIZE(type, size) typedef char type##_is_2_0[sizeof(type) == (size) ? 1 : -1]
SAME_SIZE(mfp_context_def, MFP_SIZE_2_0_CONTEXT_DEF);
SAME_SIZE(mfp_limb_def, MFP_SIZE_2_0_LIMB_DEF);
SAME_SIZE(mfp_pelvis_def, MFP_SIZE_2_0_PELVIS_DEF);
SAME_SIZE(mfp_character_def, MFP_SIZE_2_0_CHARACTER_DEF);
SAME_SIZE(mfp_frame_input, MFP_SIZE_2_0_FRAME_INPUT);
SAME_SIZE(mfp_frame_output, MFP_SIZE_2_0_FRAME_OUTPUT);

#define POISON 0xFF        /* after an input: the library must not read it */
#define GUARD 0xA5         /* after an output: the library must not write it */
#define BLANK 0x5A         /* an output before the library writes it */
#define EXTRA_BYTES 16     /* poison or guard bytes after a block */

void caller_2_0_sizes(uint32_t sizes[G_COUNT]) {
    sizes[G_CONTEXT_DEF] = sizeof(mfp_context_def);
    sizes[G_LIMB_DEF] = sizeof(mfp_limb_def);
    sizes[G_PELVIS_DEF] = sizeof(mfp_pelvis_def);
    sizes[G_CHARACTER_DEF] = sizeof(mfp_character_def);
    sizes[G_FRAME_INPUT] = sizeof(mfp_frame_input);
    sizes[G_FRAME_OUTPUT] = sizeof(mfp_frame_output);
}

/* A heap block for inputs of `size` bytes: exactly that, or that and poison after it. */
static void *input_block(size_t size, enum layout layout) {
    const size_t extra = layout == POISONED ? EXTRA_BYTES : 0;
    unsigned char *b = malloc(size + extra);
    if (b) memset(b + size, POISON, extra);
    return b;
}

/* A heap block for outputs of `size` bytes, blank, then guard bytes. */
static void *output_block(size_t size) {
    unsigned char *b = malloc(size + EXTRA_BYTES);
    if (!b) return NULL;
    memset(b, BLANK, size);
    memset(b + size, GUARD, EXTRA_BYTES);
    return b;
}
static int guard_intact(const void *block, size_t size) {
    const unsigned char *b = block;
    for (size_t i = size; i < size + EXTRA_BYTES; ++i)
        if (b[i] != GUARD) return 0;
    return 1;
}

struct caller_2_0 {
    mfp_ground *ground;
    mfp_context *ctx;
    mfp_character *chars[SCENE_CHARACTERS];
};

static mfp_status create_character(caller_2_0 *c, int i, enum layout layout) {
    mfp_limb_def *limbs = input_block(kSceneLimbCount[i] * sizeof *limbs, layout);
    mfp_pelvis_def *pelvis = input_block(sizeof *pelvis, layout);
    mfp_character_def *def = input_block(sizeof *def, layout);
    mfp_status s = MFP_ERR_NO_MEMORY;
    if (limbs && pelvis && def) {
        scene_character(def, limbs, pelvis, i);
        s = mfp_character_create(c->ctx, def, &c->chars[i]);
    }
    free(limbs), free(pelvis), free(def);
    return s;
}

caller_2_0 *caller_2_0_open(mfp_ground *ground, enum layout layout, mfp_status *status) {
    caller_2_0 *c = calloc(1, sizeof *c);
    mfp_context_def *def = input_block(sizeof *def, layout);
    *status = MFP_ERR_NO_MEMORY;
    if (c && def) {
        c->ground = ground;
        scene_context(def, ground);
        *status = mfp_context_create(def, &c->ctx);
    }
    free(def);
    for (int i = 0; i < SCENE_CHARACTERS && *status == MFP_OK; ++i) *status = create_character(c, i, layout);
    if (*status == MFP_OK) return c;
    caller_2_0_close(c);
    return NULL;
}

void caller_2_0_close(caller_2_0 *c) {
    if (c) mfp_context_destroy(c->ctx);
    free(c);
}

mfp_character *caller_2_0_character(const caller_2_0 *c, int i) { return c->chars[i]; }

/* A step's outputs after the library wrote them: nothing past them, their struct_size kept. */
static mfp_status outputs_kept_in_place(const mfp_frame_output *out, int count, mfp_status s) {
    if (!guard_intact(out, count * sizeof *out)) return GUARD_WRITTEN;
    for (int i = 0; i < count && s == MFP_OK; ++i)
        if (out[i].struct_size != sizeof *out) return SIZE_REWRITTEN;
    return s;
}

/* Each character by mfp_step, each input and output a block of its own. */
static mfp_status step_one_by_one(caller_2_0 *c, int frame, enum layout layout, unsigned char *outputs) {
    mfp_status s = MFP_OK;
    for (int i = 0; i < SCENE_CHARACTERS && s == MFP_OK; ++i) {
        mfp_frame_input *in = input_block(sizeof *in, layout);
        mfp_frame_output *out = output_block(sizeof *out);
        s = MFP_ERR_NO_MEMORY;
        if (in && out) {
            scene_pose(in, i, frame);
            in->struct_size = sizeof *in;
            out->struct_size = sizeof *out;
            s = outputs_kept_in_place(out, 1, mfp_step(c->chars[i], in, out));
            memcpy(outputs + i * sizeof *out, out, sizeof *out);
        }
        free(in), free(out);
    }
    return s;
}

/* Every character at once, by mfp_step_many or in two phases: one array of inputs, one of outputs. */
static mfp_status step_together(caller_2_0 *c, int frame, enum path path, enum layout layout, unsigned char *outputs) {
    mfp_frame_input *in = input_block(SCENE_CHARACTERS * sizeof *in, layout);
    mfp_frame_output *out = output_block(SCENE_CHARACTERS * sizeof *out);
    mfp_ray *rays = malloc(SCENE_MAX_RAYS * sizeof *rays);
    mfp_hit *hits = malloc(SCENE_MAX_RAYS * sizeof *hits);
    mfp_status s = MFP_ERR_NO_MEMORY;
    if (in && out && rays && hits) {
        for (int i = 0; i < SCENE_CHARACTERS; ++i) {
            scene_pose(&in[i], i, frame);
            in[i].struct_size = sizeof in[i];
            out[i].struct_size = sizeof out[i];
        }
        int32_t ray_count = 0;
        if (path == BY_STEP_MANY) s = mfp_step_many(c->ctx, c->chars, in, out, SCENE_CHARACTERS);
        else s = mfp_step_begin(c->ctx, c->chars, in, SCENE_CHARACTERS, rays, SCENE_MAX_RAYS, &ray_count);
        if (path == IN_TWO_PHASES && s == MFP_OK) {
            mfp_ground_raycast(rays, hits, ray_count, c->ground);
            s = mfp_step_end(c->ctx, hits, ray_count, out);
            mfp_step_cancel(c->ctx); /* a refused mfp_step_end leaves the step open */
        }
        s = outputs_kept_in_place(out, SCENE_CHARACTERS, s);
        memcpy(outputs, out, SCENE_CHARACTERS * sizeof *out);
    }
    free(in), free(out), free(rays), free(hits);
    return s;
}

mfp_status caller_2_0_step(caller_2_0 *c, int frame, enum path path, enum layout layout, unsigned char *outputs) {
    return path == BY_STEP ? step_one_by_one(c, frame, layout, outputs) : step_together(c, frame, path, layout, outputs);
}

mfp_status caller_2_0_retune(caller_2_0 *c, enum layout layout) {
    mfp_limb_def *limb = input_block(sizeof *limb, layout);
    mfp_pelvis_def *pelvis = input_block(sizeof *pelvis, layout);
    mfp_status s = MFP_ERR_NO_MEMORY;
    if (limb && pelvis) {
        scene_retuned_limb(limb);
        scene_retuned_pelvis(pelvis);
        s = mfp_set_limb_def(c->chars[0], limb);
        if (s == MFP_OK) s = mfp_set_pelvis_def(c->chars[1], pelvis);
    }
    free(limb), free(pelvis);
    return s;
}

/* What a getter wrote: nothing past the struct, its struct_size kept; then its bytes copied out. */
static mfp_status read_into(const void *def, size_t size, unsigned char *bytes, mfp_status s) {
    if (!guard_intact(def, size)) return GUARD_WRITTEN;
    uint32_t struct_size;
    memcpy(&struct_size, def, sizeof struct_size);
    if (s == MFP_OK && struct_size != size) return SIZE_REWRITTEN;
    memcpy(bytes, def, size);
    return s;
}

mfp_status caller_2_0_read_back(caller_2_0 *c, int i, int32_t limb, unsigned char *limb_def, unsigned char *pelvis_def) {
    mfp_limb_def *l = output_block(sizeof *l);
    mfp_pelvis_def *p = output_block(sizeof *p);
    mfp_status s = MFP_ERR_NO_MEMORY;
    if (l && p) {
        l->struct_size = sizeof *l;
        p->struct_size = sizeof *p;
        s = read_into(l, sizeof *l, limb_def, mfp_get_limb_def(c->chars[i], limb, l));
        if (s == MFP_OK) s = read_into(p, sizeof *p, pelvis_def, mfp_get_pelvis_def(c->chars[i], p));
    }
    free(l), free(p);
    if (s != MFP_OK) return s;
    /* Set back from exact blocks: what a getter gave a 2.0 caller is a sound 2.0 definition. */
    l = input_block(sizeof *l, EXACT);
    p = input_block(sizeof *p, EXACT);
    s = MFP_ERR_NO_MEMORY;
    if (l && p) {
        memcpy(l, limb_def, sizeof *l);
        memcpy(p, pelvis_def, sizeof *p);
        s = mfp_set_limb_def(c->chars[i], l);
        if (s == MFP_OK) s = mfp_set_pelvis_def(c->chars[i], p);
    }
    free(l), free(p);
    return s;
}

unsigned caller_2_0_defaults_written_past(void) {
    mfp_context_def *context = output_block(sizeof *context);
    mfp_limb_def *limb = output_block(sizeof *limb);
    mfp_pelvis_def *pelvis = output_block(sizeof *pelvis);
    mfp_character_def *character = output_block(sizeof *character);
    unsigned past = 0;
    if (context && limb && pelvis && character) {
        mfp_context_def_default(context);
        mfp_limb_def_default(limb, MFP_LIMB_LEFT_FOOT);
        mfp_pelvis_def_default(pelvis);
        mfp_character_def_default(character);
        past |= guard_intact(context, sizeof *context) ? 0 : 1u << G_CONTEXT_DEF;
        past |= guard_intact(limb, sizeof *limb) ? 0 : 1u << G_LIMB_DEF;
        past |= guard_intact(pelvis, sizeof *pelvis) ? 0 : 1u << G_PELVIS_DEF;
        past |= guard_intact(character, sizeof *character) ? 0 : 1u << G_CHARACTER_DEF;
    }
    free(context), free(limb), free(pelvis), free(character);
    return past;
}

/* Structs grow (mfp.h, "Conventions"): a library whose structs are longer than a caller's still
   serves it. This program is built against a generated future mfp.h (make-future-header.sh:
   one field appended to every struct with struct_size) and linked with the library's sources
   built against that header; caller_2_0.c, built against the real mfp.h, is a 2.0 caller in the
   same program. They step the same characters over the reference ground side by side, and every
   struct_size from the 2.0 size to the library's is tried against the full size, and every other
   size refused. In the native build everything here is built with AddressSanitizer. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "mixed_arrays.h"
#include "step_sizes.h"

static mfp_ground *g_ground;

static int open_ground(void **state) {
    (void)state;
    g_ground = scene_ground();
    return g_ground ? 0 : -1;
}
static int close_ground(void **state) {
    (void)state;
    mfp_ground_destroy(g_ground);
    return 0;
}

/* The 2.0 caller's structs have the 2.0 sizes; the library's, as it reports them, are this
   header's, longer; and the fields before the appended one kept their places. */
static void the_library_is_longer_than_the_2_0_caller(void **state) {
    (void)state;
    uint32_t caller[G_COUNT];
    caller_2_0_sizes(caller);
    for (int g = 0; g < G_COUNT; ++g) {
        const grown_struct *s = &kGrown[g];
        print_message("%-18s 2.0 caller %3u, library %3u bytes\n", s->name, (unsigned)caller[g], (unsigned)s->size);
        assert_int_equal(caller[g], s->size_2_0);
        assert_int_equal(mfp_abi_sizeof(s->type_id), s->size);
        assert_true(s->appended_at >= s->size_2_0);
        assert_true(s->size >= s->size_2_0 + 4);
    }
}

/* What the side by side run saw, so that its comparisons are of outputs that mean something. */
typedef struct seen {
    int grounded, planted, reached, body_turned, pelvis_moved;
} seen;
static void note(seen *n, const mfp_frame_output *out) {
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        n->grounded |= (out->limbs[l].flags & MFP_FLAG_GROUNDED) != 0;
        n->planted |= (out->limbs[l].flags & MFP_FLAG_PLANTED) != 0;
        n->reached |= (out->limbs[l].flags & MFP_FLAG_REACHED) != 0;
    }
    n->body_turned |= out->body_rotation.w != MFP_FIXED_ONE;
    n->pelvis_moved |= out->pelvis_offset.x != 0 || out->pelvis_offset.y != 0 || out->pelvis_offset.z != 0;
}

/* Every frame of the scene from the 2.0 caller (each path in turn, its inputs exact or poisoned)
   and from the full one: the 2.0 bytes of every output equal, every state hash equal. */
static void side_by_side(enum layout created) {
    mfp_status status = MFP_ERR_NULL;
    caller_2_0 *old = caller_2_0_open(g_ground, created, &status);
    assert_int_equal(status, MFP_OK);
    mfp_context *ctx = full_context(g_ground);
    full_set full;
    assert_int_equal(full_create(&full, ctx), MFP_OK);
    const size_t size = MFP_SIZE_2_0_FRAME_OUTPUT;
    seen n = {0, 0, 0, 0, 0};
    for (int f = 0; f < SCENE_FRAMES; ++f) {
        if (f == SCENE_RETUNE_FRAME) {
            assert_int_equal(caller_2_0_retune(old, (enum layout)(f % 2)), MFP_OK);
            full_retune(&full);
        }
        unsigned char old_out[SCENE_CHARACTERS * MFP_SIZE_2_0_FRAME_OUTPUT];
        mfp_frame_output out[SCENE_CHARACTERS];
        const mfp_status s = caller_2_0_step(old, f, (enum path)(f % PATH_COUNT), (enum layout)(f / PATH_COUNT % 2), old_out);
        if (s != MFP_OK) fail_msg("frame %d, path %d: the 2.0 caller's step gave %d", f, f % PATH_COUNT, s);
        full_step(&full, f, out);
        for (int c = 0; c < SCENE_CHARACTERS; ++c) {
            if (memcmp(old_out + c * size + 4, (const unsigned char *)&out[c] + 4, size - 4))
                fail_msg("frame %d, character %d: the 2.0 output differs from the full one", f, c);
            if (hash_of(caller_2_0_character(old, c)) != hash_of(full.chars[c]))
                fail_msg("frame %d, character %d: the state hashes differ", f, c);
            note(&n, &out[c]);
        }
    }
    print_message("seen: grounded %d, planted %d, reached %d, body turned %d, pelvis moved %d\n", n.grounded, n.planted,
                  n.reached, n.body_turned, n.pelvis_moved);
    assert_true(n.grounded && n.planted && n.reached && n.body_turned && n.pelvis_moved);
    /* The definitions read back into 2.0 structs are the full ones' first bytes, and setting
       them back changes nothing. */
    for (int c = 0; c < SCENE_CHARACTERS; ++c)
        for (int i = 0; i < kSceneLimbCount[c]; ++i) {
            const int32_t id = kSceneLimbs[c][i];
            unsigned char limb[MFP_SIZE_2_0_LIMB_DEF], pelvis[MFP_SIZE_2_0_PELVIS_DEF];
            mfp_limb_def full_limb;
            mfp_pelvis_def full_pelvis;
            mfp_limb_def_default(&full_limb, id);
            mfp_pelvis_def_default(&full_pelvis);
            assert_int_equal(caller_2_0_read_back(old, c, id, limb, pelvis), MFP_OK);
            assert_int_equal(mfp_get_limb_def(full.chars[c], id, &full_limb), MFP_OK);
            assert_int_equal(mfp_get_pelvis_def(full.chars[c], &full_pelvis), MFP_OK);
            assert_memory_equal(limb + 4, (unsigned char *)&full_limb + 4, sizeof limb - 4);
            assert_memory_equal(pelvis + 4, (unsigned char *)&full_pelvis + 4, sizeof pelvis - 4);
            assert_true(hash_of(caller_2_0_character(old, c)) == hash_of(full.chars[c]));
        }
    caller_2_0_close(old);
    mfp_context_destroy(ctx);
}
static void a_2_0_caller_steps_as_a_full_one(void **state) {
    (void)state;
    side_by_side(EXACT);
}
static void a_2_0_caller_with_poison_after_its_structs_too(void **state) {
    (void)state;
    side_by_side(POISONED);
}

/* Every size of the sweep on one check. */
typedef void (*size_check)(mfp_ground *g, uint32_t size);
static void sweep(enum grown g, size_check check) {
    uint32_t sizes[SWEEP_MAX];
    const int n = sweep_sizes(g, sizes);
    for (int i = 0; i < n; ++i) check(g_ground, sizes[i]);
}
static void definitions_take_every_size_in_range_and_refuse_the_rest(void **state) {
    (void)state;
    sweep(G_CONTEXT_DEF, context_def_sized);
    sweep(G_CHARACTER_DEF, character_def_sized);
    sweep(G_LIMB_DEF, limbs_sized);
    sweep(G_PELVIS_DEF, pelvis_sized);
    sweep(G_LIMB_DEF, set_limb_sized);
    sweep(G_PELVIS_DEF, set_pelvis_sized);
    sweep(G_LIMB_DEF, get_limb_sized);
    sweep(G_PELVIS_DEF, get_pelvis_sized);
}
static void steps_take_every_size_in_range_and_refuse_the_rest(void **state) {
    (void)state;
    sweep(G_FRAME_INPUT, step_input_sized);
    sweep(G_FRAME_OUTPUT, step_output_sized);
    sweep(G_FRAME_INPUT, step_many_inputs_sized);
    sweep(G_FRAME_INPUT, step_begin_inputs_sized);
    sweep(G_FRAME_OUTPUT, step_many_outputs_sized);
    sweep(G_FRAME_OUTPUT, step_end_outputs_sized);
}

static void arrays_of_mixed_sizes_are_refused(void **state) {
    (void)state;
    for (int reversed = 0; reversed < 2; ++reversed) {
        mixed_limbs(g_ground, reversed);
        for (int two_phases = 0; two_phases < 2; ++two_phases)
            for (int outputs = 0; outputs < 2; ++outputs) mixed_batch(g_ground, reversed, two_phases, outputs);
    }
}

/* mfp.h ("Conventions"): "fill one with its *_default() function", and nothing is written past
   struct_size. A 2.0 caller's struct is shorter than this library's, and *_default is given no
   size to know it by: it must still write no more than a 2.0 struct (guard bytes after it). */
static void defaults_write_only_a_2_0_caller_s_struct(void **state) {
    (void)state;
    const unsigned past = caller_2_0_defaults_written_past();
    for (int g = 0; g < G_COUNT; ++g)
        if (past & 1u << g) print_message("%s's *_default wrote past a 2.0 caller's struct\n", kGrown[g].name);
    assert_int_equal(past, 0);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_library_is_longer_than_the_2_0_caller),
        cmocka_unit_test(a_2_0_caller_steps_as_a_full_one),
        cmocka_unit_test(a_2_0_caller_with_poison_after_its_structs_too),
        cmocka_unit_test(definitions_take_every_size_in_range_and_refuse_the_rest),
        cmocka_unit_test(steps_take_every_size_in_range_and_refuse_the_rest),
        cmocka_unit_test(arrays_of_mixed_sizes_are_refused),
        cmocka_unit_test(defaults_write_only_a_2_0_caller_s_struct),
    };
    return cmocka_run_group_tests_name("growth", tests, open_ground, close_ground);
}

/* The bad-input contract (DESIGN §5), as a table: every public function that
   can fail, against every kind of bad input, with the status it must return.
   Each cell's sub-cases run on a fresh fixture; the status must be the cell's,
   and a failed call must leave everything as it was (the characters' states
   and saved bytes, their debug rays, the ground, the outputs, and a create's
   out-parameter). Contradicting hits are the exception: the step succeeds, as
   if every ray had missed.

   test_contract --table prints the table as Markdown; README.md shows it
   (tests/check-contract-table.sh keeps the two equal). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "contract_cells.h"

enum column {
    C_NULL, C_SIZE, C_INVALID, C_ABSENT, C_LENGTH, C_VECTOR, C_RANGE, C_BUFFER, C_HOSTILE, C_CALLBACK, C_STATE,
    C_COUNT
};
static const char *const kColumnNames[C_COUNT] = {
    "NULL pointer", "wrong struct_size", "not a limb id, flag, layer, count or index", "absent limb",
    "zero or negative length or time", "zero vector or non-rotation", "number out of range", "buffer too small",
    "hostile hits", "failing callback", "corrupt state"};

typedef mfp_status (*cell_fn)(fixture *f, int k);
typedef struct cell {
    cell_fn run;
    mfp_status want;
} cell;
typedef struct row {
    const char *function;
    cell cells[C_COUNT];
} row;

#define NUL(fn) [C_NULL] = {fn, MFP_ERR_NULL}
#define SIZE(fn) [C_SIZE] = {fn, MFP_ERR_STRUCT_SIZE}
#define INVALID(fn) [C_INVALID] = {fn, MFP_ERR_INVALID_ARG}
#define ABSENT(fn) [C_ABSENT] = {fn, MFP_ERR_NO_LIMB}
#define LENGTH(fn, want) [C_LENGTH] = {fn, want}
#define VECTOR(fn) [C_VECTOR] = {fn, MFP_ERR_INVALID_ARG}
#define RANGE(fn) [C_RANGE] = {fn, MFP_ERR_RANGE}
#define BUFFER(fn) [C_BUFFER] = {fn, MFP_ERR_BUFFER_TOO_SMALL}
#define HOSTILE(fn) [C_HOSTILE] = {fn, MFP_OK}
#define CALLBACK(fn) [C_CALLBACK] = {fn, MFP_ERR_CALLBACK}
#define STATE(fn) [C_STATE] = {fn, MFP_ERR_BAD_STATE}

static const row kContract[] = {
    {"mfp_context_create", {NUL(context_create_null), SIZE(context_create_size)}},
    {"mfp_context_reserve", {NUL(context_reserve_null), RANGE(context_reserve_range)}},
    {"mfp_character_create",
     {NUL(character_create_null), SIZE(character_create_size), INVALID(character_create_invalid),
      LENGTH(character_create_length, MFP_ERR_RANGE), VECTOR(character_create_vector), RANGE(character_create_range)}},
    {"mfp_set_limb_active", {NUL(set_active_null), INVALID(set_active_invalid), ABSENT(set_active_absent)}},
    {"mfp_is_limb_active", {NUL(is_active_null), INVALID(is_active_invalid), ABSENT(is_active_absent)}},
    {"mfp_set_layer_mask", {NUL(set_mask_null)}},
    {"mfp_get_layer_mask", {NUL(get_mask_null)}},
    {"mfp_enable_plant, mfp_disable_plant",
     {NUL(ramp_null), INVALID(ramp_invalid), ABSENT(ramp_absent), RANGE(ramp_range)}},
    {"mfp_set_plant_blend_weight",
     {NUL(set_weight_null), INVALID(set_weight_invalid), ABSENT(set_weight_absent), RANGE(set_weight_range)}},
    {"mfp_get_plant_blend_weight", {NUL(get_weight_null), INVALID(get_weight_invalid), ABSENT(get_weight_absent)}},
    {"mfp_set_limb_def",
     {NUL(set_limb_null), SIZE(set_limb_size), INVALID(set_limb_invalid), ABSENT(set_limb_absent),
      LENGTH(set_limb_length, MFP_ERR_RANGE), VECTOR(set_limb_vector), RANGE(set_limb_range)}},
    {"mfp_get_limb_def", {NUL(get_limb_null), SIZE(get_limb_size), INVALID(get_limb_invalid), ABSENT(get_limb_absent)}},
    {"mfp_set_pelvis_def",
     {NUL(set_pelvis_null), SIZE(set_pelvis_size), INVALID(set_pelvis_invalid),
      LENGTH(set_pelvis_length, MFP_ERR_RANGE), RANGE(set_pelvis_range)}},
    {"mfp_get_pelvis_def", {NUL(get_pelvis_null), SIZE(get_pelvis_size)}},
    {"mfp_step",
     {NUL(step_null), SIZE(step_size), LENGTH(step_length, MFP_ERR_RANGE), VECTOR(step_vector), RANGE(step_range),
      HOSTILE(step_hostile), CALLBACK(step_callback)}},
    {"mfp_step_many",
     {NUL(many_null), SIZE(many_size), INVALID(many_invalid), LENGTH(many_length, MFP_ERR_RANGE),
      VECTOR(many_vector), RANGE(many_range), HOSTILE(many_hostile), CALLBACK(many_callback)}},
    {"mfp_get_debug_rays", {NUL(debug_rays_null), RANGE(debug_rays_range), BUFFER(debug_rays_buffer)}},
    {"mfp_save_state", {NUL(save_null), BUFFER(save_buffer)}},
    {"mfp_load_state", {NUL(load_null), STATE(load_corrupt)}},
    {"mfp_state_hash", {NUL(hash_null)}},
    {"mfp_solve_two_bone", {NUL(solve_null), LENGTH(solve_length, MFP_ERR_INVALID_ARG), RANGE(solve_range)}},
    {"mfp_ground_create", {NUL(ground_create_null)}},
    {"mfp_ground_add_plane", {NUL(plane_null), INVALID(plane_invalid), VECTOR(plane_vector), RANGE(plane_range)}},
    {"mfp_ground_add_box",
     {NUL(box_null), INVALID(box_invalid), LENGTH(box_length, MFP_ERR_RANGE), VECTOR(box_vector), RANGE(box_range)}},
    {"mfp_ground_add_heightfield",
     {NUL(field_null), INVALID(field_invalid), LENGTH(field_length, MFP_ERR_RANGE), RANGE(field_range)}},
    {"mfp_ground_add_triangles", {NUL(mesh_null), INVALID(mesh_invalid), RANGE(mesh_range)}},
    {"mfp_ground_raycast (returns non-zero)", {NUL(raycast_null), INVALID(raycast_invalid)}},
    {"mfp_fixed_from_double_checked", {NUL(checked_null), RANGE(checked_range)}},
};
#define ROW_COUNT (sizeof kContract / sizeof kContract[0])

static int g_subcases;

/* Every sub-case of one cell, each on its own fixture. */
static void check_cell(const row *r, int column) {
    const cell *c = &r->cells[column];
    for (int k = 0;; ++k) {
        fixture f;
        fixture_open(&f);
        snapshot before, after;
        take_snapshot(&f, &before);
        const mfp_status got = c->run(&f, k);
        if (got == CELL_DONE) {
            fixture_close(&f);
            if (k == 0) fail_msg("%s / %s: the cell has no case", r->function, kColumnNames[column]);
            return;
        }
        take_snapshot(&f, &after);
        fixture_close(&f);
        ++g_subcases;
        if (got != c->want)
            fail_msg("%s / %s, case %d: %s, want %s", r->function, kColumnNames[column], k,
                     got == CELL_DIFFERS ? "not the same as all misses" : mfp_status_name(got), mfp_status_name(c->want));
        const char *changed = c->want == MFP_OK ? NULL : snapshot_difference(&before, &after);
        if (changed) fail_msg("%s / %s, case %d: failed, but changed %s", r->function, kColumnNames[column], k, changed);
    }
}

static void every_cell_returns_its_status_and_changes_nothing(void **state) {
    (void)state;
    int cells = 0;
    for (size_t r = 0; r < ROW_COUNT; ++r)
        for (int c = 0; c < C_COUNT; ++c)
            if (kContract[r].cells[c].run) check_cell(&kContract[r], c), ++cells;
    print_message("%d cells, %d cases\n", cells, g_subcases);
}

/* The fixture itself works: without bad input the same calls succeed, so a cell's status is the
   bad input's doing. */
static void the_fixture_steps_and_places(void **state) {
    (void)state;
    fixture f;
    fixture_open(&f);
    assert_int_equal(mfp_step(f.ch, &f.in, &f.out), MFP_OK);
    assert_true(f.out.limbs[MFP_LIMB_LEFT_FOOT].flags & MFP_FLAG_GROUNDED);
    mfp_character *chars[2] = {f.ch, f.other};
    assert_int_equal(mfp_step_many(f.ctx, chars, f.inputs, f.outputs, 2), MFP_OK);
    int32_t n = 0;
    assert_int_equal(mfp_get_debug_rays(f.ch, NULL, 0, &n), MFP_OK);
    assert_true(n >= 3);
    assert_int_equal(mfp_load_state(f.ch, f.state, f.state_size), MFP_OK);
    fixture_close(&f);
}

static void print_table(void) {
    printf("| function |");
    for (int c = 0; c < C_COUNT; ++c) printf(" %s |", kColumnNames[c]);
    printf("\n| --- |");
    for (int c = 0; c < C_COUNT; ++c) printf(" --- |");
    printf("\n");
    for (size_t r = 0; r < ROW_COUNT; ++r) {
        printf("| `%s` |", kContract[r].function);
        for (int c = 0; c < C_COUNT; ++c) {
            const cell *x = &kContract[r].cells[c];
            const char *name = x->run ? mfp_status_name(x->want) : NULL;
            if (!name) printf(" — |");
            else printf(" %s |", strncmp(name, "MFP_ERR_", 8) == 0 ? name + 8 : name + 4);
        }
        printf("\n");
    }
}

int main(int argc, char **argv) {
    if (argc == 2 && strcmp(argv[1], "--table") == 0) return print_table(), 0;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_fixture_steps_and_places),
        cmocka_unit_test(every_cell_returns_its_status_and_changes_nothing),
    };
    return cmocka_run_group_tests_name("contract", tests, NULL, NULL);
}

/* The bad-input contract (docs/DESIGN.md, "Bad input"), as a table: every
   public function that can fail, against every kind of bad input, with the
   status it must return. Each cell's sub-cases run on a fresh fixture; the
   status must be the cell's, and a failed call must leave everything as it
   was (the characters' states, what their getters read, their debug rays,
   the ground, the outputs, every out-parameter, the raycast callback uncalled
   and the allocator's blocks), leak nothing, and the character must step on
   exactly like a twin that never saw the call. Two kinds of bad input are
   the exception and succeed: contradicting hits, as if every ray had missed,
   and garbage in an absent limb's pose, which is ignored.

   The other tests here hold the fixture and the boundary to the calls that
   must succeed (so that a cell's status is the bad input's doing): the same
   calls without bad input, and the edges of every range.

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
    C_OPEN, C_COUNT
};
static const char *const kColumnNames[C_COUNT] = {
    "NULL pointer", "wrong struct_size", "not a limb id, flag, layer, count or index", "absent limb",
    "zero or negative length or time", "zero vector or non-rotation", "number out of range", "buffer too small",
    "hostile hits", "failing callback", "corrupt state", "a step is open"};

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
#define IGNORED(fn) [C_ABSENT] = {fn, MFP_OK} /* an absent limb's pose */
#define LENGTH(fn, want) [C_LENGTH] = {fn, want}
#define VECTOR(fn) [C_VECTOR] = {fn, MFP_ERR_INVALID_ARG}
#define RANGE(fn) [C_RANGE] = {fn, MFP_ERR_RANGE}
#define BUFFER(fn) [C_BUFFER] = {fn, MFP_ERR_BUFFER_TOO_SMALL}
#define HOSTILE(fn) [C_HOSTILE] = {fn, MFP_OK}
#define CALLBACK(fn) [C_CALLBACK] = {fn, MFP_ERR_CALLBACK}
#define STATE(fn) [C_STATE] = {fn, MFP_ERR_BAD_STATE}
#define OPEN(fn) [C_OPEN] = {fn, MFP_ERR_IN_STEP}
#define ANSWERS(fn) [C_OPEN] = {fn, MFP_OK} /* a getter, while a step is open */

static const row kContract[] = {
    {"mfp_context_create", {NUL(context_create_null), SIZE(context_create_size)}},
    {"mfp_context_reserve", {NUL(context_reserve_null), RANGE(context_reserve_range), OPEN(context_reserve_open)}},
    {"mfp_character_create",
     {NUL(character_create_null), SIZE(character_create_size), INVALID(character_create_invalid),
      LENGTH(character_create_length, MFP_ERR_RANGE), VECTOR(character_create_vector), RANGE(character_create_range),
      OPEN(character_create_open)}},
    {"mfp_set_limb_active",
     {NUL(set_active_null), INVALID(set_active_invalid), ABSENT(set_active_absent), OPEN(set_active_open)}},
    {"mfp_is_limb_active",
     {NUL(is_active_null), INVALID(is_active_invalid), ABSENT(is_active_absent), ANSWERS(getters_open)}},
    {"mfp_set_layer_mask", {NUL(set_mask_null), OPEN(set_mask_open)}},
    {"mfp_get_layer_mask", {NUL(get_mask_null), ANSWERS(getters_open)}},
    {"mfp_enable_plant, mfp_disable_plant",
     {NUL(ramp_null), INVALID(ramp_invalid), ABSENT(ramp_absent), RANGE(ramp_range), OPEN(ramp_open)}},
    {"mfp_set_plant_blend_weight",
     {NUL(set_weight_null), INVALID(set_weight_invalid), ABSENT(set_weight_absent), RANGE(set_weight_range),
      OPEN(set_weight_open)}},
    {"mfp_get_plant_blend_weight",
     {NUL(get_weight_null), INVALID(get_weight_invalid), ABSENT(get_weight_absent), ANSWERS(getters_open)}},
    {"mfp_set_limb_def",
     {NUL(set_limb_null), SIZE(set_limb_size), INVALID(set_limb_invalid), ABSENT(set_limb_absent),
      LENGTH(set_limb_length, MFP_ERR_RANGE), VECTOR(set_limb_vector), RANGE(set_limb_range), OPEN(set_limb_open)}},
    {"mfp_get_limb_def",
     {NUL(get_limb_null), SIZE(get_limb_size), INVALID(get_limb_invalid), ABSENT(get_limb_absent),
      ANSWERS(getters_open)}},
    {"mfp_set_pelvis_def",
     {NUL(set_pelvis_null), SIZE(set_pelvis_size), INVALID(set_pelvis_invalid),
      LENGTH(set_pelvis_length, MFP_ERR_RANGE), RANGE(set_pelvis_range), OPEN(set_pelvis_open)}},
    {"mfp_get_pelvis_def", {NUL(get_pelvis_null), SIZE(get_pelvis_size), ANSWERS(getters_open)}},
    {"mfp_step",
     {NUL(step_null), SIZE(step_size), IGNORED(step_absent), LENGTH(step_length, MFP_ERR_RANGE), VECTOR(step_vector),
      RANGE(step_range), HOSTILE(step_hostile), CALLBACK(step_callback), OPEN(step_open)}},
    {"mfp_step_many",
     {NUL(many_null), SIZE(many_size), INVALID(many_invalid), IGNORED(many_absent), LENGTH(many_length, MFP_ERR_RANGE),
      VECTOR(many_vector), RANGE(many_range), HOSTILE(many_hostile), CALLBACK(many_callback), OPEN(many_open)}},
    {"mfp_step_begin",
     {NUL(begin_null), SIZE(begin_size), INVALID(begin_invalid), LENGTH(begin_length, MFP_ERR_RANGE),
      VECTOR(begin_vector), RANGE(begin_range), BUFFER(begin_buffer), OPEN(begin_open)}},
    {"mfp_step_end", {NUL(end_null), SIZE(end_size), INVALID(end_invalid)}},
    {"mfp_step_many_parallel",
     {NUL(many_parallel_null), SIZE(many_parallel_size), INVALID(many_parallel_invalid), IGNORED(many_parallel_absent),
      LENGTH(many_parallel_length, MFP_ERR_RANGE), VECTOR(many_parallel_vector), RANGE(many_parallel_range),
      HOSTILE(many_parallel_hostile), CALLBACK(many_parallel_callback), OPEN(many_parallel_open)}},
    {"mfp_step_begin_parallel",
     {NUL(begin_parallel_null), SIZE(begin_parallel_size), INVALID(begin_parallel_invalid),
      LENGTH(begin_parallel_length, MFP_ERR_RANGE), VECTOR(begin_parallel_vector), RANGE(begin_parallel_range),
      BUFFER(begin_parallel_buffer), OPEN(begin_parallel_open)}},
    {"mfp_step_end_parallel", {NUL(end_parallel_null), SIZE(end_parallel_size), INVALID(end_parallel_invalid)}},
    {"mfp_get_debug_rays",
     {NUL(debug_rays_null), RANGE(debug_rays_range), BUFFER(debug_rays_buffer), ANSWERS(getters_open)}},
    {"mfp_save_state", {NUL(save_null), BUFFER(save_buffer), OPEN(save_open)}},
    {"mfp_load_state", {NUL(load_null), STATE(load_corrupt), OPEN(load_open)}},
    {"mfp_state_hash", {NUL(hash_null), ANSWERS(getters_open)}},
    {"mfp_solve_two_bone", {NUL(solve_null), LENGTH(solve_length, MFP_ERR_INVALID_ARG), RANGE(solve_range)}},
    {"mfp_ground_create", {NUL(ground_create_null)}},
    {"mfp_ground_add_plane", {NUL(plane_null), INVALID(plane_invalid), VECTOR(plane_vector), RANGE(plane_range)}},
    {"mfp_ground_add_box",
     {NUL(box_null), INVALID(box_invalid), LENGTH(box_length, MFP_ERR_RANGE), VECTOR(box_vector), RANGE(box_range)}},
    {"mfp_ground_add_heightfield",
     {NUL(field_null), INVALID(field_invalid), LENGTH(field_length, MFP_ERR_RANGE), RANGE(field_range)}},
    {"mfp_ground_add_triangles", {NUL(mesh_null), INVALID(mesh_invalid), RANGE(mesh_range)}},
    {"mfp_ground_set_velocity", {NUL(velocity_null), INVALID(velocity_invalid), RANGE(velocity_range)}},
    {"mfp_ground_move_shape", {NUL(move_null), INVALID(move_invalid), RANGE(move_range)}},
    {"mfp_ground_raycast (returns non-zero)", {NUL(raycast_null), INVALID(raycast_invalid)}},
    {"mfp_fixed_from_double_checked", {NUL(checked_null), RANGE(checked_range)}},
    {"mfp_abi_sizeof (returns -1)", {INVALID(abi_sizeof_invalid)}},
};
#define ROW_COUNT (sizeof kContract / sizeof kContract[0])

static int g_subcases;

static const char *status_text(mfp_status s, const char *what) {
    if (s == CELL_DIFFERS) return "not as its twin";
    if (s == CELL_WRONG) return what ? what : "wrong";
    return mfp_status_name(s);
}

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
        const int failed = c->want != MFP_OK;
        const char *changed = failed ? snapshot_difference(&before, &after) : NULL;
        const char *diverged = failed && !changed ? fixture_steps_like_a_twin(&f) : NULL;
        const int setup_failures = f.setup_failures;
        const char *memory = fixture_close(&f);
        ++g_subcases;
        assert_int_equal(setup_failures, 0);
        char where[256];
        snprintf(where, sizeof where, "%s / %s, case %d%s%s%s", r->function, kColumnNames[column], k,
                 f.what ? " (" : "", f.what ? f.what : "", f.what ? ")" : "");
        if (got != c->want) fail_msg("%s: %s, want %s", where, status_text(got, f.what), mfp_status_name(c->want));
        if (changed) fail_msg("%s: failed, but changed %s", where, changed);
        if (diverged) fail_msg("%s: failed, then stepped unlike a twin: %s", where, diverged);
        if (memory) fail_msg("%s: %s", where, memory);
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
    assert_int_equal(f.setup_failures, 0);
    /* Its history, unlike every default. */
    int32_t active = -1;
    mfp_fixed weight = -1;
    uint32_t mask = 0;
    assert_int_equal(mfp_is_limb_active(f.ch, RF, &active), MFP_OK);
    assert_int_equal(active, 0);
    assert_int_equal(mfp_get_plant_blend_weight(f.ch, LF, &weight), MFP_OK);
    assert_int_equal(weight, MFP_FIXED_ONE / 2);
    assert_int_equal(mfp_get_plant_blend_weight(f.ch, RH, &weight), MFP_OK);
    assert_int_equal(weight, MFP_FIXED_ONE / 4);
    assert_int_equal(mfp_get_layer_mask(f.ch, &mask), MFP_OK);
    assert_int_equal(mask, 0x00FF00F3u);
    assert_int_equal(mfp_step(f.ch, &f.in, &f.out), MFP_OK);
    assert_true(f.out.limbs[MFP_LIMB_LEFT_FOOT].flags & MFP_FLAG_GROUNDED);
    assert_true(f.out.limbs[MFP_LIMB_LEFT_FOOT].flags & MFP_FLAG_PLANTED);
    assert_true(f.out.limbs[MFP_LIMB_RIGHT_HAND].flags & MFP_FLAG_PLANTED);
    mfp_character *chars[2] = {f.ch, f.other};
    assert_int_equal(mfp_step_many(f.ctx, chars, f.inputs, f.outputs, 2), MFP_OK);
    /* The debug rays: the left foot and the right hand are planted and draw them, 3 rays from
       the FK foot and 3 from the plant each. */
    int32_t n = 0, count = 0;
    mfp_debug_ray rays[12];
    assert_int_equal(mfp_get_debug_rays(f.ch, NULL, 0, &n), MFP_OK);
    assert_int_equal(n, 12);
    assert_int_equal(mfp_get_debug_rays(f.ch, rays, n, &count), MFP_OK);
    assert_int_equal(count, n);
    assert_int_equal(mfp_load_state(f.ch, f.state, f.state_size), MFP_OK);
    assert_null(fixture_close(&f));
}

/* Sound hits (half way along each ray, normals of length 3) ground every limb of a fresh
   character and fade its IK in: the hostile hits differ from them by their one defect. */
static void sound_hits_ground_every_limb(void **state) {
    (void)state;
    fixture f;
    fixture_open(&f);
    f.rays = RAYS_SOUND;
    mfp_character *fresh = fixture_new_character(f.ctx, FIXTURE_LIMBS);
    assert_non_null(fresh);
    for (int frame = 1; frame <= 4; ++frame) {
        mfp_frame_input in;
        fixture_pose_moved(&in, frame);
        assert_int_equal(mfp_step(fresh, &in, &f.out), MFP_OK);
        for (int i = 0; i < FIXTURE_LIMBS; ++i) {
            assert_true(f.out.limbs[kFixtureLimbs[i]].flags & MFP_FLAG_GROUNDED);
            assert_true(f.out.limbs[kFixtureLimbs[i]].ik_weight > 0);
        }
    }
    assert_null(fixture_close(&f));
}

/* Each call on a fresh fixture must succeed. */
typedef mfp_status (*edge_fn)(fixture *f, int k);
static void each_accepted(edge_fn run, const char *what) {
    for (int k = 0;; ++k) {
        fixture f;
        fixture_open(&f);
        const mfp_status s = run(&f, k);
        const char *memory = fixture_close(&f);
        if (s == CELL_DONE) return;
        if (s != MFP_OK) fail_msg("%s, case %d (%s): %s", what, k, f.what ? f.what : "", status_text(s, f.what));
        if (memory) fail_msg("%s, case %d: %s", what, k, memory);
    }
}
/* Set, then read back as set. */
static mfp_status limb_edge(fixture *f, int k) {
    if (k >= COUNT(kLimbEdges)) return CELL_DONE;
    mfp_limb_def d = retuned_limb_def(LF), back = limb_def(LF);
    apply_defect(f, &kLimbEdges[k], &d);
    const mfp_status s = mfp_set_limb_def(f->ch, &d);
    if (s != MFP_OK) return s;
    mfp_get_limb_def(f->ch, LF, &back);
    return memcmp(&back, &d, sizeof d) ? (f->what = "does not read back as set", CELL_WRONG) : MFP_OK;
}
static mfp_status pelvis_edge(fixture *f, int k) {
    if (k >= COUNT(kPelvisEdges)) return CELL_DONE;
    mfp_pelvis_def d = retuned_pelvis_def(), back = pelvis_def();
    apply_defect(f, &kPelvisEdges[k], &d);
    const mfp_status s = mfp_set_pelvis_def(f->ch, &d);
    if (s != MFP_OK) return s;
    mfp_get_pelvis_def(f->ch, &back);
    return memcmp(&back, &d, sizeof d) ? (f->what = "does not read back as set", CELL_WRONG) : MFP_OK;
}
/* One limb; four, in reverse id order; the run-time functions at their edges. */
static mfp_status runtime_edge(fixture *f, int k) {
    creation c;
    creation_init(&c);
    if (k == 0) c.def.limb_count = 1;
    if (k == 1) {
        for (int i = 0; i < 4; ++i) c.limbs[i] = limb_def(3 - i);
        c.def.limb_count = 4;
    }
    if (k < 2) return mfp_character_create(f->ctx, &c.def, (mfp_character **)&f->created);
    SUB(2, mfp_enable_plant(f->ch, LF, 0))                    /* blend_speed >= 0 ... */
    SUB(3, mfp_enable_plant(f->ch, LF, 100 * MFP_FIXED_ONE))
    SUB(4, mfp_disable_plant(f->ch, RH, INT32_MAX))          /* ... with no upper bound */
    SUB(5, mfp_set_plant_blend_weight(f->ch, LF, 0))          /* weights 0..1, both ends */
    SUB(6, mfp_set_plant_blend_weight(f->ch, LF, MFP_FIXED_ONE))
    SUB(7, mfp_set_limb_active(f->ch, RF, 1))
    return CELL_DONE;
}
static mfp_status step_edge(fixture *f, int k) {
    mfp_frame_input in = f->in;
    if (k == 0) in.dt = MFP_FIXED_ONE;
    if (k == 1) in.dt = 1;
    if (k == 2) { /* a joint exactly MFP_MAX_LIMB_REACH from the root on every axis */
        in.limbs[LF].knee_position.x = in.root_position.x + REACH;
        in.limbs[LF].knee_position.y = in.root_position.y - REACH;
        in.limbs[LF].knee_position.z = in.root_position.z + REACH;
    }
    if (k == 3) shift_input(&in, MAX_COORDINATE - MFP_FIXED_ONE, 0, 0), in.limbs[RF].hip_position.x = MAX_COORDINATE;
    if (k == 4) in.limbs[LF].foot_rotation.w = MFP_FIXED_ONE * 109 / 100;  /* length 1.09 */
    if (k == 5) in.root_rotation.w = 0, in.root_rotation.y = MFP_FIXED_ONE * 91 / 100; /* length 0.91 */
    if (k > 5) return CELL_DONE;
    return step_with(f, in);
}
/* The ends of the struct_sizes accepted (mfp.h, "Conventions"): the 2.0 size and this library's
   sizeof (one size while this header is 2.0's; tests/growth/ tries every size between them with a
   library whose structs are longer). Each single struct at either end. */
static mfp_status size_edge(fixture *f, int k) {
    if (k >= 18) return CELL_DONE;
    const int at_2_0 = k % 2 == 0;
#define END_OF(type, size_2_0) (at_2_0 ? (size_2_0) : (uint32_t)sizeof(type))
    f->what = at_2_0 ? "struct_size at its 2.0 size" : "struct_size at sizeof";
    creation c;
    creation_init(&c);
    mfp_limb_def limb = retuned_limb_def(LF);
    mfp_pelvis_def pelvis = retuned_pelvis_def();
    mfp_frame_input in = f->in;
    out_param p = blank_param(0);
    switch (k / 2) {
        case 0: {
            mfp_context_def d = context_def(f);
            d.struct_size = END_OF(mfp_context_def, MFP_SIZE_2_0_CONTEXT_DEF);
            mfp_context *ctx = NULL;
            const mfp_status s = mfp_context_create(&d, &ctx);
            mfp_context_destroy(ctx);
            return s;
        }
        case 1: c.def.struct_size = END_OF(mfp_character_def, MFP_SIZE_2_0_CHARACTER_DEF); break;
        case 2: c.pelvis.struct_size = END_OF(mfp_pelvis_def, MFP_SIZE_2_0_PELVIS_DEF); break;
        case 3: limb.struct_size = END_OF(mfp_limb_def, MFP_SIZE_2_0_LIMB_DEF); return mfp_set_limb_def(f->ch, &limb);
        case 4: pelvis.struct_size = END_OF(mfp_pelvis_def, MFP_SIZE_2_0_PELVIS_DEF); return mfp_set_pelvis_def(f->ch, &pelvis);
        case 5: in.struct_size = END_OF(mfp_frame_input, MFP_SIZE_2_0_FRAME_INPUT); return step_with(f, in);
        case 6: f->out.struct_size = END_OF(mfp_frame_output, MFP_SIZE_2_0_FRAME_OUTPUT); return step_with(f, in);
        case 7: p.limb.struct_size = END_OF(mfp_limb_def, MFP_SIZE_2_0_LIMB_DEF); return mfp_get_limb_def(f->ch, LF, &p.limb);
        default: p.pelvis.struct_size = END_OF(mfp_pelvis_def, MFP_SIZE_2_0_PELVIS_DEF); return mfp_get_pelvis_def(f->ch, &p.pelvis);
    }
#undef END_OF
    return mfp_character_create(f->ctx, &c.def, (mfp_character **)&f->created);
}
static void the_edges_of_each_range_are_accepted(void **state) {
    (void)state;
    each_accepted(limb_edge, "mfp_set_limb_def");
    each_accepted(pelvis_edge, "mfp_set_pelvis_def");
    each_accepted(runtime_edge, "creation and the run-time functions");
    each_accepted(step_edge, "mfp_step");
    each_accepted(size_edge, "the struct_sizes");
}

/* Functions that cannot fail take bad input too: NULL, an unknown status. */
static void what_cannot_fail_takes_bad_input(void **state) {
    (void)state;
    mfp_context_destroy(NULL);
    mfp_character_destroy(NULL);
    mfp_ground_destroy(NULL);
    mfp_limb_def_default(NULL, 0);
    mfp_pelvis_def_default(NULL);
    mfp_character_def_default(NULL);
    mfp_context_def_default(NULL);
    static const struct {
        mfp_status status;
        const char *name;
    } kNames[] = {
        {MFP_OK, "MFP_OK"}, {MFP_ERR_NULL, "MFP_ERR_NULL"}, {MFP_ERR_STRUCT_SIZE, "MFP_ERR_STRUCT_SIZE"},
        {MFP_ERR_INVALID_ARG, "MFP_ERR_INVALID_ARG"}, {MFP_ERR_RANGE, "MFP_ERR_RANGE"},
        {MFP_ERR_NO_MEMORY, "MFP_ERR_NO_MEMORY"}, {MFP_ERR_CALLBACK, "MFP_ERR_CALLBACK"},
        {MFP_ERR_BAD_STATE, "MFP_ERR_BAD_STATE"}, {MFP_ERR_BUFFER_TOO_SMALL, "MFP_ERR_BUFFER_TOO_SMALL"},
        {MFP_ERR_NO_LIMB, "MFP_ERR_NO_LIMB"}, {MFP_ERR_IN_STEP, "MFP_ERR_IN_STEP"}, {1, "MFP_ERR_UNKNOWN"},
        {-11, "MFP_ERR_UNKNOWN"},
        {-100, "MFP_ERR_UNKNOWN"}, {INT32_MIN, "MFP_ERR_UNKNOWN"}, {INT32_MAX, "MFP_ERR_UNKNOWN"},
    };
    for (int i = 0; i < COUNT(kNames); ++i) assert_string_equal(mfp_status_name(kNames[i].status), kNames[i].name);
}

/* The sizes a binding checks its layout against, for every type id mfp.h names. */
static void every_type_id_gives_its_size(void **state) {
    (void)state;
    static const int32_t kSizes[] = {
        0, /* ids start at 1 */
        sizeof(mfp_vec3), sizeof(mfp_quat), sizeof(mfp_ray), sizeof(mfp_hit), sizeof(mfp_allocator),
        sizeof(mfp_context_def), sizeof(mfp_limb_def), sizeof(mfp_pelvis_def), sizeof(mfp_character_def),
        sizeof(mfp_limb_pose), sizeof(mfp_frame_input), sizeof(mfp_limb_output), sizeof(mfp_frame_output),
        sizeof(mfp_debug_ray), sizeof(mfp_two_bone_input), sizeof(mfp_two_bone_output),
    };
    assert_int_equal(COUNT(kSizes) - 1, MFP_TYPE_TWO_BONE_OUTPUT);
    assert_int_equal(MFP_TYPE_VEC3, 1);
    assert_int_equal(MFP_TYPE_LIMB_DEF, 7);
    for (int32_t id = MFP_TYPE_VEC3; id <= MFP_TYPE_TWO_BONE_OUTPUT; ++id) assert_int_equal(mfp_abi_sizeof(id), kSizes[id]);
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
        cmocka_unit_test(sound_hits_ground_every_limb),
        cmocka_unit_test(the_edges_of_each_range_are_accepted),
        cmocka_unit_test(what_cannot_fail_takes_bad_input),
        cmocka_unit_test(every_type_id_gives_its_size),
        cmocka_unit_test(every_cell_returns_its_status_and_changes_nothing),
    };
    return cmocka_run_group_tests_name("contract", tests, NULL, NULL);
}

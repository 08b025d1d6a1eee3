/* The cells of the bad-input contract: for each public function and each
   kind of bad input, sub-cases k = 0, 1, ... that make that call (CELL_DONE
   past the last). tests/test_contract.c runs every one on a fresh fixture.
   This part: contexts and character creation; then the bad definitions
   (contract_cells_defs.h), the run-time functions (contract_cells_runtime.h),
   stepping and state (contract_cells_step.h), and the solver, the ground and
   the values (contract_cells_ground.h). */
#ifndef MFP_CONTRACT_CELLS_H
#define MFP_CONTRACT_CELLS_H

#include <string.h>

#include "contract_fixture.h"

#define CELL_DONE 1       /* no such sub-case */
#define CELL_DIFFERS -100 /* a call that must succeed did not end as its twin did */
#define CELL_WRONG -101   /* the cell saw its call go wrong otherwise (fixture.what says how) */

#define CELL(name) static mfp_status name(fixture *f __attribute__((unused)), int k __attribute__((unused)))
#define SUB(n, expr) \
    if (k == (n)) return (expr);
/* A list and its length, for the helpers that pick sub-case k from lists. */
#define LIST(a) a, COUNT(a)

#include "contract_cells_defs.h"

static const mfp_vec3 kZero3 = {0, 0, 0}, kUp = {0, MFP_FIXED_ONE, 0}, kFar = {20000 * MFP_FIXED_ONE, 0, 0};
static const mfp_quat kIdentity = {0, 0, 0, MFP_FIXED_ONE}, kZeroQuat = {0, 0, 0, 0};
#define A5 0xA5A5A5A5u

static mfp_limb_def limb_def(int32_t limb) {
    mfp_limb_def d;
    mfp_limb_def_default(&d, limb);
    return d;
}
static mfp_pelvis_def pelvis_def(void) {
    mfp_pelvis_def d;
    mfp_pelvis_def_default(&d);
    return d;
}

/* ------------------------------------------------------------ contexts */

static mfp_status context_create_with(fixture *f, mfp_context_def def) {
    return mfp_context_create(&def, (mfp_context **)&f->created);
}
/* A sound definition, allocating through the fixture's allocator (a failure must leave nothing there). */
static mfp_context_def context_def(fixture *f) {
    mfp_context_def d;
    mfp_context_def_default(&d);
    d.raycast = mfp_ground_raycast;
    d.allocator = &f->allocator;
    return d;
}
/* (A NULL raycast is no error since 1.1: such a context steps in two phases only.) */
CELL(context_create_null) {
    mfp_context_def no_callback = context_def(f), sound = context_def(f);
    no_callback.raycast = NULL;
    mfp_allocator no_alloc = f->allocator, no_free = f->allocator, neither = f->allocator;
    no_alloc.alloc = NULL, no_free.free = NULL, neither.alloc = NULL, neither.free = NULL;
    mfp_context_def with[3] = {sound, sound, sound};
    with[0].allocator = &no_alloc, with[1].allocator = &no_free, with[2].allocator = &neither;
    SUB(0, mfp_context_create(NULL, (mfp_context **)&f->created))
    SUB(1, mfp_context_create(&no_callback, NULL))
    SUB(2, mfp_context_create(&sound, NULL))
    if (k >= 3 && k < 6) return context_create_with(f, with[k - 3]); /* an allocator without alloc, free, or both */
    return CELL_DONE;
}
static const uint32_t kContextSizes[] = {BAD_SIZES(SIZE_ONLY, MFP_SIZE_2_0_CONTEXT_DEF, sizeof(mfp_context_def))};
CELL(context_create_size) {
    if (k >= COUNT(kContextSizes)) return CELL_DONE;
    mfp_context_def d = context_def(f);
    d.struct_size = kContextSizes[k];
    f->what = kBadSizeNames[k];
    return context_create_with(f, d);
}
CELL(context_reserve_null) { SUB(0, mfp_context_reserve(NULL, 4)) return CELL_DONE; }
CELL(context_reserve_range) { SUB(0, mfp_context_reserve(f->ctx, -1)) return CELL_DONE; }

/* ---------------------------------------------------------- characters */

/* A character definition of the fixture's three limbs (room for five) and a pelvis. */
typedef struct creation {
    mfp_limb_def limbs[5];
    mfp_pelvis_def pelvis;
    mfp_character_def def;
} creation;
static void creation_init(creation *c) {
    for (int i = 0; i < 5; ++i) fixture_limb_def(&c->limbs[i], i < FIXTURE_LIMBS ? kFixtureLimbs[i] : i % 4);
    mfp_pelvis_def_default(&c->pelvis);
    mfp_character_def_default(&c->def);
    c->def.limbs = c->limbs, c->def.limb_count = FIXTURE_LIMBS, c->def.pelvis = &c->pelvis;
}
typedef void (*creation_edit)(creation *c);

/* Sub-case k of a creation cell: the character definition's own defects (edits), then each limb
   defect in each of the three limbs, then each pelvis defect. *out must stay the sentinel. */
static mfp_status create_case(fixture *f, int k, const creation_edit *edits, int n_edits, const defect *limb,
                              int n_limb, const defect *pelvis, int n_pelvis) {
    creation c;
    creation_init(&c);
    if (k < n_edits) edits[k](&c);
    else if ((k -= n_edits) < FIXTURE_LIMBS * n_limb) apply_defect(f, &limb[k / FIXTURE_LIMBS], &c.limbs[k % FIXTURE_LIMBS]);
    else if ((k -= FIXTURE_LIMBS * n_limb) < n_pelvis) apply_defect(f, &pelvis[k], &c.pelvis);
    else return CELL_DONE;
    return mfp_character_create(f->ctx, &c.def, (mfp_character **)&f->created);
}
static void no_limbs(creation *c) { c->def.limbs = NULL; }
static void ids_0_0(creation *c) { c->limbs[1] = limb_def(0), c->def.limb_count = 2; }
static void ids_0_1_3_1(creation *c) { c->limbs[3] = limb_def(1), c->def.limb_count = 4; }
static void ids_3_3_3(creation *c) { c->limbs[0] = c->limbs[1] = c->limbs[2] = limb_def(3); }
static void ids_1_1_3(creation *c) { c->limbs[0].limb = c->limbs[1].limb; }
static void count_0(creation *c) { c->def.limb_count = 0; }
static void count_5(creation *c) { c->def.limb_count = 5; }
static void count_minus_1(creation *c) { c->def.limb_count = -1; }
static void count_int32_max(creation *c) { c->def.limb_count = INT32_MAX; }
static const creation_edit kCreationNull[] = {no_limbs};
static const uint32_t kCharacterSizes[] = {BAD_SIZES(SIZE_ONLY, MFP_SIZE_2_0_CHARACTER_DEF, sizeof(mfp_character_def))};
static const creation_edit kCreationInvalid[] = {ids_0_0, ids_0_1_3_1, ids_3_3_3, ids_1_1_3};
static const creation_edit kCreationRange[] = {count_0, count_5, count_minus_1, count_int32_max};

CELL(character_create_null) {
    mfp_character_def empty;
    mfp_character_def_default(&empty);
    creation c;
    creation_init(&c);
    SUB(0, mfp_character_create(NULL, &empty, (mfp_character **)&f->created))
    SUB(1, mfp_character_create(f->ctx, NULL, (mfp_character **)&f->created))
    SUB(2, mfp_character_create(NULL, &c.def, (mfp_character **)&f->created))
    SUB(3, mfp_character_create(f->ctx, &c.def, NULL))
    return create_case(f, k - 4, LIST(kCreationNull), NULL, 0, NULL, 0);
}
/* The character definition's own struct_size, then each limb's (in one limb of three: an array
   of mixed sizes too) and the pelvis's. */
CELL(character_create_size) {
    if (k >= COUNT(kCharacterSizes)) return create_case(f, k - COUNT(kCharacterSizes), NULL, 0, LIST(kLimbSize), LIST(kPelvisSize));
    creation c;
    creation_init(&c);
    c.def.struct_size = kCharacterSizes[k];
    f->what = kBadSizeNames[k];
    return mfp_character_create(f->ctx, &c.def, (mfp_character **)&f->created);
}
CELL(character_create_invalid) {
    return create_case(f, k, LIST(kCreationInvalid), LIST(kLimbInvalid), LIST(kPelvisInvalid));
}
CELL(character_create_length) { return create_case(f, k, NULL, 0, LIST(kLimbLength), LIST(kPelvisLength)); }
CELL(character_create_vector) { return create_case(f, k, NULL, 0, LIST(kLimbVector), NULL, 0); }
CELL(character_create_range) {
    return create_case(f, k, LIST(kCreationRange), LIST(kLimbRange), LIST(kPelvisRange));
}

#include "contract_cells_runtime.h"

#endif

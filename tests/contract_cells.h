/* The cells of the bad-input contract: for each public function and each
   kind of bad input, sub-cases k = 0, 1, ... that make that call (CELL_DONE
   past the last). tests/test_contract.c runs every one on a fresh fixture. */
#ifndef MFP_CONTRACT_CELLS_H
#define MFP_CONTRACT_CELLS_H

#include <string.h>

#include "contract_fixture.h"

#define CELL_DONE 1 /* no such sub-case */
#define CELL_DIFFERS -100 /* a hostile-hit step did not act as if every ray missed */

#define CELL(name) static mfp_status name(fixture *f __attribute__((unused)), int k __attribute__((unused)))
#define SUB(n, expr) \
    if (k == (n)) return (expr);

static const mfp_vec3 kZero3 = {0, 0, 0}, kUp = {0, MFP_FIXED_ONE, 0}, kFar = {20000 * MFP_FIXED_ONE, 0, 0};
static const mfp_quat kIdentity = {0, 0, 0, MFP_FIXED_ONE}, kZeroQuat = {0, 0, 0, 0};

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
static mfp_context_def context_def(void) {
    mfp_context_def d;
    mfp_context_def_default(&d);
    d.raycast = mfp_ground_raycast;
    return d;
}
CELL(context_create_null) {
    mfp_context_def no_callback = context_def();
    no_callback.raycast = NULL;
    SUB(0, mfp_context_create(NULL, (mfp_context **)&f->created))
    SUB(1, mfp_context_create(&no_callback, NULL))
    SUB(2, context_create_with(f, no_callback))
    return CELL_DONE;
}
CELL(context_create_size) {
    mfp_context_def d = context_def();
    d.struct_size = k == 0 ? 0 : d.struct_size + 4;
    SUB(0, context_create_with(f, d))
    SUB(1, context_create_with(f, d))
    return CELL_DONE;
}
CELL(context_reserve_null) { SUB(0, mfp_context_reserve(NULL, 4)) return CELL_DONE; }
CELL(context_reserve_range) { SUB(0, mfp_context_reserve(f->ctx, -1)) return CELL_DONE; }

/* ---------------------------------------------------------- characters */

/* Creates a biped whose first limb definition `edit` changed. */
static mfp_status create_with(fixture *f, void (*edit)(mfp_character_def *, mfp_limb_def *, mfp_pelvis_def *)) {
    mfp_limb_def limbs[2] = {limb_def(MFP_LIMB_LEFT_FOOT), limb_def(MFP_LIMB_RIGHT_FOOT)};
    mfp_pelvis_def pelvis = pelvis_def();
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.limbs = limbs, def.limb_count = 2, def.pelvis = &pelvis;
    edit(&def, limbs, &pelvis);
    return mfp_character_create(f->ctx, &def, (mfp_character **)&f->created);
}
static void no_limbs(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)l, (void)p, d->limbs = NULL; }
static void def_size(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)l, (void)p, d->struct_size--; }
static void limb_size(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)p, l[0].struct_size++; }
static void pelvis_size(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)l, p->struct_size = 0; }
static void bad_id(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)p, l[0].limb = 4; }
static void twin_id(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)p, l[0].limb = l[1].limb; }
static void bad_flag(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)p, l[0].plant_foot = 2; }
static void no_foot(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)p, l[0].foot_length = 0; }
static void no_leg(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)l, p->max_leg_length = 0; }
static void back_time(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)p, l[1].transition_time = -1; }
static void zero_up(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)p, l[0].up = kZero3; }
static void zero_forward(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)p, l[1].forward = kZero3; }
static void five_limbs(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)l, (void)p, d->limb_count = 5; }
static void steep(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)p, l[0].foot_rotation_limit = 90 * MFP_FIXED_ONE; }
static void long_offset(mfp_character_def *d, mfp_limb_def *l, mfp_pelvis_def *p) { (void)d, (void)p, l[0].foot_offset_distance = 65 * MFP_FIXED_ONE; }
CELL(character_create_null) {
    mfp_character_def def;
    mfp_character_def_default(&def);
    SUB(0, mfp_character_create(NULL, &def, (mfp_character **)&f->created))
    SUB(1, mfp_character_create(f->ctx, NULL, (mfp_character **)&f->created))
    SUB(2, create_with(f, no_limbs))
    return CELL_DONE;
}
CELL(character_create_size) {
    SUB(0, create_with(f, def_size)) SUB(1, create_with(f, limb_size)) SUB(2, create_with(f, pelvis_size))
    return CELL_DONE;
}
CELL(character_create_invalid) {
    SUB(0, create_with(f, bad_id)) SUB(1, create_with(f, twin_id)) SUB(2, create_with(f, bad_flag))
    return CELL_DONE;
}
CELL(character_create_length) {
    SUB(0, create_with(f, no_foot)) SUB(1, create_with(f, no_leg)) SUB(2, create_with(f, back_time))
    return CELL_DONE;
}
CELL(character_create_vector) { SUB(0, create_with(f, zero_up)) SUB(1, create_with(f, zero_forward)) return CELL_DONE; }
CELL(character_create_range) {
    SUB(0, create_with(f, five_limbs)) SUB(1, create_with(f, steep)) SUB(2, create_with(f, long_offset))
    return CELL_DONE;
}

/* --------------------------------------------------- run-time functions */

CELL(set_active_null) { SUB(0, mfp_set_limb_active(NULL, 0, 0)) return CELL_DONE; }
CELL(set_active_invalid) {
    SUB(0, mfp_set_limb_active(f->ch, 4, 0)) SUB(1, mfp_set_limb_active(f->ch, -1, 0))
    SUB(2, mfp_set_limb_active(f->ch, 0, 2))
    return CELL_DONE;
}
CELL(set_active_absent) { SUB(0, mfp_set_limb_active(f->ch, MFP_LIMB_LEFT_HAND, 0)) return CELL_DONE; }
CELL(is_active_null) {
    int32_t a;
    SUB(0, mfp_is_limb_active(NULL, 0, &a)) SUB(1, mfp_is_limb_active(f->ch, 0, NULL))
    return CELL_DONE;
}
CELL(is_active_invalid) { int32_t a; SUB(0, mfp_is_limb_active(f->ch, 7, &a)) return CELL_DONE; }
CELL(is_active_absent) { int32_t a; SUB(0, mfp_is_limb_active(f->ch, MFP_LIMB_RIGHT_HAND, &a)) return CELL_DONE; }
CELL(set_mask_null) { SUB(0, mfp_set_layer_mask(NULL, 1)) return CELL_DONE; }
CELL(get_mask_null) {
    uint32_t m;
    SUB(0, mfp_get_layer_mask(NULL, &m)) SUB(1, mfp_get_layer_mask(f->ch, NULL))
    return CELL_DONE;
}
/* enable (k even) and disable (k odd) share their rules. */
static mfp_status plant_ramp(int k, mfp_character *ch, int32_t limb, mfp_fixed speed) {
    return k % 2 ? mfp_disable_plant(ch, limb, speed) : mfp_enable_plant(ch, limb, speed);
}
CELL(ramp_null) { if (k < 2) return plant_ramp(k, NULL, 0, MFP_FIXED_ONE); return CELL_DONE; }
CELL(ramp_invalid) { if (k < 2) return plant_ramp(k, f->ch, 5, MFP_FIXED_ONE); return CELL_DONE; }
CELL(ramp_absent) { if (k < 2) return plant_ramp(k, f->ch, MFP_LIMB_LEFT_HAND, MFP_FIXED_ONE); return CELL_DONE; }
CELL(ramp_range) { if (k < 2) return plant_ramp(k, f->ch, 0, -1); return CELL_DONE; }
CELL(set_weight_null) { SUB(0, mfp_set_plant_blend_weight(NULL, 0, 0)) return CELL_DONE; }
CELL(set_weight_invalid) { SUB(0, mfp_set_plant_blend_weight(f->ch, 9, 0)) return CELL_DONE; }
CELL(set_weight_absent) { SUB(0, mfp_set_plant_blend_weight(f->ch, MFP_LIMB_LEFT_HAND, 0)) return CELL_DONE; }
CELL(set_weight_range) {
    SUB(0, mfp_set_plant_blend_weight(f->ch, 0, MFP_FIXED_ONE + 1)) SUB(1, mfp_set_plant_blend_weight(f->ch, 0, -1))
    return CELL_DONE;
}
CELL(get_weight_null) {
    mfp_fixed w;
    SUB(0, mfp_get_plant_blend_weight(NULL, 0, &w)) SUB(1, mfp_get_plant_blend_weight(f->ch, 0, NULL))
    return CELL_DONE;
}
CELL(get_weight_invalid) { mfp_fixed w; SUB(0, mfp_get_plant_blend_weight(f->ch, -2, &w)) return CELL_DONE; }
CELL(get_weight_absent) { mfp_fixed w; SUB(0, mfp_get_plant_blend_weight(f->ch, MFP_LIMB_LEFT_HAND, &w)) return CELL_DONE; }

/* set_limb_def with the left foot's definition changed by sub-case. */
static mfp_status set_limb(fixture *f, mfp_limb_def d) { return mfp_set_limb_def(f->ch, &d); }
CELL(set_limb_null) {
    mfp_limb_def d = limb_def(0);
    SUB(0, mfp_set_limb_def(NULL, &d)) SUB(1, mfp_set_limb_def(f->ch, NULL))
    return CELL_DONE;
}
CELL(set_limb_size) { mfp_limb_def d = limb_def(0); d.struct_size += 8; SUB(0, set_limb(f, d)) return CELL_DONE; }
CELL(set_limb_invalid) {
    mfp_limb_def d = limb_def(k == 0 ? 4 : 0);
    if (k == 1) d.solve_leg = -1;
    if (k == 2) d.debug_rays = 3;
    if (k > 2) return CELL_DONE;
    return set_limb(f, d);
}
CELL(set_limb_absent) { SUB(0, set_limb(f, limb_def(MFP_LIMB_RIGHT_HAND))) return CELL_DONE; }
CELL(set_limb_length) {
    mfp_limb_def d = limb_def(0);
    if (k == 0) d.foot_length = 0;
    if (k == 1) d.foot_half_width = -MFP_FIXED_ONE;
    if (k == 2) d.transition_time = -1;
    if (k > 2) return CELL_DONE;
    return set_limb(f, d);
}
CELL(set_limb_vector) {
    mfp_limb_def d = limb_def(0);
    if (k == 0) d.up = kZero3;
    if (k == 1) d.forward = kZero3;
    if (k > 1) return CELL_DONE;
    return set_limb(f, d);
}
CELL(set_limb_range) {
    mfp_limb_def d = limb_def(0);
    if (k == 0) d.disable_plant_angle = 181 * MFP_FIXED_ONE;
    if (k == 1) d.leg_soften = 2 * MFP_FIXED_ONE;
    if (k == 2) d.extra_ray_distance_max = -1;  /* below the minimum */
    if (k == 3) d.ik_hint_offset.z = 65 * MFP_FIXED_ONE;
    if (k > 3) return CELL_DONE;
    return set_limb(f, d);
}
CELL(get_limb_null) {
    mfp_limb_def d = limb_def(0);
    SUB(0, mfp_get_limb_def(NULL, 0, &d)) SUB(1, mfp_get_limb_def(f->ch, 0, NULL))
    return CELL_DONE;
}
CELL(get_limb_size) { mfp_limb_def d = limb_def(0); d.struct_size = 4; SUB(0, mfp_get_limb_def(f->ch, 0, &d)) return CELL_DONE; }
CELL(get_limb_invalid) { mfp_limb_def d = limb_def(0); SUB(0, mfp_get_limb_def(f->ch, 4, &d)) return CELL_DONE; }
CELL(get_limb_absent) { mfp_limb_def d = limb_def(0); SUB(0, mfp_get_limb_def(f->ch, MFP_LIMB_LEFT_HAND, &d)) return CELL_DONE; }

static mfp_status set_pelvis(fixture *f, mfp_pelvis_def d) { return mfp_set_pelvis_def(f->ch, &d); }
CELL(set_pelvis_null) {
    mfp_pelvis_def d = pelvis_def();
    SUB(0, mfp_set_pelvis_def(NULL, &d)) SUB(1, mfp_set_pelvis_def(f->ch, NULL))
    return CELL_DONE;
}
CELL(set_pelvis_size) { mfp_pelvis_def d = pelvis_def(); d.struct_size--; SUB(0, set_pelvis(f, d)) return CELL_DONE; }
CELL(set_pelvis_invalid) { mfp_pelvis_def d = pelvis_def(); d.damp = 2; SUB(0, set_pelvis(f, d)) return CELL_DONE; }
CELL(set_pelvis_length) {
    mfp_pelvis_def d = pelvis_def();
    if (k == 0) d.max_leg_length = 0;
    if (k == 1) d.min_leg_length = -1;
    if (k == 2) d.adjust_speed = -MFP_FIXED_ONE;
    if (k > 2) return CELL_DONE;
    return set_pelvis(f, d);
}
CELL(set_pelvis_range) {
    mfp_pelvis_def d = pelvis_def();
    if (k == 0) d.min_leg_length = d.max_leg_length + 1;
    if (k == 1) d.max_leg_length = 65 * MFP_FIXED_ONE;
    if (k > 1) return CELL_DONE;
    return set_pelvis(f, d);
}
CELL(get_pelvis_null) {
    mfp_pelvis_def d = pelvis_def();
    SUB(0, mfp_get_pelvis_def(NULL, &d)) SUB(1, mfp_get_pelvis_def(f->ch, NULL))
    return CELL_DONE;
}
CELL(get_pelvis_size) { mfp_pelvis_def d = pelvis_def(); d.struct_size = 1; SUB(0, mfp_get_pelvis_def(f->ch, &d)) return CELL_DONE; }

#include "contract_cells_step.h"

#endif

/* Contract cells, continued: the run-time functions and the definitions'
   setters and getters. Included by contract_cells.h. The fixture's biped has
   the left foot (active), the right foot (switched off) and the right hand;
   the left hand is absent, and the right hand too in the other character. */
#ifndef MFP_CONTRACT_CELLS_RUNTIME_H
#define MFP_CONTRACT_CELLS_RUNTIME_H

#define LF MFP_LIMB_LEFT_FOOT
#define RF MFP_LIMB_RIGHT_FOOT
#define RH MFP_LIMB_RIGHT_HAND

/* A getter's out-parameter, 0xA5 bytes but for its first word (a struct_size): a failed call
   must leave it as it was. */
typedef union out_param {
    int32_t i;
    uint32_t u;
    mfp_fixed x;
    mfp_limb_def limb;
    mfp_pelvis_def pelvis;
} out_param;
static out_param blank_param(uint32_t first_word) {
    out_param p;
    memset(&p, 0xA5, sizeof p);
    p.u = first_word;
    return p;
}
static mfp_status kept(fixture *f, mfp_status s, const out_param *p, uint32_t first_word) {
    const out_param blank = blank_param(first_word);
    if (s != MFP_OK && memcmp(p, &blank, sizeof blank)) f->argument_written = 1;
    return s;
}
static mfp_status is_active(fixture *f, const mfp_character *ch, int32_t limb) {
    out_param p = blank_param(A5);
    return kept(f, mfp_is_limb_active(ch, limb, &p.i), &p, A5);
}
static mfp_status get_mask(fixture *f, const mfp_character *ch) {
    out_param p = blank_param(A5);
    return kept(f, mfp_get_layer_mask(ch, &p.u), &p, A5);
}
static mfp_status get_weight(fixture *f, const mfp_character *ch, int32_t limb) {
    out_param p = blank_param(A5);
    return kept(f, mfp_get_plant_blend_weight(ch, limb, &p.x), &p, A5);
}
static mfp_status get_limb(fixture *f, const mfp_character *ch, int32_t limb, uint32_t struct_size) {
    out_param p = blank_param(struct_size);
    return kept(f, mfp_get_limb_def(ch, limb, &p.limb), &p, struct_size);
}
static mfp_status get_pelvis(fixture *f, const mfp_character *ch, uint32_t struct_size) {
    out_param p = blank_param(struct_size);
    return kept(f, mfp_get_pelvis_def(ch, &p.pelvis), &p, struct_size);
}

CELL(set_active_null) { SUB(0, mfp_set_limb_active(NULL, 0, 0)) SUB(1, mfp_set_limb_active(NULL, LF, 1)) return CELL_DONE; }
CELL(set_active_invalid) {
    SUB(0, mfp_set_limb_active(f->ch, 4, 0)) SUB(1, mfp_set_limb_active(f->ch, -1, 0))
    SUB(2, mfp_set_limb_active(f->ch, INT32_MIN, 0)) SUB(3, mfp_set_limb_active(f->ch, 0, 2))
    SUB(4, mfp_set_limb_active(f->ch, LF, -1)) SUB(5, mfp_set_limb_active(f->ch, RF, 2))
    SUB(6, mfp_set_limb_active(f->ch, RF, -1)) SUB(7, mfp_set_limb_active(f->ch, -1, 1))
    SUB(8, mfp_set_limb_active(f->ch, 4, 1))
    return CELL_DONE;
}
CELL(set_active_absent) {
    SUB(0, mfp_set_limb_active(f->ch, FIXTURE_ABSENT_LIMB, 0)) SUB(1, mfp_set_limb_active(f->ch, FIXTURE_ABSENT_LIMB, 1))
    return CELL_DONE;
}
CELL(is_active_null) {
    SUB(0, is_active(f, NULL, 0)) SUB(1, mfp_is_limb_active(f->ch, 0, NULL))
    return CELL_DONE;
}
CELL(is_active_invalid) {
    SUB(0, is_active(f, f->ch, 7)) SUB(1, is_active(f, f->ch, -1)) SUB(2, is_active(f, f->ch, 4))
    return CELL_DONE;
}
CELL(is_active_absent) {
    SUB(0, is_active(f, f->other, RH)) SUB(1, is_active(f, f->ch, FIXTURE_ABSENT_LIMB))
    return CELL_DONE;
}
CELL(set_mask_null) { SUB(0, mfp_set_layer_mask(NULL, 1)) SUB(1, mfp_set_layer_mask(NULL, 0x1234)) return CELL_DONE; }
CELL(get_mask_null) {
    SUB(0, get_mask(f, NULL)) SUB(1, mfp_get_layer_mask(f->ch, NULL))
    return CELL_DONE;
}
/* enable (k even) and disable (k odd) share their rules. */
static mfp_status plant_ramp(int k, mfp_character *ch, int32_t limb, mfp_fixed speed) {
    return k % 2 ? mfp_disable_plant(ch, limb, speed) : mfp_enable_plant(ch, limb, speed);
}
CELL(ramp_null) { if (k < 2) return plant_ramp(k, NULL, 0, MFP_FIXED_ONE); return CELL_DONE; }
CELL(ramp_invalid) {
    const int32_t limbs[3] = {5, -1, 4};
    if (k < 6) return plant_ramp(k, f->ch, limbs[k / 2], MFP_FIXED_ONE);
    return CELL_DONE;
}
CELL(ramp_absent) { if (k < 2) return plant_ramp(k, f->ch, FIXTURE_ABSENT_LIMB, MFP_FIXED_ONE); return CELL_DONE; }
/* Negative speeds on each kind of limb: active, switched off, a hand. */
CELL(ramp_range) {
    const int32_t limbs[4] = {LF, LF, RF, RH};
    const mfp_fixed speeds[4] = {-1, INT32_MIN, -MFP_FIXED_ONE, INT32_MIN};
    if (k < 8) return plant_ramp(k, f->ch, limbs[k / 2], speeds[k / 2]);
    return CELL_DONE;
}
CELL(set_weight_null) { SUB(0, mfp_set_plant_blend_weight(NULL, 0, 0)) SUB(1, mfp_set_plant_blend_weight(NULL, LF, MFP_FIXED_ONE)) return CELL_DONE; }
CELL(set_weight_invalid) {
    SUB(0, mfp_set_plant_blend_weight(f->ch, 9, 0)) SUB(1, mfp_set_plant_blend_weight(f->ch, -1, MFP_FIXED_ONE))
    SUB(2, mfp_set_plant_blend_weight(f->ch, 4, MFP_FIXED_ONE))
    return CELL_DONE;
}
CELL(set_weight_absent) {
    SUB(0, mfp_set_plant_blend_weight(f->ch, FIXTURE_ABSENT_LIMB, 0)) SUB(1, mfp_set_plant_blend_weight(f->ch, FIXTURE_ABSENT_LIMB, MFP_FIXED_ONE))
    return CELL_DONE;
}
CELL(set_weight_range) {
    SUB(0, mfp_set_plant_blend_weight(f->ch, 0, MFP_FIXED_ONE + 1)) SUB(1, mfp_set_plant_blend_weight(f->ch, 0, -1))
    SUB(2, mfp_set_plant_blend_weight(f->ch, RH, INT32_MAX)) SUB(3, mfp_set_plant_blend_weight(f->ch, RF, INT32_MIN))
    return CELL_DONE;
}
CELL(get_weight_null) {
    SUB(0, get_weight(f, NULL, 0)) SUB(1, mfp_get_plant_blend_weight(f->ch, 0, NULL))
    return CELL_DONE;
}
CELL(get_weight_invalid) {
    SUB(0, get_weight(f, f->ch, -2)) SUB(1, get_weight(f, f->ch, -1)) SUB(2, get_weight(f, f->ch, 4))
    return CELL_DONE;
}
CELL(get_weight_absent) { SUB(0, get_weight(f, f->ch, FIXTURE_ABSENT_LIMB)) return CELL_DONE; }

/* ------------------------------------------------------ the definitions */

/* The limb's definition in the fixture with other sound values, so that a partial write shows. */
static mfp_limb_def retuned_limb_def(int32_t limb) {
    mfp_limb_def d;
    fixture_limb_def(&d, limb);
    d.foot_length = 3 * ONE / 10, d.foot_half_width = 7 * ONE / 100, d.foot_height = 12 * ONE / 100;
    d.transition_time = 35 * ONE / 100, d.disable_plant_distance = 4 * ONE / 10;
    d.extra_ray_distance = ONE / 20, d.ik_hint_offset.z = ONE / 5;
    d.foot_radius = ONE / 50, d.height_smoothing_time = ONE / 10, d.rotation_smoothing_time = ONE / 20;
    d.sole_on_slope = 1, d.disable_plant_speed = 2 * ONE, d.transition_curve = 1;
    return d;
}
static mfp_status set_limb(fixture *f, mfp_limb_def d) {
    const mfp_limb_def copy = d;
    const mfp_status s = mfp_set_limb_def(f->ch, &d);
    if (memcmp(&copy, &d, sizeof d)) f->argument_written = 1; /* the const definition was modified */
    return s;
}
/* Sub-case k: defect k / 2 in the retuned definition of the active left foot (k even) or of
   the switched-off right foot. */
static mfp_status set_limb_case(fixture *f, int k, const defect *list, int n) {
    if (k >= 2 * n) return CELL_DONE;
    mfp_limb_def d = retuned_limb_def(k % 2 ? RF : LF);
    apply_defect(f, &list[k / 2], &d);
    return set_limb(f, d);
}
CELL(set_limb_null) {
    mfp_limb_def d = retuned_limb_def(LF);
    SUB(0, mfp_set_limb_def(NULL, &d)) SUB(1, mfp_set_limb_def(f->ch, NULL))
    return CELL_DONE;
}
CELL(set_limb_size) { return set_limb_case(f, k, LIST(kLimbSize)); }
CELL(set_limb_invalid) { return set_limb_case(f, k, LIST(kLimbInvalid)); }
CELL(set_limb_absent) {
    const mfp_limb_def hand = limb_def(RH);
    SUB(0, set_limb(f, retuned_limb_def(FIXTURE_ABSENT_LIMB))) SUB(1, set_limb(f, limb_def(FIXTURE_ABSENT_LIMB)))
    SUB(2, mfp_set_limb_def(f->other, &hand))
    return CELL_DONE;
}
CELL(set_limb_length) { return set_limb_case(f, k, LIST(kLimbLength)); }
CELL(set_limb_vector) { return set_limb_case(f, k, LIST(kLimbVector)); }
CELL(set_limb_range) { return set_limb_case(f, k, LIST(kLimbRange)); }
CELL(get_limb_null) {
    mfp_limb_def d = limb_def(0);
    SUB(0, get_limb(f, NULL, 0, sizeof d)) SUB(1, mfp_get_limb_def(f->ch, 0, NULL))
    return CELL_DONE;
}
/* The sizes that mfp_set_limb_def refuses (kLimbSize), an output's now. */
CELL(get_limb_size) {
    if (k >= COUNT(kLimbSize)) return CELL_DONE;
    f->what = kLimbSize[k].what;
    return get_limb(f, f->ch, LF, (uint32_t)kLimbSize[k].w[0].value);
}
CELL(get_limb_invalid) {
    SUB(0, get_limb(f, f->ch, 4, sizeof(mfp_limb_def))) SUB(1, get_limb(f, f->ch, -1, sizeof(mfp_limb_def)))
    return CELL_DONE;
}
CELL(get_limb_absent) { SUB(0, get_limb(f, f->ch, FIXTURE_ABSENT_LIMB, sizeof(mfp_limb_def))) return CELL_DONE; }

/* A pelvis definition unlike the character's, so that a partial write shows. */
static mfp_pelvis_def retuned_pelvis_def(void) {
    mfp_pelvis_def d = pelvis_def();
    d.adjust_speed = 2 * ONE, d.min_leg_length = 3 * ONE / 10;
    return d;
}
static mfp_status set_pelvis(fixture *f, mfp_pelvis_def d) {
    const mfp_pelvis_def copy = d;
    const mfp_status s = mfp_set_pelvis_def(f->ch, &d);
    if (memcmp(&copy, &d, sizeof d)) f->argument_written = 1;
    return s;
}
static mfp_status set_pelvis_case(fixture *f, int k, const defect *list, int n) {
    if (k >= n) return CELL_DONE;
    mfp_pelvis_def d = retuned_pelvis_def();
    apply_defect(f, &list[k], &d);
    return set_pelvis(f, d);
}
CELL(set_pelvis_null) {
    mfp_pelvis_def d = retuned_pelvis_def();
    SUB(0, mfp_set_pelvis_def(NULL, &d)) SUB(1, mfp_set_pelvis_def(f->ch, NULL))
    return CELL_DONE;
}
CELL(set_pelvis_size) { return set_pelvis_case(f, k, LIST(kPelvisSize)); }
CELL(set_pelvis_invalid) { return set_pelvis_case(f, k, LIST(kPelvisInvalid)); }
CELL(set_pelvis_length) { return set_pelvis_case(f, k, LIST(kPelvisLength)); }
CELL(set_pelvis_range) { return set_pelvis_case(f, k, LIST(kPelvisRange)); }
CELL(get_pelvis_null) {
    SUB(0, get_pelvis(f, NULL, sizeof(mfp_pelvis_def))) SUB(1, mfp_get_pelvis_def(f->ch, NULL))
    return CELL_DONE;
}
CELL(get_pelvis_size) {
    if (k >= COUNT(kPelvisSize)) return CELL_DONE;
    f->what = kPelvisSize[k].what;
    return get_pelvis(f, f->ch, (uint32_t)kPelvisSize[k].w[0].value);
}

#include "contract_cells_step.h"

#endif

/* Bad definitions, by the column of the contract table they belong to: each is
   a sound definition with one defect, a few fields overwritten. The creation
   cells put every limb defect in each limb of a three-limb character, and the
   set_limb_def cells in an active and a switched-off limb; the pelvis defects
   serve creation and set_pelvis_def alike. Expected statuses come from
   mfp.h's field comments. Included by contract_cells.h. */
#ifndef MFP_CONTRACT_CELLS_DEFS_H
#define MFP_CONTRACT_CELLS_DEFS_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "contract_fixture.h"

typedef struct field_write {
    size_t offset;
    int32_t value;
} field_write;

typedef struct defect {
    const char *what;
    int writes;
    field_write w[3];
} defect;

#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))
#define ONE MFP_FIXED_ONE
#define MAX_LENGTH ((mfp_fixed)MFP_MAX_LENGTH * ONE)

#define LF_(field, v) {offsetof(mfp_limb_def, field), (int32_t)(v)}
#define LIMB1(what, field, v) {what, 1, {LF_(field, v)}}
#define LIMB_ZERO(what, field) {what, 3, {LF_(field.x, 0), LF_(field.y, 0), LF_(field.z, 0)}}
#define PF_(field, v) {offsetof(mfp_pelvis_def, field), (int32_t)(v)}
#define PELVIS1(what, field, v) {what, 1, {PF_(field, v)}}

/* The struct_sizes mfp.h ("Conventions") refuses, for a struct whose 2.0 size is s2 and whose
   size in this library is s (equal until a later header appends fields), each written by
   F(what, size): 0, below the 2.0 size, not a multiple of 4 (s2 + 2: between the two once they
   differ, past s until then), past the library's size, and 0xFFFFFFFF. Every multiple of 4 from
   s2 to s is accepted (test_contract.c holds the edges; tests/growth/ every size in between, with
   a library whose structs are longer). */
#define BAD_SIZES(F, s2, s)                                                                             \
    F("struct_size 0", 0), F("struct_size 2.0 - 4", (s2) - 4), F("struct_size 2.0 - 1", (s2) - 1),      \
        F("struct_size 2.0 + 2 (not a multiple of 4)", (s2) + 2), F("struct_size sizeof + 1", (s) + 1), \
        F("struct_size sizeof + 4", (s) + 4), F("struct_size sizeof + 8", (s) + 8),                     \
        F("struct_size 0xFFFFFFFF", 0xFFFFFFFFu)
#define SIZE_ONLY(what, size) ((uint32_t)(size))
#define SIZE_NAME(what, size) what
static const char *const kBadSizeNames[] = {BAD_SIZES(SIZE_NAME, 0, 0)};
#define LIMB_SIZE(what, size) LIMB1(what, struct_size, size)
#define PELVIS_SIZE(what, size) PELVIS1("pelvis " what, struct_size, size)

static const defect kLimbSize[] = {BAD_SIZES(LIMB_SIZE, MFP_SIZE_2_0_LIMB_DEF, sizeof(mfp_limb_def))};

static const defect kLimbInvalid[] = {
    LIMB1("limb -1", limb, -1),
    LIMB1("limb 4", limb, 4),
    LIMB1("limb INT32_MIN", limb, INT32_MIN),
    LIMB1("plant_foot 2", plant_foot, 2),
    LIMB1("plant_foot -1", plant_foot, -1),
    LIMB1("auto_extra_ray_distance 2", auto_extra_ray_distance, 2),
    LIMB1("auto_extra_ray_distance -1", auto_extra_ray_distance, -1),
    LIMB1("debug_rays 2", debug_rays, 2),
    LIMB1("debug_rays 3", debug_rays, 3),
    LIMB1("debug_rays INT32_MIN", debug_rays, INT32_MIN),
    LIMB1("solve_leg 2", solve_leg, 2),
    LIMB1("solve_leg -1", solve_leg, -1),
    LIMB1("sole_on_slope 2", sole_on_slope, 2),
    LIMB1("sole_on_slope -1", sole_on_slope, -1),
    LIMB1("transition_curve 2", transition_curve, 2),
    LIMB1("transition_curve -1", transition_curve, -1),
    LIMB1("transition_curve INT32_MAX", transition_curve, INT32_MAX),
};
static const defect kLimbVector[] = {
    LIMB_ZERO("forward zero", forward),
    LIMB_ZERO("up zero", up),
};
/* A zero or negative length or time. */
static const defect kLimbLength[] = {
    LIMB1("foot_length 0", foot_length, 0),
    LIMB1("foot_length -1 m", foot_length, -ONE),
    LIMB1("foot_half_width 0", foot_half_width, 0),
    LIMB1("foot_half_width -1 raw", foot_half_width, -1),
    LIMB1("foot_half_width -1 m", foot_half_width, -ONE),
    LIMB1("transition_time -1 raw", transition_time, -1),
    LIMB1("disable_plant_distance -1 raw", disable_plant_distance, -1),
    LIMB1("foot_offset_distance -1 raw", foot_offset_distance, -1),
    LIMB1("foot_height -1 raw", foot_height, -1),
    LIMB1("extra_ray_distance -1 raw", extra_ray_distance, -1),
    LIMB1("foot_ground_threshold -1 raw", foot_ground_threshold, -1),
    LIMB1("extra_ray_distance_min -1 raw", extra_ray_distance_min, -1),
    LIMB1("extra_ray_distance_max -1 raw (below the minimum)", extra_ray_distance_max, -1),
    LIMB1("foot_radius -1 raw", foot_radius, -1),
    LIMB1("height_smoothing_time -1 raw", height_smoothing_time, -1),
    LIMB1("rotation_smoothing_time -1 m", rotation_smoothing_time, -ONE),
    LIMB1("disable_plant_speed -1 raw", disable_plant_speed, -1),
};
/* Past a limit by the least step, and further. */
static const defect kLimbRange[] = {
    LIMB1("disable_plant_distance max + 1 raw", disable_plant_distance, MAX_LENGTH + 1),
    LIMB1("disable_plant_angle -1 raw", disable_plant_angle, -1),
    LIMB1("disable_plant_angle 180 + 1 raw", disable_plant_angle, 180 * ONE + 1),
    LIMB1("disable_plant_angle 181", disable_plant_angle, 181 * ONE),
    LIMB1("ik_hint_offset.x max + 1 raw", ik_hint_offset.x, MAX_LENGTH + 1),
    LIMB1("ik_hint_offset.y -max - 1 raw", ik_hint_offset.y, -MAX_LENGTH - 1),
    LIMB1("ik_hint_offset.z 65 m", ik_hint_offset.z, 65 * ONE),
    LIMB1("ik_hint_offset.z INT32_MIN", ik_hint_offset.z, INT32_MIN),
    LIMB1("foot_offset_distance max + 1 raw", foot_offset_distance, MAX_LENGTH + 1),
    LIMB1("foot_offset_distance 65 m", foot_offset_distance, 65 * ONE),
    LIMB1("foot_length max + 1 raw", foot_length, MAX_LENGTH + 1),
    LIMB1("foot_half_width max + 1 raw", foot_half_width, MAX_LENGTH + 1),
    LIMB1("foot_height max + 1 raw", foot_height, MAX_LENGTH + 1),
    LIMB1("foot_rotation_limit -1 raw", foot_rotation_limit, -1),
    LIMB1("foot_rotation_limit 89 + 1 raw", foot_rotation_limit, 89 * ONE + 1),
    LIMB1("foot_rotation_limit 90", foot_rotation_limit, 90 * ONE),
    LIMB1("transition_time max + 1 raw", transition_time, MAX_LENGTH + 1),
    LIMB1("extra_ray_distance max + 1 raw", extra_ray_distance, MAX_LENGTH + 1),
    LIMB1("foot_ground_threshold max + 1 raw", foot_ground_threshold, MAX_LENGTH + 1),
    LIMB1("extra_ray_distance_max max + 1 raw", extra_ray_distance_max, MAX_LENGTH + 1),
    {"extra_ray_distance_min 1.5 > max 1", 2, {LF_(extra_ray_distance_min, 3 * ONE / 2), LF_(extra_ray_distance_max, ONE)}},
    {"extra_ray_distance_min = max + 1 raw", 2, {LF_(extra_ray_distance_min, ONE + 1), LF_(extra_ray_distance_max, ONE)}},
    LIMB1("leg_soften -1 raw", leg_soften, -1),
    LIMB1("leg_soften 1 + 1 raw", leg_soften, ONE + 1),
    LIMB1("leg_soften 2", leg_soften, 2 * ONE),
    {"foot_radius = foot_height 0.1 + 1 raw", 2, {LF_(foot_height, 6554), LF_(foot_radius, 6554 + 1)}},
    {"foot_radius 0.2 > foot_height 0.15", 2, {LF_(foot_radius, 2 * 6554), LF_(foot_height, 9830)}},
    LIMB1("height_smoothing_time max + 1 raw", height_smoothing_time, MAX_LENGTH + 1),
    LIMB1("rotation_smoothing_time max + 1 raw", rotation_smoothing_time, MAX_LENGTH + 1),
    LIMB1("disable_plant_speed max + 1 raw", disable_plant_speed, MAX_LENGTH + 1),
};

static const defect kPelvisSize[] = {BAD_SIZES(PELVIS_SIZE, MFP_SIZE_2_0_PELVIS_DEF, sizeof(mfp_pelvis_def))};
static const defect kPelvisInvalid[] = {
    PELVIS1("pelvis adjust_vertically 2", adjust_vertically, 2),
    PELVIS1("pelvis adjust_vertically -1", adjust_vertically, -1),
    PELVIS1("pelvis damp 2", damp, 2),
    PELVIS1("pelvis damp INT32_MIN", damp, INT32_MIN),
    PELVIS1("pelvis align_body 2", align_body, 2),
    PELVIS1("pelvis align_body -1", align_body, -1),
};
static const defect kPelvisLength[] = {
    {"pelvis max_leg_length 0 (min 0)", 2, {PF_(max_leg_length, 0), PF_(min_leg_length, 0)}},
    {"pelvis max_leg_length -1 m (min 0)", 2, {PF_(max_leg_length, -ONE), PF_(min_leg_length, 0)}},
    PELVIS1("pelvis max_leg_length 0", max_leg_length, 0),
    PELVIS1("pelvis min_leg_length -1 raw", min_leg_length, -1),
    PELVIS1("pelvis adjust_speed -1 raw", adjust_speed, -1),
    PELVIS1("pelvis adjust_speed -1 m/s", adjust_speed, -ONE),
    PELVIS1("pelvis max_offset -1 raw", max_offset, -1),
    PELVIS1("pelvis damp_time -1 raw", damp_time, -1),
    PELVIS1("pelvis damp_time -0.15 s", damp_time, -9830),
};
static const defect kPelvisRange[] = {
    PELVIS1("pelvis max_leg_length max + 1 raw", max_leg_length, MAX_LENGTH + 1),
    PELVIS1("pelvis max_leg_length 65 m", max_leg_length, 65 * ONE),
    {"pelvis min_leg_length = max_leg_length + 1 raw", 2, {PF_(min_leg_length, ONE + 1), PF_(max_leg_length, ONE)}},
    PELVIS1("pelvis adjust_speed max + 1 raw", adjust_speed, MAX_LENGTH + 1),
    PELVIS1("pelvis max_offset max + 1 raw", max_offset, MAX_LENGTH + 1),
    PELVIS1("pelvis damp_time max + 1 raw", damp_time, MAX_LENGTH + 1),
    PELVIS1("pelvis align_speed -1 raw", align_speed, -1),
    PELVIS1("pelvis align_speed 3600 + 1 raw", align_speed, 3600 * ONE + 1),
    PELVIS1("pelvis align_limit -1 raw", align_limit, -1),
    PELVIS1("pelvis align_limit 90 + 1 raw", align_limit, 90 * ONE + 1),
    PELVIS1("pelvis align_limit 180", align_limit, 180 * ONE),
};

/* The edges of the ranges above, which must be accepted: the rejections are of the boundary. */
static const defect kLimbEdges[] = {
    LIMB1("disable_plant_distance max", disable_plant_distance, MAX_LENGTH),
    LIMB1("disable_plant_angle 180", disable_plant_angle, 180 * ONE),
    {"ik_hint_offset (-max, max, -max)", 3,
     {LF_(ik_hint_offset.x, -MAX_LENGTH), LF_(ik_hint_offset.y, MAX_LENGTH), LF_(ik_hint_offset.z, -MAX_LENGTH)}},
    LIMB1("foot_length 1 raw", foot_length, 1),
    LIMB1("foot_rotation_limit 89", foot_rotation_limit, 89 * ONE),
    LIMB1("foot_rotation_limit 0", foot_rotation_limit, 0),
    LIMB1("transition_time 0", transition_time, 0),
    {"extra_ray_distance_min = max", 2, {LF_(extra_ray_distance_min, ONE), LF_(extra_ray_distance_max, ONE)}},
    LIMB1("leg_soften 1", leg_soften, ONE),
    {"foot_radius = foot_height 0.1", 2, {LF_(foot_height, 6554), LF_(foot_radius, 6554)}},
    {"foot_radius 0 with foot_height 0", 2, {LF_(foot_radius, 0), LF_(foot_height, 0)}},
    LIMB1("height_smoothing_time max", height_smoothing_time, MAX_LENGTH),
    LIMB1("rotation_smoothing_time max", rotation_smoothing_time, MAX_LENGTH),
    LIMB1("disable_plant_speed max", disable_plant_speed, MAX_LENGTH),
    LIMB1("sole_on_slope 1", sole_on_slope, 1),
    LIMB1("transition_curve 1", transition_curve, 1),
    {"up (0, 0, 1 raw)", 3, {LF_(up.x, 0), LF_(up.y, 0), LF_(up.z, 1)}},
};
static const defect kPelvisEdges[] = {
    PELVIS1("pelvis max_leg_length max", max_leg_length, MAX_LENGTH),
    {"pelvis min_leg_length = max_leg_length", 2, {PF_(min_leg_length, ONE), PF_(max_leg_length, ONE)}},
    PELVIS1("pelvis min_leg_length 0", min_leg_length, 0),
    PELVIS1("pelvis adjust_speed 0", adjust_speed, 0),
    PELVIS1("pelvis adjust_speed max", adjust_speed, MAX_LENGTH),
    PELVIS1("pelvis max_offset max", max_offset, MAX_LENGTH),
    PELVIS1("pelvis damp_time 0 (no ease)", damp_time, 0),
    PELVIS1("pelvis damp_time max", damp_time, MAX_LENGTH),
    PELVIS1("pelvis align_body 1", align_body, 1),
    {"pelvis align_speed 0 and align_limit 0", 2, {PF_(align_speed, 0), PF_(align_limit, 0)}},
    {"pelvis align_speed 3600 and align_limit 90", 2, {PF_(align_speed, 3600 * ONE), PF_(align_limit, 90 * ONE)}},
};

/* Writes d into the definition at def, and names it for the failure message. */
static void apply_defect(fixture *f, const defect *d, void *def) {
    for (int i = 0; i < d->writes; ++i) memcpy((char *)def + d->w[i].offset, &d->w[i].value, sizeof(int32_t));
    f->what = d->what;
}

#endif

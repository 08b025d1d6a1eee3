/* Contract cells, continued: the two-bone solver, the reference ground (its
   own bad input is tested further in tests/test_ground_bad_input.c), the
   checked conversion and the ABI sizes. Included by contract_cells_step.h. */
#ifndef MFP_CONTRACT_CELLS_GROUND_H
#define MFP_CONTRACT_CELLS_GROUND_H

#include <math.h>

static mfp_two_bone_input chain(void) {
    mfp_two_bone_input in;
    memset(&in, 0, sizeof in);
    in.hip.y = MFP_FIXED_ONE, in.knee.y = MFP_FIXED_ONE / 2, in.knee.z = MFP_FIXED_ONE / 20;
    in.target.z = MFP_FIXED_ONE / 5, in.hint.z = MFP_FIXED_ONE;
    return in;
}
/* The solver has no object to leave unchanged: its output must be. */
static mfp_status solve(fixture *f, mfp_two_bone_input in) {
    mfp_two_bone_output out;
    memset(&out, 0x5A, sizeof out);
    const mfp_status s = mfp_solve_two_bone(&in, &out);
    const unsigned char *bytes = (const unsigned char *)&out;
    for (size_t i = 0; i < sizeof out; ++i)
        if (s != MFP_OK && bytes[i] != 0x5A) f->argument_written = 1;
    return s;
}
CELL(solve_null) {
    mfp_two_bone_input in = chain();
    mfp_two_bone_output out;
    SUB(0, mfp_solve_two_bone(NULL, &out)) SUB(1, mfp_solve_two_bone(&in, NULL))
    return CELL_DONE;
}
CELL(solve_length) {
    mfp_two_bone_input in = chain();
    if (k == 0) in.knee = in.hip;    /* a thigh of zero length */
    if (k == 1) in.ankle = in.knee;  /* a calf of zero length */
    if (k > 1) return CELL_DONE;
    return solve(f, in);
}
CELL(solve_range) {
    mfp_two_bone_input in = chain();
    if (k == 0) in.soften = MFP_FIXED_ONE + 1;
    if (k == 1) in.target.x = 65 * MFP_FIXED_ONE;  /* beyond the limb reach of the hip */
    if (k == 2) in.hip = kFar;
    if (k > 2) return CELL_DONE;
    return solve(f, in);
}

CELL(ground_create_null) { SUB(0, mfp_ground_create(NULL, NULL)) return CELL_DONE; }
CELL(plane_null) { SUB(0, mfp_ground_add_plane(NULL, kZero3, kUp, 0)) return CELL_DONE; }
CELL(plane_invalid) { SUB(0, mfp_ground_add_plane(f->ground, kZero3, kUp, 32)) SUB(1, mfp_ground_add_plane(f->ground, kZero3, kUp, -1)) return CELL_DONE; }
CELL(plane_vector) { SUB(0, mfp_ground_add_plane(f->ground, kZero3, kZero3, 0)) return CELL_DONE; }
CELL(plane_range) { SUB(0, mfp_ground_add_plane(f->ground, kFar, kUp, 0)) return CELL_DONE; }
static const mfp_vec3 kHalfMetre = {MFP_FIXED_ONE / 2, MFP_FIXED_ONE / 2, MFP_FIXED_ONE / 2};
CELL(box_null) { SUB(0, mfp_ground_add_box(NULL, kUp, kHalfMetre, kIdentity, 0)) return CELL_DONE; }
CELL(box_invalid) { SUB(0, mfp_ground_add_box(f->ground, kUp, kHalfMetre, kIdentity, 40)) return CELL_DONE; }
CELL(box_length) {
    mfp_vec3 flat = kHalfMetre, inverted = kHalfMetre;
    flat.y = 0, inverted.x = -MFP_FIXED_ONE;
    SUB(0, mfp_ground_add_box(f->ground, kUp, flat, kIdentity, 0)) SUB(1, mfp_ground_add_box(f->ground, kUp, inverted, kIdentity, 0))
    return CELL_DONE;
}
CELL(box_vector) { SUB(0, mfp_ground_add_box(f->ground, kUp, kHalfMetre, kZeroQuat, 0)) return CELL_DONE; }
CELL(box_range) {
    /* The centre beyond the world; the centre inside it but a corner 0.4 m beyond (the fuzzer's
       case: such a box could be moved away and not back). */
    const mfp_vec3 near_edge = {(MFP_MAX_COORDINATE - 0.1) * MFP_FIXED_ONE, 0, 0};
    SUB(0, mfp_ground_add_box(f->ground, kFar, kHalfMetre, kIdentity, 0))
    SUB(1, mfp_ground_add_box(f->ground, near_edge, kHalfMetre, kIdentity, 0))
    return CELL_DONE;
}
static const mfp_fixed kHeights[9] = {0};
CELL(field_null) {
    SUB(0, mfp_ground_add_heightfield(NULL, kZero3, MFP_FIXED_ONE, 3, 3, kHeights, 0))
    SUB(1, mfp_ground_add_heightfield(f->ground, kZero3, MFP_FIXED_ONE, 3, 3, NULL, 0))
    return CELL_DONE;
}
CELL(field_invalid) {
    SUB(0, mfp_ground_add_heightfield(f->ground, kZero3, MFP_FIXED_ONE, 1, 9, kHeights, 0))
    SUB(1, mfp_ground_add_heightfield(f->ground, kZero3, MFP_FIXED_ONE, 3, -3, kHeights, 0))
    SUB(2, mfp_ground_add_heightfield(f->ground, kZero3, MFP_FIXED_ONE, 3, 3, kHeights, 32))
    return CELL_DONE;
}
CELL(field_length) {
    SUB(0, mfp_ground_add_heightfield(f->ground, kZero3, 0, 3, 3, kHeights, 0))
    SUB(1, mfp_ground_add_heightfield(f->ground, kZero3, -MFP_FIXED_ONE, 3, 3, kHeights, 0))
    return CELL_DONE;
}
CELL(field_range) { SUB(0, mfp_ground_add_heightfield(f->ground, kFar, MFP_FIXED_ONE, 3, 3, kHeights, 0)) return CELL_DONE; }
static const mfp_vec3 kTriangle[3] = {{0, 0, 0}, {MFP_FIXED_ONE, 0, 0}, {0, 0, MFP_FIXED_ONE}};
static const int32_t kIndices[3] = {0, 1, 2}, kBadIndices[3] = {0, 1, 3};
CELL(mesh_null) {
    SUB(0, mfp_ground_add_triangles(NULL, kTriangle, 3, kIndices, 3, 0))
    SUB(1, mfp_ground_add_triangles(f->ground, NULL, 3, kIndices, 3, 0))
    SUB(2, mfp_ground_add_triangles(f->ground, kTriangle, 3, NULL, 3, 0))
    return CELL_DONE;
}
CELL(mesh_invalid) {
    SUB(0, mfp_ground_add_triangles(f->ground, kTriangle, 3, kBadIndices, 3, 0))
    SUB(1, mfp_ground_add_triangles(f->ground, kTriangle, 3, kIndices, 2, 0))
    SUB(2, mfp_ground_add_triangles(f->ground, kTriangle, -3, kIndices, 3, 0))
    SUB(3, mfp_ground_add_triangles(f->ground, kTriangle, 3, kIndices, 3, 99))
    return CELL_DONE;
}
CELL(mesh_range) {
    mfp_vec3 far[3] = {kTriangle[0], kTriangle[1], kFar};
    SUB(0, mfp_ground_add_triangles(f->ground, far, 3, kIndices, 3, 0))
    return CELL_DONE;
}
/* The fixture's ground holds one shape, its plane (shape 0). A refused call must leave the probe's
   hits as they were, surface_velocity included. (Marked unused until test_contract.c's table
   lists them.) */
static const mfp_vec3 kOneMetrePerSecond = {MFP_FIXED_ONE, 0, 0};
CELL(velocity_null) { SUB(0, mfp_ground_set_velocity(NULL, 0, kOneMetrePerSecond)) return CELL_DONE; }
CELL(velocity_invalid) {
    static const int32_t shapes[] = {-1, 1, INT32_MAX, INT32_MIN};
    if (k >= COUNT(shapes)) return CELL_DONE;
    return mfp_ground_set_velocity(f->ground, shapes[k], kOneMetrePerSecond);
}
/* For sub-case k < 6: base with component k % 3 set just past +limit (k < 3) or -limit metres. */
static mfp_vec3 one_component_past(int k, int32_t limit, mfp_vec3 base) {
    const mfp_fixed past = limit * MFP_FIXED_ONE + 1;
    mfp_fixed c[3] = {base.x, base.y, base.z};
    c[k % 3] = k < 3 ? past : -past;
    const mfp_vec3 v = {c[0], c[1], c[2]};
    return v;
}
/* Each component just past +-MFP_MAX_LENGTH m/s, the others sound. */
CELL(velocity_range) {
    if (k >= 6) return CELL_DONE;
    const mfp_vec3 sound = {MFP_FIXED_ONE, 0, -MFP_FIXED_ONE};
    return mfp_ground_set_velocity(f->ground, 0, one_component_past(k, MFP_MAX_LENGTH, sound));
}
CELL(move_null) { SUB(0, mfp_ground_move_shape(NULL, 0, kOneMetrePerSecond)) return CELL_DONE; }
CELL(move_invalid) {
    static const int32_t shapes[] = {-1, 1, INT32_MAX, INT32_MIN};
    if (k >= COUNT(shapes)) return CELL_DONE;
    return mfp_ground_move_shape(f->ground, shapes[k], kOneMetrePerSecond);
}
/* The plane's point (the origin) moved just past +-MFP_MAX_COORDINATE on each axis. */
CELL(move_range) {
    if (k >= 6) return CELL_DONE;
    return mfp_ground_move_shape(f->ground, 0, one_component_past(k, MFP_MAX_COORDINATE, kZero3));
}

/* mfp_ground_raycast is a callback: it answers non-zero (here MFP_ERR_NULL / MFP_ERR_RANGE by
   analogy in the table) and writes no hit. */
CELL(raycast_null) {
    mfp_ray ray;
    mfp_hit hit;
    memset(&ray, 0, sizeof ray);
    SUB(0, mfp_ground_raycast(NULL, &hit, 1, f->ground) ? MFP_ERR_NULL : MFP_OK)
    SUB(1, mfp_ground_raycast(&ray, NULL, 1, f->ground) ? MFP_ERR_NULL : MFP_OK)
    SUB(2, mfp_ground_raycast(&ray, &hit, 1, NULL) ? MFP_ERR_NULL : MFP_OK)
    return CELL_DONE;
}
CELL(raycast_invalid) {
    mfp_ray ray;
    mfp_hit hit;
    memset(&ray, 0, sizeof ray);
    SUB(0, mfp_ground_raycast(&ray, &hit, -1, f->ground) ? MFP_ERR_INVALID_ARG : MFP_OK)
    return CELL_DONE;
}

CELL(checked_null) {
    SUB(0, mfp_fixed_from_double_checked(1.0, NULL)) SUB(1, mfp_fixed_from_double_checked(NAN, NULL))
    return CELL_DONE;
}
/* The value it would write lands in the fixture's sentinel, which must survive: NaN, infinities,
   and values that would saturate (the least ones past either end included). */
CELL(checked_range) {
    static const double values[] = {1e10, -1e10, INFINITY, NAN, -NAN, -INFINITY, 32768.0,
                                    32767.99999999 /* rounds to 2^31 */, -32768.0 - 1.0 / 65536.0,
                                    -1e300, 1.7976931348623157e308 /* DBL_MAX */};
    if (k >= COUNT(values)) return CELL_DONE;
    return mfp_fixed_from_double_checked(values[k], &f->converted);
}

/* mfp_abi_sizeof answers -1 for an id that names no type (here read as MFP_ERR_INVALID_ARG). */
CELL(abi_sizeof_invalid) {
    static const int32_t ids[] = {0, -1, MFP_TYPE_TWO_BONE_OUTPUT + 1, 1000, INT32_MIN, INT32_MAX};
    if (k >= COUNT(ids)) return CELL_DONE;
    return mfp_abi_sizeof(ids[k]) == -1 ? MFP_ERR_INVALID_ARG : MFP_OK;
}

#endif

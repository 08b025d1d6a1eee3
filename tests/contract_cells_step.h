/* Contract cells, continued: stepping, debug rays and state. Included by
   contract_cells.h. */
#ifndef MFP_CONTRACT_CELLS_STEP_H
#define MFP_CONTRACT_CELLS_STEP_H

static mfp_status step_with(fixture *f, mfp_frame_input in) { return mfp_step(f->ch, &in, &f->out); }
CELL(step_null) {
    SUB(0, mfp_step(NULL, &f->in, &f->out)) SUB(1, mfp_step(f->ch, NULL, &f->out)) SUB(2, mfp_step(f->ch, &f->in, NULL))
    return CELL_DONE;
}
CELL(step_size) {
    mfp_frame_input in = f->in;
    if (k == 0) in.struct_size--;
    if (k == 1) f->out.struct_size += 4;
    if (k > 1) return CELL_DONE;
    const mfp_status s = step_with(f, in);
    if (k == 1) f->out.struct_size -= 4;  /* the snapshot compares the rest */
    return s;
}
CELL(step_length) {
    mfp_frame_input in = f->in;
    in.dt = k == 0 ? 0 : -MFP_FIXED_ONE / 60;
    if (k > 1) return CELL_DONE;
    return step_with(f, in);
}
CELL(step_vector) {
    mfp_frame_input in = f->in;
    if (k == 0) in.root_rotation = kZeroQuat;
    if (k == 1) in.limbs[0].foot_rotation = kZeroQuat;
    if (k == 2) in.limbs[1].foot_rotation.w = MFP_FIXED_ONE * 2;  /* not within 10% of unit */
    if (k > 2) return CELL_DONE;
    return step_with(f, in);
}
CELL(step_range) {
    mfp_frame_input in = f->in;
    if (k == 0) in.dt = MFP_FIXED_ONE + 1;
    if (k == 1) in.root_position = kFar;
    if (k == 2) in.limbs[0].knee_position.y = 70 * MFP_FIXED_ONE;  /* beyond the limb reach */
    if (k == 3) in.limbs[1].foot_position.z = INT32_MIN;
    if (k > 3) return CELL_DONE;
    return step_with(f, in);
}
/* Contradicting hits act as misses: `run` on f with hostile hits must end exactly as on a twin
   whose rays all miss (both characters' states, every output). */
static mfp_status same_as_misses(fixture *f, mfp_status (*run)(fixture *)) {
    fixture twin;
    fixture_open(&twin);
    f->rays = RAYS_HOSTILE, twin.rays = RAYS_MISS;
    const mfp_status a = run(f), b = run(&twin);
    snapshot x, y;
    take_snapshot(f, &x), take_snapshot(&twin, &y);
    fixture_close(&twin);
    return a == b && snapshot_difference(&x, &y) == NULL ? a : CELL_DIFFERS;
}
static mfp_status step_once(fixture *f) { return mfp_step(f->ch, &f->in, &f->out); }
CELL(step_hostile) {
    SUB(0, same_as_misses(f, step_once))
    return CELL_DONE;
}
CELL(step_callback) {
    f->rays = RAYS_FAIL;
    SUB(0, mfp_step(f->ch, &f->in, &f->out))
    return CELL_DONE;
}

static mfp_status step_many(fixture *f, mfp_context *ctx, mfp_character *a, mfp_character *b) {
    mfp_character *chars[2] = {a, b};
    return mfp_step_many(ctx, chars, f->inputs, f->outputs, 2);
}
CELL(many_null) {
    mfp_character *chars[2] = {f->ch, f->other};
    SUB(0, mfp_step_many(NULL, chars, f->inputs, f->outputs, 2)) SUB(1, mfp_step_many(f->ctx, NULL, f->inputs, f->outputs, 2))
    SUB(2, mfp_step_many(f->ctx, chars, NULL, f->outputs, 2)) SUB(3, mfp_step_many(f->ctx, chars, f->inputs, NULL, 2))
    SUB(4, step_many(f, f->ctx, f->ch, NULL))
    return CELL_DONE;
}
CELL(many_size) {
    f->inputs[1].struct_size = 0;
    SUB(0, step_many(f, f->ctx, f->ch, f->other))
    return CELL_DONE;
}
CELL(many_invalid) {
    if (k == 0) return step_many(f, f->ctx, f->ch, f->ch);  /* listed twice */
    if (k == 1) {  /* a character of another context, which must not change either */
        fixture stranger;
        fixture_open(&stranger);
        uint64_t before = 0, after = 0;
        mfp_state_hash(stranger.ch, &before);
        const mfp_status s = step_many(f, f->ctx, f->ch, stranger.ch);
        mfp_state_hash(stranger.ch, &after);
        fixture_close(&stranger);
        return before == after ? s : CELL_DIFFERS;
    }
    return CELL_DONE;
}
CELL(many_length) {
    f->inputs[1].dt = 0;
    SUB(0, step_many(f, f->ctx, f->ch, f->other))
    return CELL_DONE;
}
CELL(many_vector) {
    f->inputs[0].root_rotation = kZeroQuat;
    SUB(0, step_many(f, f->ctx, f->ch, f->other))
    return CELL_DONE;
}
CELL(many_range) {
    mfp_character *chars[2] = {f->ch, f->other};
    SUB(0, mfp_step_many(f->ctx, chars, f->inputs, f->outputs, -1))
    f->inputs[1].root_position = kFar;
    SUB(1, step_many(f, f->ctx, f->ch, f->other))
    return CELL_DONE;
}
static mfp_status step_both(fixture *f) { return step_many(f, f->ctx, f->ch, f->other); }
CELL(many_hostile) {
    SUB(0, same_as_misses(f, step_both))
    return CELL_DONE;
}
CELL(many_callback) {
    f->rays = RAYS_FAIL;
    SUB(0, step_many(f, f->ctx, f->ch, f->other))
    return CELL_DONE;
}

CELL(debug_rays_null) {
    mfp_debug_ray rays[8];
    int32_t n;
    SUB(0, mfp_get_debug_rays(NULL, rays, 8, &n)) SUB(1, mfp_get_debug_rays(f->ch, rays, 8, NULL))
    SUB(2, mfp_get_debug_rays(f->ch, NULL, 8, &n))
    return CELL_DONE;
}
CELL(debug_rays_range) { mfp_debug_ray rays[8]; int32_t n; SUB(0, mfp_get_debug_rays(f->ch, rays, -1, &n)) return CELL_DONE; }
CELL(debug_rays_buffer) { mfp_debug_ray rays[8]; int32_t n; SUB(0, mfp_get_debug_rays(f->ch, rays, 1, &n)) return CELL_DONE; }

CELL(save_null) {
    uint8_t buffer[MFP_STATE_MAX_SIZE];
    size_t n;
    SUB(0, mfp_save_state(NULL, buffer, sizeof buffer, &n)) SUB(1, mfp_save_state(f->ch, buffer, sizeof buffer, NULL))
    return CELL_DONE;
}
CELL(save_buffer) { uint8_t buffer[16]; size_t n; SUB(0, mfp_save_state(f->ch, buffer, sizeof buffer, &n)) return CELL_DONE; }
CELL(load_null) { SUB(0, mfp_load_state(NULL, f->state, f->state_size)) SUB(1, mfp_load_state(f->ch, NULL, f->state_size)) return CELL_DONE; }
/* A state of the other character (one limb) with one defect each: every one must be refused. */
CELL(load_corrupt) {
    uint8_t bytes[MFP_STATE_MAX_SIZE + 1];
    size_t size = 0;
    mfp_save_state(f->other, bytes, sizeof bytes, &size);
    if (k == 0) bytes[size / 2] ^= 0x04;                     /* a flipped bit */
    if (k == 1) size -= 1;                                   /* truncated */
    if (k == 2) bytes[size++] = 0;                           /* one byte extra */
    if (k == 3) bytes[0] = 'X';                              /* bad magic */
    if (k == 4) size = 0;
    if (k > 4) return CELL_DONE;
    return mfp_load_state(f->ch, bytes, size);
}
CELL(hash_null) { uint64_t h; SUB(0, mfp_state_hash(NULL, &h)) SUB(1, mfp_state_hash(f->ch, NULL)) return CELL_DONE; }

#include "contract_cells_ground.h"

#endif

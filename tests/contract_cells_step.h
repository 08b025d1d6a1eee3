/* Contract cells, continued: stepping, debug rays and state. Included by
   contract_cells_runtime.h. */
#ifndef MFP_CONTRACT_CELLS_STEP_H
#define MFP_CONTRACT_CELLS_STEP_H

#define REACH ((mfp_fixed)MFP_MAX_LIMB_REACH * ONE)
#define MAX_COORDINATE ((mfp_fixed)MFP_MAX_COORDINATE * ONE)

/* The parallel forms' rows (mfp_step_many_parallel, mfp_step_begin_parallel,
   mfp_step_end_parallel) run the serial rows' cells with g_parallel set: every batch step, begin
   and end of a cell goes through many_call, begin_call and end_call, which then take the parallel
   form, on a parallel-for that runs one item per range, the last first. */
static int g_parallel;
static int32_t last_first(mfp_job_fn run, void *job, int32_t count, void *user) {
    (void)user;
    for (int32_t i = count - 1; i >= 0; --i) run(job, i, 1);
    return 0;
}
static mfp_status many_call(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                            mfp_frame_output *outputs, int32_t count) {
    return g_parallel ? mfp_step_many_parallel(ctx, chars, inputs, outputs, count, last_first, NULL)
                      : mfp_step_many(ctx, chars, inputs, outputs, count);
}
static mfp_status begin_call(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                             int32_t count, mfp_ray *rays, int32_t capacity, int32_t *ray_count) {
    return g_parallel ? mfp_step_begin_parallel(ctx, chars, inputs, count, rays, capacity, ray_count, last_first, NULL)
                      : mfp_step_begin(ctx, chars, inputs, count, rays, capacity, ray_count);
}
static mfp_status end_call(mfp_context *ctx, const mfp_hit *hits, int32_t hit_count, mfp_frame_output *outputs) {
    return g_parallel ? mfp_step_end_parallel(ctx, hits, hit_count, outputs, last_first, NULL)
                      : mfp_step_end(ctx, hits, hit_count, outputs);
}
/* A parallel row's cell: the serial row's, through the parallel forms. */
#define PARALLEL_CELL(name, serial_cell)        \
    CELL(name) {                                \
        g_parallel = 1;                         \
        const mfp_status s = serial_cell(f, k); \
        g_parallel = 0;                         \
        return s;                               \
    }

/* Moves the root and every joint. */
static void shift_input(mfp_frame_input *in, mfp_fixed dx, mfp_fixed dy, mfp_fixed dz) {
    in->root_position.x += dx, in->root_position.y += dy, in->root_position.z += dz;
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        mfp_vec3 *joints[3] = {&in->limbs[l].foot_position, &in->limbs[l].knee_position, &in->limbs[l].hip_position};
        for (int j = 0; j < 3; ++j) joints[j]->x += dx, joints[j]->y += dy, joints[j]->z += dz;
    }
}
/* Joint `which` (foot, knee, hip) of limb out of range by defect d: beyond reach of the root by
   1 raw (+x, -y, +z), beyond +-MFP_MAX_COORDINATE while within reach (x, z), or y INT32_MIN. */
static void break_joint(mfp_frame_input *in, int32_t limb, int which, int d) {
    mfp_limb_pose *p = &in->limbs[limb];
    mfp_vec3 *j = which == 0 ? &p->foot_position : which == 1 ? &p->knee_position : &p->hip_position;
    switch (d) {
        case 0: j->x = in->root_position.x + REACH + 1; break;
        case 1: j->y = in->root_position.y - REACH - 1; break;
        case 2: j->z = in->root_position.z + REACH + 1; break;
        case 3: shift_input(in, MAX_COORDINATE - 10 * ONE, 0, 0), j->x = MAX_COORDINATE + 1; break;
        case 4: shift_input(in, 0, 0, -(MAX_COORDINATE - 10 * ONE)), j->z = -MAX_COORDINATE - 1; break;
        default: j->y = INT32_MIN; break;
    }
}
#define JOINT_DEFECTS 6
/* Not within 10% of unit length. */
static const mfp_quat kBadRotations[] = {
    {0, 0, 0, 0},         {0, 0, 0, 2 * ONE},       {0, 0, ONE / 2, 0},
    {ONE * 575 / 1000, ONE * 575 / 1000, ONE * 575 / 1000, ONE * 575 / 1000}, /* length 1.15 */
    {0, ONE * 85 / 100, 0, 0}, {0, 0, 0, 1},        {INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN},
    {INT32_MIN, INT32_MIN, INT32_MIN, 0}, {0, INT32_MAX, 0, 0}, {0, 0, ONE * 111 / 100, 0}, /* squares near 2^64 */
};

static mfp_status step_with(fixture *f, mfp_frame_input in) { return mfp_step(f->ch, &in, &f->out); }
CELL(step_null) {
    SUB(0, mfp_step(NULL, &f->in, &f->out)) SUB(1, mfp_step(f->ch, NULL, &f->out)) SUB(2, mfp_step(f->ch, &f->in, NULL))
    return CELL_DONE;
}
static const uint32_t kInputSizes[] = {BAD_SIZES(SIZE_ONLY, MFP_SIZE_2_0_FRAME_INPUT, sizeof(mfp_frame_input))};
static const uint32_t kOutputSizes[] = {BAD_SIZES(SIZE_ONLY, MFP_SIZE_2_0_FRAME_OUTPUT, sizeof(mfp_frame_output))};
#define BAD_SIZE_COUNT COUNT(kInputSizes)
CELL(step_size) {
    if (k >= 2 * BAD_SIZE_COUNT) return CELL_DONE;
    const int output = k >= BAD_SIZE_COUNT, i = k % BAD_SIZE_COUNT;
    mfp_frame_input in = f->in;
    f->what = kBadSizeNames[i];
    if (!output) return in.struct_size = kInputSizes[i], step_with(f, in);
    f->out.struct_size = kOutputSizes[i];
    const mfp_status s = step_with(f, in);
    if (f->out.struct_size != kOutputSizes[i]) f->argument_written = 1;
    f->out.struct_size = sizeof f->out; /* the snapshot compares the rest */
    return s;
}
CELL(step_length) {
    const mfp_fixed dts[5] = {0, -MFP_FIXED_ONE / 60, -1, -MFP_FIXED_ONE, INT32_MIN};
    if (k > 4) return CELL_DONE;
    mfp_frame_input in = f->in;
    in.dt = dts[k];
    return step_with(f, in);
}
/* The root rotation, then each limb's foot rotation, each of kBadRotations. */
CELL(step_vector) {
    const int n = COUNT(kBadRotations);
    if (k >= n * (1 + FIXTURE_LIMBS)) return CELL_DONE;
    mfp_frame_input in = f->in;
    *(k < n ? &in.root_rotation : &in.limbs[kFixtureLimbs[k / n - 1]].foot_rotation) = kBadRotations[k % n];
    return step_with(f, in);
}
/* Whole-input defects, then every joint of every limb (the switched-off right foot too: it is
   still validated) by each joint defect. */
CELL(step_range) {
    enum { OWN = 9, JOINTS = FIXTURE_LIMBS * 3 * JOINT_DEFECTS };
    if (k >= OWN + JOINTS) return CELL_DONE;
    mfp_frame_input in = f->in;
    if (k == 0) in.dt = MFP_FIXED_ONE + 1;
    if (k == 1) in.root_position = kFar;
    if (k == 2) in.limbs[0].knee_position.y = 70 * MFP_FIXED_ONE; /* beyond the limb reach */
    if (k == 3) in.limbs[1].foot_position.z = INT32_MIN;
    if (k == 4) in.dt = INT32_MAX;
    /* the root past +-MFP_MAX_COORDINATE by 1 raw, its limbs moved with it */
    if (k == 5) shift_input(&in, MAX_COORDINATE + 1 - in.root_position.x, 0, 0);
    if (k == 6) shift_input(&in, 0, -MAX_COORDINATE - 1 - in.root_position.y, 0);
    if (k == 7) in.root_position.z = INT32_MAX;
    if (k == 8) in.root_position.x = INT32_MIN;
    if (k >= OWN) {
        const int j = k - OWN;
        break_joint(&in, kFixtureLimbs[j / (3 * JOINT_DEFECTS)], j / JOINT_DEFECTS % 3, j % JOINT_DEFECTS);
    }
    return step_with(f, in);
}

/* Calls that must succeed: `run` on f, and on a fresh twin told that it is the twin, must end
   alike (the same status, the characters' states and getters, every output) and step on alike. */
typedef mfp_status (*twin_run)(fixture *f, int k, int is_twin);
static mfp_status same_as_twin(fixture *f, int k, twin_run run) {
    fixture twin;
    fixture_open(&twin);
    const mfp_status a = run(f, k, 0), b = run(&twin, k, 1);
    snapshot x, y;
    take_snapshot(f, &x), take_snapshot(&twin, &y);
    const int alike = a == b && snapshot_difference(&x, &y) == NULL && fixtures_step_alike(f, &twin) == NULL;
    if (twin.what && !f->what) f->what = twin.what;
    const char *problem = fixture_close(&twin);
    if (a == CELL_WRONG || b == CELL_WRONG) return CELL_WRONG;
    return alike && !problem ? a : CELL_DIFFERS;
}
static int limb_present(const fixture *f, const mfp_character *ch, int32_t limb) {
    return limb == MFP_LIMB_LEFT_FOOT || (ch == f->ch && limb != FIXTURE_ABSENT_LIMB);
}
/* Every absent limb's output zeroed, as mfp_frame_output documents. */
static int absent_limbs_zeroed(const fixture *f, const mfp_character *ch, const mfp_frame_output *out) {
    mfp_limb_output zero;
    memset(&zero, 0, sizeof zero);
    for (int32_t l = 0; l < MFP_LIMB_COUNT; ++l)
        if (!limb_present(f, ch, l) && memcmp(&out->limbs[l], &zero, sizeof zero)) return 0;
    return 1;
}

/* Garbage in an absent limb's pose is ignored: steps with it end as a twin's with a clean pose. */
static void garbage(mfp_limb_pose *p, int kind) {
    if (kind < 3) memset(p, kind == 0 ? 0xA5 : kind == 1 ? 0 : 0xFF, sizeof *p); /* 0 is a zero quaternion */
    else {
        const mfp_vec3 huge = {INT32_MAX, INT32_MAX, INT32_MAX};
        const mfp_quat wild = {INT32_MAX, INT32_MAX, INT32_MAX, INT32_MAX};
        p->foot_position = p->knee_position = p->hip_position = huge, p->foot_rotation = wild;
    }
}
#define GARBAGE_KINDS 4
static mfp_status absent_garbage_frames(fixture *f, int k, int is_twin) {
    for (int frame = 1; frame <= 3; ++frame) {
        mfp_frame_input in;
        fixture_pose_moved(&in, frame);
        if (!is_twin) garbage(&in.limbs[FIXTURE_ABSENT_LIMB], k);
        const mfp_status s = mfp_step(f->ch, &in, &f->out);
        if (s != MFP_OK) return s;
        if (!absent_limbs_zeroed(f, f->ch, &f->out)) return f->what = "an absent limb's output is not zeroed", CELL_WRONG;
    }
    return MFP_OK;
}
CELL(step_absent) { return k < GARBAGE_KINDS ? same_as_twin(f, k, absent_garbage_frames) : CELL_DONE; }

/* Hostile hits act as misses (the twin's rays all miss). k = 0: each ray its own defect, one step;
   k > 0: defect k - 1 on every ray for four steps, of the fixture's biped and of a fresh one (the
   fixture's extra, compared too), whose outputs must show no hit and no IK weight. */
static mfp_status hostile_frames(fixture *f, int k, int is_twin, int batch) {
    f->rays = is_twin ? RAYS_MISS : RAYS_HOSTILE;
    f->hostile = k == 0 ? HIT_DEFECTS_MIXED : k - 1;
    mfp_character *both[2] = {f->ch, f->other};
    if (k == 0) return batch ? many_call(f->ctx, both, f->inputs, f->outputs, 2) : mfp_step(f->ch, &f->in, &f->out);
    f->extra = fixture_new_character(f->ctx, FIXTURE_LIMBS);
    for (int frame = 1; frame <= 4; ++frame) {
        mfp_frame_input in[2];
        fixture_pose_moved(&in[0], frame), in[1] = in[0];
        const mfp_status s = batch ? many_call(f->ctx, both, in, f->outputs, 2) : mfp_step(f->ch, in, &f->out);
        if (s != MFP_OK) return s;
        const mfp_status fresh_status = mfp_step(f->extra, in, &f->extra_out);
        if (fresh_status != MFP_OK) return fresh_status;
        for (int i = 0; i < FIXTURE_LIMBS; ++i) {
            const mfp_limb_output *o = &f->extra_out.limbs[kFixtureLimbs[i]];
            if ((o->flags & (MFP_FLAG_GROUNDED | MFP_FLAG_TOE_HIT | MFP_FLAG_SIDE_HIT)) || o->ik_weight != 0)
                return f->what = "a contradicting hit was taken for a hit", CELL_WRONG;
        }
    }
    return MFP_OK;
}
static mfp_status hostile_steps(fixture *f, int k, int is_twin) { return hostile_frames(f, k, is_twin, 0); }
static mfp_status hostile_batches(fixture *f, int k, int is_twin) { return hostile_frames(f, k, is_twin, 1); }
CELL(step_hostile) { return k <= HIT_DEFECT_COUNT ? same_as_twin(f, k, hostile_steps) : CELL_DONE; }

/* A callback that fails, with each of these codes, after scribbling on the hits: it must have
   been called exactly once. */
static mfp_status with_failing_callback(fixture *f, int k, mfp_status (*call)(fixture *f)) {
    static const int32_t codes[5] = {1, -1, 42, INT32_MIN, INT32_MAX};
    if (k > 4) return CELL_DONE;
    f->rays = RAYS_FAIL, f->fail_code = codes[k];
    const int calls = f->ray_calls;
    const mfp_status s = call(f);
    if (f->ray_calls != calls + 1) return f->what = "the callback was not called exactly once", CELL_WRONG;
    f->ray_calls = calls; /* the snapshot compares the rest */
    return s;
}
static mfp_status step_once(fixture *f) { return mfp_step(f->ch, &f->in, &f->out); }
CELL(step_callback) { return with_failing_callback(f, k, step_once); }

static mfp_status step_many(fixture *f, mfp_context *ctx, mfp_character *a, mfp_character *b) {
    mfp_character *chars[2] = {a, b};
    return many_call(ctx, chars, f->inputs, f->outputs, 2);
}
CELL(many_null) {
    mfp_character *chars[2] = {f->ch, f->other};
    SUB(0, many_call(NULL, chars, f->inputs, f->outputs, 2)) SUB(1, many_call(f->ctx, NULL, f->inputs, f->outputs, 2))
    SUB(2, many_call(f->ctx, chars, NULL, f->outputs, 2)) SUB(3, many_call(f->ctx, chars, f->inputs, NULL, 2))
    SUB(4, step_many(f, f->ctx, f->ch, NULL))
    return CELL_DONE;
}
/* Either input or output of either character at a refused size: the first's (every element
   strided by it) or the second's (an array of mixed sizes). */
CELL(many_size) {
    if (k >= 4 * BAD_SIZE_COUNT) return CELL_DONE;
    const int i = k % BAD_SIZE_COUNT, element = k / BAD_SIZE_COUNT % 2, output = k / BAD_SIZE_COUNT / 2;
    f->what = kBadSizeNames[i];
    if (!output) f->inputs[element].struct_size = kInputSizes[i];
    if (output) f->outputs[element].struct_size = kOutputSizes[i];
    const mfp_status s = step_many(f, f->ctx, f->ch, f->other);
    if (output && f->outputs[element].struct_size != kOutputSizes[i]) f->argument_written = 1;
    f->outputs[element].struct_size = sizeof f->outputs[element]; /* the snapshot compares the rest */
    return s;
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
        const char *problem = fixture_close(&stranger);
        return before == after && !problem ? s : CELL_DIFFERS;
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
    SUB(0, many_call(f->ctx, chars, f->inputs, f->outputs, -1))
    f->inputs[1].root_position = kFar;
    SUB(1, step_many(f, f->ctx, f->ch, f->other))
    return CELL_DONE;
}
/* Garbage in every absent limb's pose of both characters (the other has only the left foot). */
static mfp_status absent_garbage_batches(fixture *f, int k, int is_twin) {
    mfp_character *both[2] = {f->ch, f->other};
    for (int frame = 1; frame <= 3; ++frame) {
        mfp_frame_input in[2];
        fixture_pose_moved(&in[0], frame), in[1] = in[0];
        for (int32_t l = 0; l < MFP_LIMB_COUNT && !is_twin; ++l)
            for (int i = 0; i < 2; ++i)
                if (!limb_present(f, both[i], l)) garbage(&in[i].limbs[l], k);
        const mfp_status s = many_call(f->ctx, both, in, f->outputs, 2);
        if (s != MFP_OK) return s;
        if (!absent_limbs_zeroed(f, f->ch, &f->outputs[0]) || !absent_limbs_zeroed(f, f->other, &f->outputs[1]))
            return f->what = "an absent limb's output is not zeroed", CELL_WRONG;
    }
    return MFP_OK;
}
CELL(many_absent) { return k < GARBAGE_KINDS ? same_as_twin(f, k, absent_garbage_batches) : CELL_DONE; }
CELL(many_hostile) { return k <= HIT_DEFECT_COUNT ? same_as_twin(f, k, hostile_batches) : CELL_DONE; }
static mfp_status step_both(fixture *f) { return step_many(f, f->ctx, f->ch, f->other); }
CELL(many_callback) { return with_failing_callback(f, k, step_both); }
PARALLEL_CELL(many_parallel_null, many_null)
PARALLEL_CELL(many_parallel_size, many_size)
PARALLEL_CELL(many_parallel_invalid, many_invalid)
PARALLEL_CELL(many_parallel_absent, many_absent)
PARALLEL_CELL(many_parallel_length, many_length)
PARALLEL_CELL(many_parallel_vector, many_vector)
PARALLEL_CELL(many_parallel_range, many_range)
PARALLEL_CELL(many_parallel_hostile, many_hostile)
PARALLEL_CELL(many_parallel_callback, many_callback)

/* mfp_get_debug_rays into 0xA5 rays and count: a failure writes no ray, and *count only when
   the buffer is too small (then the number of rays there are). */
static int32_t rays_held(const fixture *f) {
    int32_t n = 0;
    mfp_get_debug_rays(f->ch, NULL, 0, &n);
    return n;
}
static mfp_status debug_rays(fixture *f, const mfp_character *ch, int with_out, int32_t capacity, int with_count) {
    mfp_debug_ray rays[64], blank[64];
    memset(rays, 0xA5, sizeof rays), memcpy(blank, rays, sizeof rays);
    int32_t count = (int32_t)A5;
    const int32_t held = rays_held(f);
    const mfp_status s = mfp_get_debug_rays(ch, with_out ? rays : NULL, capacity, with_count ? &count : NULL);
    const int32_t want_count = s == MFP_ERR_BUFFER_TOO_SMALL ? held : (int32_t)A5;
    if (s != MFP_OK && (memcmp(rays, blank, sizeof rays) || count != want_count)) f->argument_written = 1;
    return s;
}
CELL(debug_rays_null) {
    SUB(0, debug_rays(f, NULL, 1, 8, 1)) SUB(1, debug_rays(f, f->ch, 1, 8, 0)) SUB(2, debug_rays(f, f->ch, 0, 8, 1))
    SUB(3, debug_rays(f, f->ch, 1, 64, 0)) SUB(4, debug_rays(f, f->ch, 0, 0, 0)) SUB(5, debug_rays(f, f->ch, 0, 1, 1))
    SUB(6, debug_rays(f, f->ch, 0, 64, 1))
    return CELL_DONE;
}
CELL(debug_rays_range) {
    SUB(0, debug_rays(f, f->ch, 1, -1, 1)) SUB(1, debug_rays(f, f->ch, 1, INT32_MIN, 1)) SUB(2, debug_rays(f, f->ch, 0, -1, 1))
    return CELL_DONE;
}
CELL(debug_rays_buffer) {
    SUB(0, debug_rays(f, f->ch, 1, 1, 1)) SUB(1, debug_rays(f, f->ch, 1, rays_held(f) - 1, 1))
    SUB(2, debug_rays(f, f->ch, 1, 0, 1))
    return CELL_DONE;
}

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

#include "contract_cells_two_phase.h"
#include "contract_cells_ground.h"

#endif

/* Contract cells, continued: two-phase stepping (mfp_step_begin, mfp_step_end, and their parallel
   forms through begin_call and end_call), and the "a step is open" column: with a step of the fixture's biped open, every call that would change, save
   or load it, or step or grow the context, is refused with MFP_ERR_IN_STEP, and the getters
   still answer, from the state before the step. Each cell cancels the step it opened before it
   returns, so the snapshot (which saves the state) and the twin see what the refused call left.
   Included by contract_cells_step.h. */
#ifndef MFP_CONTRACT_CELLS_TWO_PHASE_H
#define MFP_CONTRACT_CELLS_TWO_PHASE_H

#define FIXTURE_RAYS (6 * MFP_LIMB_COUNT * 2)

/* mfp_step_begin of the biped and the other character, into rays[0..capacity). */
static mfp_status begin_both(fixture *f, mfp_ray *rays, int32_t capacity, int32_t *ray_count) {
    mfp_character *chars[2] = {f->ch, f->other};
    return begin_call(f->ctx, chars, f->inputs, 2, rays, capacity, ray_count);
}
/* A failed begin writes neither the rays nor the count. */
static mfp_status begin_watched(fixture *f, mfp_character *const *chars, const mfp_frame_input *inputs,
                                int32_t count, int with_rays, int32_t capacity, int with_count) {
    mfp_ray rays[FIXTURE_RAYS], blank[FIXTURE_RAYS];
    memset(rays, 0xA5, sizeof rays), memcpy(blank, rays, sizeof rays);
    int32_t n = (int32_t)A5;
    const mfp_status s = begin_call(f->ctx, chars, inputs, count, with_rays ? rays : NULL, capacity,
                                    with_count ? &n : NULL);
    if (s == MFP_OK) {
        mfp_step_cancel(f->ctx);
        return f->what = "the step opened", CELL_WRONG;
    }
    const int32_t want_n = s == MFP_ERR_BUFFER_TOO_SMALL ? n : (int32_t)A5;  /* too small: the count */
    if (memcmp(rays, blank, sizeof rays) || n != want_n) f->argument_written = 1;
    return s;
}
static mfp_status begin_pair(fixture *f, mfp_character *a, mfp_character *b, int32_t capacity) {
    mfp_character *chars[2] = {a, b};
    return begin_watched(f, chars, f->inputs, 2, 1, capacity, 1);
}
CELL(begin_null) {
    mfp_character *chars[2] = {f->ch, f->other}, *with_null[2] = {f->ch, NULL};
    if (k == 0) return begin_call(NULL, chars, f->inputs, 2, NULL, 0, &(int32_t){0});
    SUB(1, begin_watched(f, NULL, f->inputs, 2, 1, FIXTURE_RAYS, 1))
    SUB(2, begin_watched(f, chars, NULL, 2, 1, FIXTURE_RAYS, 1))
    SUB(3, begin_watched(f, chars, f->inputs, 2, 1, FIXTURE_RAYS, 0))
    SUB(4, begin_watched(f, chars, f->inputs, 2, 0, FIXTURE_RAYS, 1))  /* no rays, a capacity */
    SUB(5, begin_watched(f, with_null, f->inputs, 2, 1, FIXTURE_RAYS, 1))
    return CELL_DONE;
}
/* Either input at a refused size: the first's, or the second's (mixed sizes). */
CELL(begin_size) {
    if (k >= 2 * BAD_SIZE_COUNT) return CELL_DONE;
    f->what = kBadSizeNames[k % BAD_SIZE_COUNT];
    f->inputs[k / BAD_SIZE_COUNT].struct_size = kInputSizes[k % BAD_SIZE_COUNT];
    return begin_pair(f, f->ch, f->other, FIXTURE_RAYS);
}
CELL(begin_invalid) {
    if (k == 0) return begin_pair(f, f->ch, f->ch, FIXTURE_RAYS);  /* listed twice */
    if (k == 1) {  /* a character of another context */
        fixture stranger;
        fixture_open(&stranger);
        const mfp_status s = begin_pair(f, f->ch, stranger.ch, FIXTURE_RAYS);
        return fixture_close(&stranger) ? CELL_DIFFERS : s;
    }
    return CELL_DONE;
}
CELL(begin_length) {
    f->inputs[0].dt = -MFP_FIXED_ONE;
    SUB(0, begin_pair(f, f->ch, f->other, FIXTURE_RAYS))
    return CELL_DONE;
}
CELL(begin_vector) {
    f->inputs[1].limbs[MFP_LIMB_LEFT_FOOT].foot_rotation = kZeroQuat;
    SUB(0, begin_pair(f, f->ch, f->other, FIXTURE_RAYS))
    return CELL_DONE;
}
CELL(begin_range) {
    mfp_character *chars[2] = {f->ch, f->other};
    SUB(0, begin_watched(f, chars, f->inputs, -1, 1, FIXTURE_RAYS, 1))
    SUB(1, begin_watched(f, chars, f->inputs, 2, 1, -1, 1))
    f->inputs[0].root_position = kFar;
    SUB(2, begin_pair(f, f->ch, f->other, FIXTURE_RAYS))
    return CELL_DONE;
}
CELL(begin_buffer) {
    mfp_ray rays[FIXTURE_RAYS];
    int32_t needed = 0;
    if (begin_both(f, rays, FIXTURE_RAYS, &needed) != MFP_OK) return f->what = "a sound begin failed", CELL_WRONG;
    mfp_step_cancel(f->ctx);
    mfp_character *chars[2] = {f->ch, f->other};
    SUB(0, begin_watched(f, chars, f->inputs, 2, 0, 0, 1))  /* asking */
    SUB(1, begin_watched(f, chars, f->inputs, 2, 1, needed - 1, 1))
    SUB(2, begin_watched(f, chars, f->inputs, 2, 1, 1, 1))
    return CELL_DONE;
}

/* Opens a step of the biped and the other character, makes a call, checks that the step is
   still open, and cancels it. */
typedef mfp_status (*open_step_call)(fixture *f, const mfp_ray *rays, int32_t ray_count);
static mfp_status in_open_step(fixture *f, open_step_call call) {
    mfp_ray rays[FIXTURE_RAYS];
    int32_t ray_count = 0;
    if (begin_both(f, rays, FIXTURE_RAYS, &ray_count) != MFP_OK) return f->what = "a sound begin failed", CELL_WRONG;
    const mfp_status s = call(f, rays, ray_count);
    const int still_open = mfp_set_layer_mask(f->ch, 0) == MFP_ERR_IN_STEP;
    mfp_step_cancel(f->ctx);
    if (!still_open) return f->what = "the step closed", CELL_WRONG;
    return s;
}
/* The step's answer: every ray on the reference ground. */
static void ground_hits(fixture *f, const mfp_ray *rays, int32_t ray_count, mfp_hit *hits) {
    memset(hits, 0, sizeof(mfp_hit) * FIXTURE_RAYS);
    mfp_ground_raycast(rays, hits, ray_count, f->ground);
}
static mfp_status end_without_hits(fixture *f, const mfp_ray *r, int32_t n) { (void)r; return end_call(f->ctx, NULL, n, f->outputs); }
static mfp_status end_without_outputs(fixture *f, const mfp_ray *r, int32_t n) {
    mfp_hit hits[FIXTURE_RAYS];
    ground_hits(f, r, n, hits);
    return end_call(f->ctx, hits, n, NULL);
}
static mfp_status end_with_count(fixture *f, const mfp_ray *r, int32_t n, int32_t given) {
    mfp_hit hits[FIXTURE_RAYS];
    ground_hits(f, r, n, hits);
    return end_call(f->ctx, hits, given, f->outputs);
}
static mfp_status end_one_short(fixture *f, const mfp_ray *r, int32_t n) { return end_with_count(f, r, n, n - 1); }
static mfp_status end_one_over(fixture *f, const mfp_ray *r, int32_t n) { return end_with_count(f, r, n, n + 1); }
static mfp_status end_none(fixture *f, const mfp_ray *r, int32_t n) { return end_with_count(f, r, n, 0); }
/* An output at a refused size (g_bad_output: which size, and whether the first output's or the
   second's), the step left open. */
static int g_bad_output;
static mfp_status end_wrong_size(fixture *f, const mfp_ray *r, int32_t n) {
    const int i = g_bad_output % BAD_SIZE_COUNT, element = g_bad_output / BAD_SIZE_COUNT;
    f->outputs[element].struct_size = kOutputSizes[i];
    const mfp_status s = end_with_count(f, r, n, n);
    if (f->outputs[element].struct_size != kOutputSizes[i]) f->argument_written = 1;
    f->outputs[element].struct_size = sizeof f->outputs[element];  /* the snapshot compares the rest */
    return s;
}
CELL(end_null) {
    SUB(0, end_call(NULL, NULL, 0, f->outputs))
    SUB(1, in_open_step(f, end_without_hits))
    SUB(2, in_open_step(f, end_without_outputs))
    return CELL_DONE;
}
CELL(end_size) {
    if (k >= 2 * BAD_SIZE_COUNT) return CELL_DONE;
    g_bad_output = k;
    f->what = kBadSizeNames[k % BAD_SIZE_COUNT];
    return in_open_step(f, end_wrong_size);
}
CELL(end_invalid) {
    mfp_hit hits[FIXTURE_RAYS] = {{0}};
    SUB(0, end_call(f->ctx, hits, 0, f->outputs))  /* no step open */
    SUB(1, in_open_step(f, end_one_short))
    SUB(2, in_open_step(f, end_one_over))
    SUB(3, in_open_step(f, end_none))
    return CELL_DONE;
}
PARALLEL_CELL(begin_parallel_null, begin_null)
PARALLEL_CELL(begin_parallel_size, begin_size)
PARALLEL_CELL(begin_parallel_invalid, begin_invalid)
PARALLEL_CELL(begin_parallel_length, begin_length)
PARALLEL_CELL(begin_parallel_vector, begin_vector)
PARALLEL_CELL(begin_parallel_range, begin_range)
PARALLEL_CELL(begin_parallel_buffer, begin_buffer)
PARALLEL_CELL(end_parallel_null, end_null)
PARALLEL_CELL(end_parallel_size, end_size)
PARALLEL_CELL(end_parallel_invalid, end_invalid)

/* ------------------------------------------------- the "a step is open" column */

static mfp_status open_set_active(fixture *f, const mfp_ray *r, int32_t n) { (void)r, (void)n; return mfp_set_limb_active(f->ch, LF, 0); }
static mfp_status open_set_mask(fixture *f, const mfp_ray *r, int32_t n) { (void)r, (void)n; return mfp_set_layer_mask(f->other, 1); }
static mfp_status open_enable(fixture *f, const mfp_ray *r, int32_t n) { (void)r, (void)n; return mfp_enable_plant(f->ch, LF, ONE); }
static mfp_status open_disable(fixture *f, const mfp_ray *r, int32_t n) { (void)r, (void)n; return mfp_disable_plant(f->ch, LF, ONE); }
static mfp_status open_set_weight(fixture *f, const mfp_ray *r, int32_t n) { (void)r, (void)n; return mfp_set_plant_blend_weight(f->ch, LF, 0); }
static mfp_status open_set_limb(fixture *f, const mfp_ray *r, int32_t n) {
    (void)r, (void)n;
    mfp_limb_def d = limb_def(LF);
    return mfp_set_limb_def(f->ch, &d);
}
static mfp_status open_set_pelvis(fixture *f, const mfp_ray *r, int32_t n) {
    (void)r, (void)n;
    mfp_pelvis_def d = pelvis_def();
    return mfp_set_pelvis_def(f->ch, &d);
}
static mfp_status open_save(fixture *f, const mfp_ray *r, int32_t n) {
    (void)r, (void)n;
    uint8_t bytes[MFP_STATE_MAX_SIZE];
    size_t written = 77;
    const mfp_status s = mfp_save_state(f->ch, bytes, sizeof bytes, &written);
    if (s != MFP_OK && written != 77) f->argument_written = 1;
    return s;
}
static mfp_status open_load(fixture *f, const mfp_ray *r, int32_t n) { (void)r, (void)n; return mfp_load_state(f->ch, f->state, f->state_size); }
static mfp_status open_step_one(fixture *f, const mfp_ray *r, int32_t n) { (void)r, (void)n; return mfp_step(f->ch, &f->in, &f->out); }
static mfp_status open_step_many(fixture *f, const mfp_ray *r, int32_t n) { (void)r, (void)n; return step_many(f, f->ctx, f->ch, f->other); }
static mfp_status open_begin(fixture *f, const mfp_ray *r, int32_t n) {
    (void)r, (void)n;
    mfp_character *chars[1] = {f->ch};
    return begin_watched(f, chars, &f->in, 1, 1, FIXTURE_RAYS, 1);
}
static mfp_status open_create(fixture *f, const mfp_ray *r, int32_t n) {
    (void)r, (void)n;
    mfp_limb_def d = limb_def(LF);
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.limb_count = 1, def.limbs = &d;
    return mfp_character_create(f->ctx, &def, (mfp_character **)&f->created);
}
static mfp_status open_reserve(fixture *f, const mfp_ray *r, int32_t n) { (void)r, (void)n; return mfp_context_reserve(f->ctx, 8); }
CELL(set_active_open) { SUB(0, in_open_step(f, open_set_active)) return CELL_DONE; }
CELL(set_mask_open) { SUB(0, in_open_step(f, open_set_mask)) return CELL_DONE; }
CELL(ramp_open) { SUB(0, in_open_step(f, open_enable)) SUB(1, in_open_step(f, open_disable)) return CELL_DONE; }
CELL(set_weight_open) { SUB(0, in_open_step(f, open_set_weight)) return CELL_DONE; }
CELL(set_limb_open) { SUB(0, in_open_step(f, open_set_limb)) return CELL_DONE; }
CELL(set_pelvis_open) { SUB(0, in_open_step(f, open_set_pelvis)) return CELL_DONE; }
CELL(save_open) { SUB(0, in_open_step(f, open_save)) return CELL_DONE; }
CELL(load_open) { SUB(0, in_open_step(f, open_load)) return CELL_DONE; }
CELL(step_open) { SUB(0, in_open_step(f, open_step_one)) return CELL_DONE; }
CELL(many_open) { SUB(0, in_open_step(f, open_step_many)) return CELL_DONE; }
CELL(begin_open) { SUB(0, in_open_step(f, open_begin)) return CELL_DONE; }
PARALLEL_CELL(many_parallel_open, many_open)
PARALLEL_CELL(begin_parallel_open, begin_open)
CELL(character_create_open) { SUB(0, in_open_step(f, open_create)) return CELL_DONE; }
CELL(context_reserve_open) { SUB(0, in_open_step(f, open_reserve)) return CELL_DONE; }

/* The getters answer while the step is open, as they do once it is cancelled (and so as they
   did before it): every getter the snapshot reads, and both state hashes. */
static snapshot g_during;
static mfp_status read_during(fixture *f, const mfp_ray *r, int32_t n) {
    (void)r, (void)n;
    take_snapshot(f, &g_during);  /* (its save is refused: the state bytes stay empty) */
    return MFP_OK;
}
static mfp_status getters_answer_in_open_step(fixture *f) {
    const mfp_status s = in_open_step(f, read_during);
    if (s != MFP_OK) return s;
    snapshot after;
    take_snapshot(f, &after);
    if (g_during.hash_ch != after.hash_ch || g_during.hash_other != after.hash_other)
        return f->what = "a state hash differs", CELL_WRONG;
    if (memcmp(&g_during.getters, &after.getters, sizeof after.getters))
        return f->what = "a getter answers otherwise", CELL_WRONG;
    return MFP_OK;
}
CELL(getters_open) { SUB(0, getters_answer_in_open_step(f)) return CELL_DONE; }

#endif

#include "contract_fixture.h"

#include <string.h>

#define ONE MFP_FIXED_ONE

const int32_t kFixtureLimbs[FIXTURE_LIMBS] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_RIGHT_HAND};

void fixture_limb_def(mfp_limb_def *d, int32_t limb) {
    mfp_limb_def_default(d, limb);
    d->debug_rays = limb == MFP_LIMB_LEFT_FOOT || limb == MFP_LIMB_RIGHT_HAND;
    if (limb == MFP_LIMB_RIGHT_FOOT) d->plant_foot = 0;
    if (limb == MFP_LIMB_RIGHT_HAND) d->transition_time = ONE / 10;
}

/* origin + direction * t, as mfp_hit documents the point. */
static mfp_vec3 along(const mfp_ray *r, mfp_fixed t) {
    mfp_vec3 p;
    p.x = (mfp_fixed)(r->origin.x + (int64_t)r->direction.x * t / ONE);
    p.y = (mfp_fixed)(r->origin.y + (int64_t)r->direction.y * t / ONE);
    p.z = (mfp_fixed)(r->origin.z + (int64_t)r->direction.z * t / ONE);
    return p;
}

/* Half way along the ray, the normal three times minus its direction: a hit
   that keeps every rule of mfp_hit (a normal may have any length). */
static void sound_hit(const mfp_ray *r, mfp_hit *h) {
    memset(h, 0, sizeof *h);
    h->hit = 1;
    h->distance = r->max_distance / 2;
    h->point = along(r, h->distance);
    h->normal.x = -3 * r->direction.x, h->normal.y = -3 * r->direction.y, h->normal.z = -3 * r->direction.z;
}

/* The sound hit with one defect. The fixture's rays go straight down, so +x is beside them. */
static void hostile_hit(const mfp_ray *r, mfp_hit *h, int defect) {
    sound_hit(r, h);
    const mfp_fixed cm = ONE / 100, t = h->distance;
    switch (defect) {
        case HIT_7: h->hit = 7; break;
        case HIT_MINUS_1: h->hit = -1; break;
        case BEHIND_1_M: h->distance = -ONE; break;
        case BEHIND_10_CM: h->distance = -10 * cm; break;
        case BEHIND_1_RAW: h->distance = -1; break;
        case PAST_1_M: h->distance = r->max_distance + ONE; break;
        case PAST_10_CM: h->distance = r->max_distance + 10 * cm; break;
        case PAST_1_RAW: h->distance = r->max_distance + 1; break;
        case POINT_1_M_BESIDE: h->point.x += ONE; break;
        case POINT_2_CM_BESIDE: h->point.x += 2 * cm; break;
        case POINT_2_CM_ALONG: h->point = along(r, t + 2 * cm); break;
        case NORMAL_ZERO: memset(&h->normal, 0, sizeof h->normal); break;
        case NORMAL_AWAY: h->normal = r->direction; break;
        default: /* NORMAL_AWAY_LONG */
            h->normal.x = 50 * r->direction.x, h->normal.y = 50 * r->direction.y, h->normal.z = 50 * r->direction.z;
            break;
    }
    if (h->distance != t) h->point = along(r, h->distance); /* the point consistent with the wrong distance */
}

static int32_t fixture_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    fixture *f = (fixture *)user;
    ++f->ray_calls;
    for (int32_t i = 0; i < count; ++i) {
        switch (f->rays) {
            case RAYS_MISS: memset(&hits[i], 0, sizeof hits[i]); break;
            case RAYS_HOSTILE:
                hostile_hit(&rays[i], &hits[i], f->hostile == HIT_DEFECTS_MIXED ? (int)i % HIT_DEFECT_COUNT : f->hostile);
                break;
            case RAYS_SOUND: sound_hit(&rays[i], &hits[i]); break;
            case RAYS_FAIL: memset(&hits[i], 0x5A, sizeof hits[i]); break;
            default: break;
        }
    }
    if (f->rays == RAYS_GROUND) return mfp_ground_raycast(rays, hits, count, f->ground);
    return f->rays == RAYS_FAIL ? f->fail_code : 0;
}

void fixture_pose(mfp_frame_input *in) {
    memset(in, 0, sizeof *in);
    in->struct_size = sizeof *in;
    in->dt = ONE / 60;
    in->root_position.y = ONE;
    in->root_rotation.w = ONE;
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        mfp_limb_pose *p = &in->limbs[l];
        const mfp_fixed x = (l & 1 ? 1 : -1) * ONE / 10;
        p->foot_position.x = x, p->foot_position.y = ONE / 12;
        p->foot_rotation.w = ONE;
        p->knee_position.x = x, p->knee_position.y = ONE / 2, p->knee_position.z = ONE / 20;
        p->hip_position.x = x, p->hip_position.y = ONE * 19 / 20;
    }
}

void fixture_pose_moved(mfp_frame_input *in, int frame) {
    fixture_pose(in);
    const mfp_fixed dz = frame * (ONE * 3 / 100);
    in->root_position.z += dz;
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        mfp_limb_pose *p = &in->limbs[l];
        p->foot_position.z += dz, p->knee_position.z += dz, p->hip_position.z += dz;
    }
}

void fixture_blank_output(mfp_frame_output *o) {
    memset(o, 0xA5, sizeof *o);
    o->struct_size = sizeof *o;
}

mfp_character *fixture_new_character(mfp_context *ctx, int limbs) {
    mfp_limb_def defs[FIXTURE_LIMBS];
    for (int i = 0; i < limbs; ++i) fixture_limb_def(&defs[i], kFixtureLimbs[i]);
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.limbs = defs;
    def.limb_count = limbs;
    mfp_character *ch = NULL;
    mfp_character_create(ctx, &def, &ch);
    return ch;
}

void fixture_open(fixture *f) {
    memset(f, 0, sizeof *f);
    f->allocator = counting_allocator_make(&f->memory);
    f->fail_code = 1;
    const mfp_vec3 origin = {0, 0, 0}, up = {0, ONE, 0};
    f->setup_failures += mfp_ground_create(&f->allocator, &f->ground) != MFP_OK;
    f->setup_failures += mfp_ground_add_plane(f->ground, origin, up, 0) != MFP_OK;

    mfp_context_def cdef;
    mfp_context_def_default(&cdef);
    cdef.raycast = fixture_raycast;
    cdef.raycast_user = f;
    cdef.allocator = &f->allocator;
    f->setup_failures += mfp_context_create(&cdef, &f->ctx) != MFP_OK;
    f->ch = fixture_new_character(f->ctx, FIXTURE_LIMBS);
    f->other = fixture_new_character(f->ctx, 1);
    f->setup_failures += !f->ch + !f->other;

    /* Stepped into its plants, then history that differs from every default, so that a failed
       call which resets something shows: plant blend weights part way, the right foot switched
       off (and fading), a layer mask. */
    fixture_pose(&f->in);
    fixture_blank_output(&f->out);
    for (int frame = 0; frame < 22; ++frame) {
        if (frame == 20) {
            f->setup_failures += mfp_set_plant_blend_weight(f->ch, MFP_LIMB_LEFT_FOOT, ONE / 2) != MFP_OK;
            f->setup_failures += mfp_set_plant_blend_weight(f->ch, MFP_LIMB_RIGHT_HAND, ONE / 4) != MFP_OK;
            f->setup_failures += mfp_set_limb_active(f->ch, MFP_LIMB_RIGHT_FOOT, 0) != MFP_OK;
            f->setup_failures += mfp_set_layer_mask(f->ch, 0x00FF00F3u) != MFP_OK;
        }
        f->setup_failures += mfp_step(f->ch, &f->in, &f->out) != MFP_OK;
    }
    fixture_blank_output(&f->out);
    fixture_blank_output(&f->extra_out);
    for (int i = 0; i < 2; ++i) fixture_pose(&f->inputs[i]), fixture_blank_output(&f->outputs[i]);
    f->setup_failures += mfp_save_state(f->ch, f->state, sizeof f->state, &f->state_size) != MFP_OK;
    f->created = CONTRACT_SENTINEL;
    f->converted = CONTRACT_FIXED_SENTINEL;
}

const char *fixture_close(fixture *f) {
    mfp_context_destroy(f->ctx);
    mfp_ground_destroy(f->ground);
    const char *problem = counting_allocator_problem(&f->memory);
    counting_allocator_release(&f->memory);
    return problem;
}

static void read_back(const mfp_character *ch, readback *r) {
    for (int id = 0; id < MFP_LIMB_COUNT; ++id) {
        mfp_limb_def_default(&r->limb[id], id);
        r->limb_status[id] = mfp_get_limb_def(ch, id, &r->limb[id]);
        r->active_status[id] = mfp_is_limb_active(ch, id, &r->active[id]);
        r->weight_status[id] = mfp_get_plant_blend_weight(ch, id, &r->weight[id]);
    }
    mfp_pelvis_def_default(&r->pelvis);
    r->pelvis_status = mfp_get_pelvis_def(ch, &r->pelvis);
    r->mask_status = mfp_get_layer_mask(ch, &r->mask);
    r->rays_status = mfp_get_debug_rays(ch, r->rays, 6 * MFP_LIMB_COUNT, &r->ray_count);
}

void take_snapshot(const fixture *f, snapshot *s) {
    memset(s, 0, sizeof *s);
    mfp_state_hash(f->ch, &s->hash_ch);
    mfp_state_hash(f->other, &s->hash_other);
    mfp_save_state(f->ch, s->state, sizeof s->state, &s->state_size);
    read_back(f->ch, &s->getters);
    if (f->extra) mfp_state_hash(f->extra, &s->hash_extra), read_back(f->extra, &s->extra_getters);
    /* Four rays down at x = -3..3: what the ground holds, seen through its own caster. */
    mfp_ray rays[4];
    memset(rays, 0, sizeof rays);
    for (int i = 0; i < 4; ++i) {
        rays[i].origin.x = (i * 2 - 3) * ONE, rays[i].origin.y = 10 * ONE;
        rays[i].direction.y = -ONE;
        rays[i].max_distance = 20 * ONE;
        rays[i].layer_mask = 0xFFFFFFFFu;
    }
    mfp_ground_raycast(rays, s->probe, 4, f->ground);
    s->out = f->out;
    s->outputs[0] = f->outputs[0], s->outputs[1] = f->outputs[1], s->extra_out = f->extra_out;
    s->created = f->created;
    s->converted = f->converted;
    s->argument_written = f->argument_written;
    s->ray_calls = f->ray_calls;
    s->live_blocks = f->memory.live_blocks;
    s->live_bytes = f->memory.live_bytes;
    s->bad_frees = f->memory.bad_frees;
}

const char *snapshot_difference(const snapshot *a, const snapshot *b) {
    if (a->hash_ch != b->hash_ch || a->state_size != b->state_size || memcmp(a->state, b->state, a->state_size))
        return "the character's state";
    if (a->hash_other != b->hash_other) return "the other character's state";
    if (memcmp(&a->getters, &b->getters, sizeof a->getters)) return "what the character's getters read";
    if (a->hash_extra != b->hash_extra || memcmp(&a->extra_getters, &b->extra_getters, sizeof a->extra_getters))
        return "the added character's state or getters";
    if (memcmp(a->probe, b->probe, sizeof a->probe)) return "the ground";
    if (memcmp(&a->out, &b->out, sizeof a->out) || memcmp(a->outputs, b->outputs, sizeof a->outputs) ||
        memcmp(&a->extra_out, &b->extra_out, sizeof a->extra_out))
        return "an output";
    if (a->created != b->created || a->converted != b->converted || a->argument_written != b->argument_written)
        return "an out-parameter or an argument";
    if (a->ray_calls != b->ray_calls) return "how often the raycast callback was called";
    if (a->live_blocks != b->live_blocks || a->live_bytes != b->live_bytes || a->bad_frees != b->bad_frees)
        return "the memory held";
    return NULL;
}

const char *fixtures_step_alike(fixture *f, fixture *twin) {
    f->rays = twin->rays = RAYS_GROUND;
    mfp_character *const mine[2] = {f->ch, f->other}, *const theirs[2] = {twin->ch, twin->other};
    for (int frame = 1; frame <= 4; ++frame) {
        mfp_frame_input in[2];
        mfp_frame_output a[2], b[2];
        for (int i = 0; i < 2; ++i) fixture_pose_moved(&in[i], frame), fixture_blank_output(&a[i]), b[i] = a[i];
        if (mfp_step_many(f->ctx, mine, in, a, 2) != MFP_OK || mfp_step_many(twin->ctx, theirs, in, b, 2) != MFP_OK)
            return "a step afterwards failed";
        if (memcmp(a, b, sizeof a)) return "the outputs of the steps afterwards";
        snapshot x, y;
        take_snapshot(f, &x), take_snapshot(twin, &y);
        const char *differs = snapshot_difference(&x, &y);
        if (differs) return differs;
    }
    return NULL;
}

const char *fixture_steps_like_a_twin(fixture *f) {
    fixture twin;
    fixture_open(&twin);
    const char *differs = fixtures_step_alike(f, &twin);
    const char *problem = fixture_close(&twin);
    return differs ? differs : problem;
}

#include "contract_fixture.h"

#include <string.h>

/* Hostile hits: each ray gets a different contradiction (the kinds mfp_hit's
   documentation lists), cycling. */
static void hostile_hit(const mfp_ray *r, mfp_hit *h, int kind) {
    memset(h, 0, sizeof *h);
    h->hit = 1;
    h->distance = r->max_distance / 2;
    h->point.x = r->origin.x, h->point.y = r->origin.y - h->distance, h->point.z = r->origin.z;
    h->normal.y = MFP_FIXED_ONE;
    switch (kind % 6) {
        case 0: h->hit = 7; break;                                 /* not 0 or 1 */
        case 1: h->distance = -MFP_FIXED_ONE; break;               /* behind the origin */
        case 2: h->distance = r->max_distance + MFP_FIXED_ONE; break; /* past the end */
        case 3: h->point.x += MFP_FIXED_ONE; break;                /* off the ray */
        case 4: h->normal.y = 0; break;                            /* zero normal */
        default: h->normal.y = -MFP_FIXED_ONE; break;              /* facing away */
    }
}

static int32_t fixture_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    fixture *f = (fixture *)user;
    switch (f->rays) {
        case RAYS_GROUND: return mfp_ground_raycast(rays, hits, count, f->ground);
        case RAYS_MISS: memset(hits, 0, sizeof *hits * (size_t)count); return 0;
        case RAYS_HOSTILE:
            for (int32_t i = 0; i < count; ++i) hostile_hit(&rays[i], &hits[i], (int)i);
            return 0;
        default: return 1;
    }
}

void fixture_pose(mfp_frame_input *in) {
    memset(in, 0, sizeof *in);
    in->struct_size = sizeof *in;
    in->dt = MFP_FIXED_ONE / 60;
    in->root_position.y = MFP_FIXED_ONE;
    in->root_rotation.w = MFP_FIXED_ONE;
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        mfp_limb_pose *p = &in->limbs[l];
        const mfp_fixed x = (l & 1 ? 1 : -1) * MFP_FIXED_ONE / 10;
        p->foot_position.x = x, p->foot_position.y = MFP_FIXED_ONE / 12;
        p->foot_rotation.w = MFP_FIXED_ONE;
        p->knee_position.x = x, p->knee_position.y = MFP_FIXED_ONE / 2, p->knee_position.z = MFP_FIXED_ONE / 20;
        p->hip_position.x = x, p->hip_position.y = MFP_FIXED_ONE * 19 / 20;
    }
}

static void clear_output(mfp_frame_output *o) {
    memset(o, 0, sizeof *o);
    o->struct_size = sizeof *o;
}

void fixture_open(fixture *f) {
    memset(f, 0, sizeof *f);
    const mfp_vec3 origin = {0, 0, 0}, up = {0, MFP_FIXED_ONE, 0};
    mfp_ground_create(NULL, &f->ground);
    mfp_ground_add_plane(f->ground, origin, up, 0);

    mfp_context_def cdef;
    mfp_context_def_default(&cdef);
    cdef.raycast = fixture_raycast;
    cdef.raycast_user = f;
    mfp_context_create(&cdef, &f->ctx);

    mfp_limb_def limbs[2];
    mfp_limb_def_default(&limbs[0], MFP_LIMB_LEFT_FOOT);
    mfp_limb_def_default(&limbs[1], MFP_LIMB_RIGHT_FOOT);
    limbs[0].debug_rays = 1;
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.limbs = limbs;
    def.limb_count = 2;
    mfp_character_create(f->ctx, &def, &f->ch);
    def.limb_count = 1;
    mfp_character_create(f->ctx, &def, &f->other);

    fixture_pose(&f->in);
    clear_output(&f->out);
    for (int frame = 0; frame < 20; ++frame) mfp_step(f->ch, &f->in, &f->out);
    for (int i = 0; i < 2; ++i) fixture_pose(&f->inputs[i]), clear_output(&f->outputs[i]);
    mfp_save_state(f->ch, f->state, sizeof f->state, &f->state_size);
    f->created = CONTRACT_SENTINEL;
    f->converted = CONTRACT_FIXED_SENTINEL;
}

void fixture_close(fixture *f) {
    mfp_context_destroy(f->ctx);
    mfp_ground_destroy(f->ground);
}

void take_snapshot(const fixture *f, snapshot *s) {
    memset(s, 0, sizeof *s);
    mfp_state_hash(f->ch, &s->hash_ch);
    mfp_state_hash(f->other, &s->hash_other);
    mfp_save_state(f->ch, s->state, sizeof s->state, &s->state_size);
    mfp_get_debug_rays(f->ch, NULL, 0, &s->debug_rays);
    /* Four rays down at x = -3..3: what the ground holds, seen through its own caster. */
    mfp_ray rays[4];
    memset(rays, 0, sizeof rays);
    for (int i = 0; i < 4; ++i) {
        rays[i].origin.x = (i * 2 - 3) * MFP_FIXED_ONE, rays[i].origin.y = 10 * MFP_FIXED_ONE;
        rays[i].direction.y = -MFP_FIXED_ONE;
        rays[i].max_distance = 20 * MFP_FIXED_ONE;
        rays[i].layer_mask = 0xFFFFFFFFu;
    }
    mfp_ground_raycast(rays, s->probe, 4, f->ground);
    s->out = f->out;
    s->outputs[0] = f->outputs[0], s->outputs[1] = f->outputs[1];
    s->created = f->created;
    s->converted = f->converted;
    s->output_written = f->output_written;
}

const char *snapshot_difference(const snapshot *a, const snapshot *b) {
    if (a->hash_ch != b->hash_ch || a->state_size != b->state_size || memcmp(a->state, b->state, a->state_size))
        return "the character's state";
    if (a->hash_other != b->hash_other) return "the other character's state";
    if (a->debug_rays != b->debug_rays) return "the debug rays";
    if (memcmp(a->probe, b->probe, sizeof a->probe)) return "the ground";
    if (memcmp(&a->out, &b->out, sizeof a->out) || memcmp(a->outputs, b->outputs, sizeof a->outputs))
        return "an output";
    if (a->created != b->created || a->converted != b->converted) return "an out-parameter";
    if (a->output_written != b->output_written) return "the solver's output";
    return NULL;
}

/* The golden-trace format (tools/trace/TRACE_FORMAT.md): little-endian
   encoding and decoding of the values a trace holds, shared by the recorder
   and the replayer so both hash outputs the same way. Plain C99 on the C ABI
   only, with header-only xxHash. */
#ifndef MFP_TRACE_IO_H
#define MFP_TRACE_IO_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define XXH_INLINE_ALL
#include <xxhash.h>

#include "mfp.h"

#define TRACE_MAGIC 0x5450464Du /* "MFPT" in file order */
#define TRACE_VERSION 2 /* 2.0's ray, hit, definition and output layouts; version 1 was mfp 1.x's */

/* Run-time calls a frame may make before stepping. */
enum trace_op {
    TRACE_OP_SET_LIMB_ACTIVE = 1,  /* i32 limb, i32 active */
    TRACE_OP_SET_LAYER_MASK = 2,   /* u32 mask */
    TRACE_OP_ENABLE_PLANT = 3,     /* i32 limb, fx speed */
    TRACE_OP_DISABLE_PLANT = 4,    /* i32 limb, fx speed */
    TRACE_OP_SET_PLANT_BLEND = 5,  /* i32 limb, fx weight */
    TRACE_OP_SET_LIMB_DEF = 6,     /* limb def */
    TRACE_OP_SET_PELVIS_DEF = 7,   /* pelvis def */
    TRACE_OP_SAVE_STATE = 8,       /* into the character's one slot */
    TRACE_OP_LOAD_STATE = 9        /* from it */
};

/* How a frame steps: every character with mfp_step in order, or all of
   them with one mfp_step_many. */
enum trace_mode { TRACE_STEP_EACH = 0, TRACE_STEP_MANY = 1 };

/* A hit: all zero (a plain miss), canonical (hit 1 with the point
   origin + direction * distance, rounded per component as below), or raw
   (every field as given, for hostile callbacks). */
enum trace_hit_kind { TRACE_HIT_MISS = 0, TRACE_HIT_CANONICAL = 1, TRACE_HIT_RAW = 2 };

/* ------------------------------------------------------------- writing */

typedef struct trace_out {
    uint8_t *data;
    size_t size, capacity;
    int failed; /* out of memory */
} trace_out;

static inline void trace_put(trace_out *o, uint64_t v, int bytes) {
    if (o->size + (size_t)bytes > o->capacity) {
        size_t cap = o->capacity ? o->capacity * 2 : 4096;
        uint8_t *p = (uint8_t *)realloc(o->data, cap);
        if (!p) {
            o->failed = 1;
            return;
        }
        o->data = p, o->capacity = cap;
    }
    for (int i = 0; i < bytes; ++i) o->data[o->size++] = (uint8_t)(v >> (8 * i));
}
static inline void trace_u8(trace_out *o, uint32_t v) { trace_put(o, v, 1); }
static inline void trace_u16(trace_out *o, uint32_t v) { trace_put(o, v, 2); }
static inline void trace_u32(trace_out *o, uint32_t v) { trace_put(o, v, 4); }
static inline void trace_u64(trace_out *o, uint64_t v) { trace_put(o, v, 8); }
static inline void trace_i32(trace_out *o, int32_t v) { trace_put(o, (uint32_t)v, 4); }
static inline void trace_vec(trace_out *o, mfp_vec3 v) { trace_i32(o, v.x), trace_i32(o, v.y), trace_i32(o, v.z); }
static inline void trace_quat(trace_out *o, mfp_quat q) {
    trace_i32(o, q.x), trace_i32(o, q.y), trace_i32(o, q.z), trace_i32(o, q.w);
}

/* ------------------------------------------------------------- reading */

typedef struct trace_in {
    const uint8_t *data;
    size_t size, pos;
    int failed; /* ran past the end */
} trace_in;

static inline uint64_t trace_get(trace_in *in, int bytes) {
    if (in->failed || in->size - in->pos < (size_t)bytes) {
        in->failed = 1;
        return 0;
    }
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= (uint64_t)in->data[in->pos + i] << (8 * i);
    in->pos += (size_t)bytes;
    return v;
}
static inline uint32_t trace_get_u8(trace_in *in) { return (uint32_t)trace_get(in, 1); }
static inline uint32_t trace_get_u16(trace_in *in) { return (uint32_t)trace_get(in, 2); }
static inline uint32_t trace_get_u32(trace_in *in) { return (uint32_t)trace_get(in, 4); }
static inline uint64_t trace_get_u64(trace_in *in) { return trace_get(in, 8); }
static inline int32_t trace_get_i32(trace_in *in) { return (int32_t)(uint32_t)trace_get(in, 4); }
static inline mfp_vec3 trace_get_vec(trace_in *in) {
    mfp_vec3 v;
    v.x = trace_get_i32(in), v.y = trace_get_i32(in), v.z = trace_get_i32(in);
    return v;
}
static inline mfp_quat trace_get_quat(trace_in *in) {
    mfp_quat q;
    q.x = trace_get_i32(in), q.y = trace_get_i32(in), q.z = trace_get_i32(in), q.w = trace_get_i32(in);
    return q;
}

/* Takes the file's trailing checksum (XXH64 of every byte before it) off
   in; false when the file is too short or the checksum does not match. */
static inline int trace_strip_checksum(trace_in *in) {
    if (in->size < 8) return 0;
    trace_in tail = {in->data + in->size - 8, 8, 0, 0};
    if (trace_get_u64(&tail) != XXH64(in->data, in->size - 8, 0)) return 0;
    in->size -= 8;
    return 1;
}

/* Reads the header. NULL when it is a version-2 header; otherwise why a
   version-2 reader refuses the file (*version says which version it is, 0
   when it is no trace at all). */
static inline const char *trace_get_header(trace_in *in, uint32_t *version, uint32_t *characters, uint32_t *frames) {
    const uint32_t magic = trace_get_u32(in);
    *version = trace_get_u16(in);
    const uint32_t reserved = trace_get_u16(in);
    *characters = trace_get_u32(in), *frames = trace_get_u32(in);
    if (in->failed || magic != TRACE_MAGIC || reserved != 0) return *version = 0, "not a trace (bad magic or header)";
    if (*version == 1)
        return "a version 1 trace (mfp 1.x's ray, hit, definition and output layouts): this reader takes "
               "version 2 only; convert it with mfp-trace-upgrade";
    if (*version != TRACE_VERSION) return "not a version 2 trace";
    return NULL;
}

/* --------------------------------------------- definitions, both ways */

/* Every field of an mfp_limb_def after struct_size, in struct order, as i32:
   the same list serves both directions. Version 1 stored the 1.x fields only;
   version 2 appends 2.0's six. */
#define TRACE_LIMB_DEF_FIELDS(X, d) TRACE_LIMB_DEF_FIELDS_1X(X, d) TRACE_LIMB_DEF_FIELDS_2_0(X, d)
#define TRACE_LIMB_DEF_FIELDS_2_0(X, d)                                                                   \
    X((d)->foot_radius) X((d)->height_smoothing_time) X((d)->rotation_smoothing_time)                     \
    X((d)->sole_on_slope) X((d)->disable_plant_speed) X((d)->transition_curve)
#define TRACE_LIMB_DEF_FIELDS_1X(X, d)                                                                    \
    X((d)->limb) X((d)->plant_foot) X((d)->disable_plant_distance) X((d)->disable_plant_angle)           \
    X((d)->forward.x) X((d)->forward.y) X((d)->forward.z) X((d)->up.x) X((d)->up.y) X((d)->up.z)         \
    X((d)->ik_hint_offset.x) X((d)->ik_hint_offset.y) X((d)->ik_hint_offset.z)                           \
    X((d)->foot_offset_distance) X((d)->foot_length) X((d)->foot_half_width) X((d)->foot_height)         \
    X((d)->foot_rotation_limit) X((d)->transition_time) X((d)->extra_ray_distance)                       \
    X((d)->auto_extra_ray_distance) X((d)->foot_ground_threshold) X((d)->extra_ray_distance_min)         \
    X((d)->extra_ray_distance_max) X((d)->debug_rays) X((d)->solve_leg) X((d)->leg_soften)
/* The same for an mfp_pelvis_def: 1.x's five, then 2.0's five. */
#define TRACE_PELVIS_DEF_FIELDS(X, d) TRACE_PELVIS_DEF_FIELDS_1X(X, d) TRACE_PELVIS_DEF_FIELDS_2_0(X, d)
#define TRACE_PELVIS_DEF_FIELDS_1X(X, d) \
    X((d)->adjust_vertically) X((d)->damp) X((d)->max_leg_length) X((d)->min_leg_length) X((d)->adjust_speed)
#define TRACE_PELVIS_DEF_FIELDS_2_0(X, d) \
    X((d)->max_offset) X((d)->damp_time) X((d)->align_body) X((d)->align_speed) X((d)->align_limit)

#define TRACE_PUT_FIELD(f) trace_i32(o, (int32_t)(f));
#define TRACE_GET_FIELD(f) (f) = trace_get_i32(in);

static inline void trace_limb_def(trace_out *o, const mfp_limb_def *d) { TRACE_LIMB_DEF_FIELDS(TRACE_PUT_FIELD, d) }
static inline void trace_get_limb_def(trace_in *in, mfp_limb_def *d) {
    mfp_limb_def_default(d, 0);
    TRACE_LIMB_DEF_FIELDS(TRACE_GET_FIELD, d)
}
static inline void trace_pelvis_def(trace_out *o, const mfp_pelvis_def *d) { TRACE_PELVIS_DEF_FIELDS(TRACE_PUT_FIELD, d) }
static inline void trace_get_pelvis_def(trace_in *in, mfp_pelvis_def *d) {
    mfp_pelvis_def_default(d);
    TRACE_PELVIS_DEF_FIELDS(TRACE_GET_FIELD, d)
}

/* How one version stores the definitions: a reader of each, in its layout. */
typedef struct trace_def_layout {
    void (*get_limb_def)(trace_in *in, mfp_limb_def *d);
    void (*get_pelvis_def)(trace_in *in, mfp_pelvis_def *d);
} trace_def_layout;
static const trace_def_layout trace_layout_2 = {trace_get_limb_def, trace_get_pelvis_def};

/* ---------------------------------------------------------- characters */

/* A recorded character, decoded: its definition's parts, and a bit per limb
   id it has (what trace_get_frame_input needs). */
typedef struct trace_character {
    uint32_t layer_mask;
    mfp_pelvis_def pelvis;
    int32_t limb_count;
    mfp_limb_def limbs[MFP_LIMB_COUNT];
    uint32_t limbs_present;
} trace_character;

/* False for a limb count outside 1..4 (or a truncated trace). The
   definitions are read in layout (a version's). */
static inline int trace_get_character_with(trace_in *in, trace_character *c, const trace_def_layout *layout) {
    memset(c, 0, sizeof *c);
    c->layer_mask = trace_get_u32(in);
    layout->get_pelvis_def(in, &c->pelvis);
    c->limb_count = (int32_t)trace_get_u8(in);
    if (c->limb_count < 1 || c->limb_count > MFP_LIMB_COUNT) return 0;
    for (int l = 0; l < c->limb_count; ++l) {
        layout->get_limb_def(in, &c->limbs[l]);
        c->limbs_present |= 1u << (c->limbs[l].limb & 3);
    }
    return !in->failed;
}
static inline int trace_get_character(trace_in *in, trace_character *c) {
    return trace_get_character_with(in, c, &trace_layout_2);
}

/* The mfp_character_def of a decoded character; it points into *c. */
static inline mfp_character_def trace_character_def(const trace_character *c) {
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.layer_mask = c->layer_mask;
    def.pelvis = &c->pelvis;
    def.limb_count = c->limb_count;
    def.limbs = c->limbs;
    return def;
}

/* ----------------------------------------------------- run-time calls */

/* One recorded run-time call, decoded; the arguments its op does not take
   stay zero. */
typedef struct trace_call {
    uint32_t op;        /* TRACE_OP_* */
    uint32_t character; /* index in the trace */
    int32_t limb, value; /* value: the flag, mask, speed or weight */
    mfp_limb_def limb_def;
    mfp_pelvis_def pelvis_def;
} trace_call;

/* False for an unknown op (the call's arguments cannot be skipped then). A
   definition is read in layout (a version's). */
static inline int trace_get_call_with(trace_in *in, trace_call *c, const trace_def_layout *layout) {
    memset(c, 0, sizeof *c);
    c->op = trace_get_u8(in), c->character = trace_get_u8(in);
    switch (c->op) {
        case TRACE_OP_SET_LIMB_ACTIVE:
        case TRACE_OP_ENABLE_PLANT:
        case TRACE_OP_DISABLE_PLANT:
        case TRACE_OP_SET_PLANT_BLEND: c->limb = trace_get_i32(in), c->value = trace_get_i32(in); return 1;
        case TRACE_OP_SET_LAYER_MASK: c->value = trace_get_i32(in); return 1;
        case TRACE_OP_SET_LIMB_DEF: layout->get_limb_def(in, &c->limb_def); return 1;
        case TRACE_OP_SET_PELVIS_DEF: layout->get_pelvis_def(in, &c->pelvis_def); return 1;
        case TRACE_OP_SAVE_STATE:
        case TRACE_OP_LOAD_STATE: return 1;
        default: return 0;
    }
}
static inline int trace_get_call(trace_in *in, trace_call *c) { return trace_get_call_with(in, c, &trace_layout_2); }

/* Makes the call on the library's character; save and load use its one
   state slot. */
static inline mfp_status trace_apply_call(const trace_call *c, mfp_character *ch, uint8_t *slot, size_t *slot_size) {
    switch (c->op) {
        case TRACE_OP_SET_LIMB_ACTIVE: return mfp_set_limb_active(ch, c->limb, c->value);
        case TRACE_OP_ENABLE_PLANT: return mfp_enable_plant(ch, c->limb, c->value);
        case TRACE_OP_DISABLE_PLANT: return mfp_disable_plant(ch, c->limb, c->value);
        case TRACE_OP_SET_PLANT_BLEND: return mfp_set_plant_blend_weight(ch, c->limb, c->value);
        case TRACE_OP_SET_LAYER_MASK: return mfp_set_layer_mask(ch, (uint32_t)c->value);
        case TRACE_OP_SET_LIMB_DEF: return mfp_set_limb_def(ch, &c->limb_def);
        case TRACE_OP_SET_PELVIS_DEF: return mfp_set_pelvis_def(ch, &c->pelvis_def);
        case TRACE_OP_SAVE_STATE: return mfp_save_state(ch, slot, MFP_STATE_MAX_SIZE, slot_size);
        case TRACE_OP_LOAD_STATE: return mfp_load_state(ch, slot, *slot_size);
        default: return MFP_ERR_INVALID_ARG;
    }
}

/* ------------------------------------------------- frame inputs and hits */

/* dt, root, then each present limb's pose (limbs_present: bit per limb id). */
static inline void trace_frame_input(trace_out *o, const mfp_frame_input *f, uint32_t limbs_present) {
    trace_i32(o, f->dt);
    trace_vec(o, f->root_position);
    trace_quat(o, f->root_rotation);
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        if (!(limbs_present >> l & 1)) continue;
        trace_vec(o, f->limbs[l].foot_position);
        trace_quat(o, f->limbs[l].foot_rotation);
        trace_vec(o, f->limbs[l].knee_position);
        trace_vec(o, f->limbs[l].hip_position);
    }
}
static inline void trace_get_frame_input(trace_in *in, mfp_frame_input *f, uint32_t limbs_present) {
    memset(f, 0, sizeof *f);
    f->struct_size = sizeof *f;
    f->dt = trace_get_i32(in);
    f->root_position = trace_get_vec(in);
    f->root_rotation = trace_get_quat(in);
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        if (!(limbs_present >> l & 1)) continue;
        f->limbs[l].foot_position = trace_get_vec(in);
        f->limbs[l].foot_rotation = trace_get_quat(in);
        f->limbs[l].knee_position = trace_get_vec(in);
        f->limbs[l].hip_position = trace_get_vec(in);
    }
}

/* The canonical point of a hit at distance along a ray: per component,
   origin + direction * distance with the product rounded half away from zero
   (the fix16_mul rule) and the sum saturated. */
static inline mfp_vec3 trace_canonical_point(const mfp_ray *r, mfp_fixed distance) {
    const mfp_fixed o[3] = {r->origin.x, r->origin.y, r->origin.z};
    const mfp_fixed d[3] = {r->direction.x, r->direction.y, r->direction.z};
    mfp_fixed p[3];
    for (int i = 0; i < 3; ++i) {
        int64_t prod = (int64_t)d[i] * distance;
        int64_t rounded = prod >= 0 ? (prod + 32768) / 65536 : -((-prod + 32768) / 65536);
        int64_t s = (int64_t)o[i] + rounded;
        p[i] = s > INT32_MAX ? INT32_MAX : (s < INT32_MIN ? INT32_MIN : (mfp_fixed)s);
    }
    mfp_vec3 v = {p[0], p[1], p[2]};
    return v;
}

/* Canonical: a hit at the canonical point of a surface that does not move. */
static inline int trace_hit_is_canonical(const mfp_ray *r, const mfp_hit *h) {
    mfp_vec3 p = trace_canonical_point(r, h->distance);
    const mfp_vec3 v = h->surface_velocity;
    return h->hit == 1 && p.x == h->point.x && p.y == h->point.y && p.z == h->point.z && !v.x && !v.y && !v.z;
}

static inline void trace_hit(trace_out *o, const mfp_ray *r, const mfp_hit *h) {
    mfp_hit zero;
    memset(&zero, 0, sizeof zero);
    if (memcmp(h, &zero, sizeof zero) == 0) {
        trace_u8(o, TRACE_HIT_MISS);
    } else if (trace_hit_is_canonical(r, h)) {
        trace_u8(o, TRACE_HIT_CANONICAL);
        trace_i32(o, h->distance);
        trace_vec(o, h->normal);
    } else {
        trace_u8(o, TRACE_HIT_RAW);
        trace_i32(o, h->hit);
        trace_i32(o, h->distance);
        trace_vec(o, h->point);
        trace_vec(o, h->normal);
        trace_vec(o, h->surface_velocity);
    }
}
/* False for an unknown kind. A raw hit has a surface velocity from version 2
   on (with_velocity); every other hit's is 0. */
static inline int trace_get_hit_with(trace_in *in, const mfp_ray *r, mfp_hit *h, int with_velocity) {
    memset(h, 0, sizeof *h);
    switch (trace_get_u8(in)) {
        case TRACE_HIT_MISS: return 1;
        case TRACE_HIT_CANONICAL:
            h->hit = 1;
            h->distance = trace_get_i32(in);
            h->point = trace_canonical_point(r, h->distance);
            h->normal = trace_get_vec(in);
            return 1;
        case TRACE_HIT_RAW:
            h->hit = trace_get_i32(in);
            h->distance = trace_get_i32(in);
            h->point = trace_get_vec(in);
            h->normal = trace_get_vec(in);
            if (with_velocity) h->surface_velocity = trace_get_vec(in);
            return 1;
        default: return 0;
    }
}
static inline int trace_get_hit(trace_in *in, const mfp_ray *r, mfp_hit *h) { return trace_get_hit_with(in, r, h, 1); }

/* ----------------------------------------------------------- hashing */

/* XXH64 of every field of the rays, little-endian, in order; radius (2.0's)
   only with_radius (version 2 on). */
static inline uint64_t trace_rays_hash_with(const mfp_ray *rays, int32_t count, int with_radius) {
    trace_out o = {0, 0, 0, 0};
    for (int32_t i = 0; i < count; ++i) {
        const mfp_ray *r = &rays[i];
        trace_vec(&o, r->origin);
        trace_vec(&o, r->direction);
        trace_i32(&o, r->max_distance);
        if (with_radius) trace_i32(&o, r->radius);
        trace_u32(&o, r->layer_mask);
        trace_i32(&o, r->character), trace_i32(&o, r->limb), trace_i32(&o, r->kind), trace_i32(&o, r->from_plant);
    }
    uint64_t h = XXH64(o.data, o.size, 0);
    free(o.data);
    return h;
}
static inline uint64_t trace_rays_hash(const mfp_ray *rays, int32_t count) { return trace_rays_hash_with(rays, count, 1); }

/* XXH64 of every field of a frame output after struct_size, little-endian, in
   order; body_rotation (2.0's, after the limbs) only with_body (version 2 on). */
static inline uint64_t trace_output_hash_with(const mfp_frame_output *f, int with_body) {
    trace_out o = {0, 0, 0, 0};
    trace_vec(&o, f->pelvis_offset);
    for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
        const mfp_limb_output *x = &f->limbs[l];
        trace_vec(&o, x->ik_position);
        trace_quat(&o, x->ik_rotation);
        trace_vec(&o, x->hint_position);
        trace_i32(&o, x->ik_weight);
        trace_i32(&o, x->plant_weight);
        trace_i32(&o, x->flags);
        trace_vec(&o, x->contact_point);
        trace_vec(&o, x->contact_normal);
        trace_quat(&o, x->thigh_rotation);
        trace_quat(&o, x->calf_rotation);
        trace_vec(&o, x->knee_solved);
    }
    if (with_body) trace_quat(&o, f->body_rotation);
    uint64_t h = XXH64(o.data, o.size, 0);
    free(o.data);
    return h;
}
static inline uint64_t trace_output_hash(const mfp_frame_output *f) { return trace_output_hash_with(f, 1); }

#endif

/*
 * An engine frame with mfp, in C: the worked example of docs/INTEGRATION.md.
 *
 * A toy engine holds its skeleton as world-space joints (root, pelvis, and per leg the hip,
 * knee, ankle and toe) and answers ray queries with its own physics: the tops of a floor, of a
 * 10 cm step and of a crate lid on a layer the feet must ignore. The character stands at the
 * step's edge, left foot on the step, right foot over the floor, in an idle pose authored for
 * flat ground at the step's height. Each frame: sample the animation, hand mfp the pose, step,
 * then apply the outputs (the pelvis first, then each leg from the thigh down). After a second
 * it prints where the feet went (tests/check-engine-frame.sh holds that to the geometry), then
 * rolls back half a second and replays it, as a rollback client would.
 */
#include <stdio.h>
#include <string.h>

#include <mfp.h>

/* ------------------------------------------------------------ the engine's own maths */

typedef struct {
    float x, y, z;
} vec3f;

typedef struct { /* q * v * conj(q) rotates v, as mfp_quat */
    float x, y, z, w;
} quatf;

static vec3f vec(float x, float y, float z) {
    vec3f v = {x, y, z};
    return v;
}
static vec3f add(vec3f a, vec3f b) { return vec(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec3f sub(vec3f a, vec3f b) { return vec(a.x - b.x, a.y - b.y, a.z - b.z); }
static vec3f scale(vec3f a, float s) { return vec(a.x * s, a.y * s, a.z * s); }
static vec3f cross(vec3f a, vec3f b) {
    return vec(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

static quatf quat_mul(quatf a, quatf b) {
    quatf r = {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
               a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
    return r;
}
static quatf quat_inverse(quatf q) { /* of a unit quaternion */
    quatf r = {-q.x, -q.y, -q.z, q.w};
    return r;
}
static vec3f rotate(quatf q, vec3f v) {
    const vec3f u = vec(q.x, q.y, q.z), t = scale(cross(u, v), 2.0f);
    return add(add(v, scale(t, q.w)), cross(u, t));
}

/* Engine floats to mfp's Q16.16 and back: exact, bit for bit, on every platform. */
static mfp_vec3 to_mfp(vec3f v) {
    mfp_vec3 r = {mfp_fixed_from_float(v.x), mfp_fixed_from_float(v.y), mfp_fixed_from_float(v.z)};
    return r;
}
static mfp_quat to_mfp_quat(quatf q) {
    mfp_quat r = {mfp_fixed_from_float(q.x), mfp_fixed_from_float(q.y), mfp_fixed_from_float(q.z),
                  mfp_fixed_from_float(q.w)};
    return r;
}
static vec3f from_mfp(mfp_vec3 v) {
    return vec(mfp_fixed_to_float(v.x), mfp_fixed_to_float(v.y), mfp_fixed_to_float(v.z));
}
static quatf from_mfp_quat(mfp_quat q) {
    quatf r = {mfp_fixed_to_float(q.x), mfp_fixed_to_float(q.y), mfp_fixed_to_float(q.z), mfp_fixed_to_float(q.w)};
    return r;
}

/* ------------------------------------------------------------ the engine's physics */

#define LAYER_GROUND 0
#define LAYER_DEBRIS 3 /* loose props: feet must not stand on them */

typedef struct { /* a horizontal surface: the top of something */
    float min_x, max_x, min_z, max_z, y;
    int layer;
    vec3f velocity; /* m/s: a moving platform's; 0 for static things */
} surface;

static const surface world[] = {
    {0.0f, 2.0f, -2.0f, 2.0f, 0.0f, LAYER_GROUND, {0.0f, 0.0f, 0.0f}},   /* the floor, right of the step's edge at x = 0 */
    {-2.0f, 0.0f, -2.0f, 2.0f, 0.1f, LAYER_GROUND, {0.0f, 0.0f, 0.0f}},  /* the step, 10 cm up */
    {0.05f, 0.3f, -0.3f, 0.4f, 0.05f, LAYER_DEBRIS, {0.0f, 0.0f, 0.0f}}, /* a crate lid under the right foot */
};

static float clampf(float v, float lo, float hi) { return v < lo ? lo : v > hi ? hi : v; }
static float root(float v) { /* the square root of v >= 0 by Newton's method: no libm needed */
    float r = v > 1.0f ? v : 1.0f;
    for (int i = 0; i < 30; ++i) r = 0.5f * (r + v / r);
    return r;
}

/* The engine's sphere cast (a ray cast when radius is 0): the nearest surface within
   max_distance on a layer in layer_mask that a sphere of this radius, swept from origin along
   direction, touches. distance is how far the sphere's centre travelled, point the contact on
   the surface, normal from the contact toward the centre (facing the cast's origin), velocity
   the surface's. A sphere meets a top on its face or, centred past its rim, on the rim; exact
   for this engine's casts, which go straight down or up. */
typedef struct {
    float distance;
    vec3f point, normal, velocity;
} contact;

static int physics_cast(vec3f origin, vec3f direction, float max_distance, float radius, uint32_t layer_mask,
                        contact *c) {
    int found = 0;
    for (size_t i = 0; i < sizeof world / sizeof world[0]; ++i) {
        const surface *s = &world[i];
        if (!(layer_mask & (1u << s->layer)) || direction.y == 0.0f) continue;
        const float through = (s->y - origin.y) / direction.y; /* where the centre crosses the top's plane */
        const vec3f centre = add(origin, scale(direction, through));
        const vec3f nearest = vec(clampf(centre.x, s->min_x, s->max_x), s->y, clampf(centre.z, s->min_z, s->max_z));
        const float gap2 = (centre.x - nearest.x) * (centre.x - nearest.x) + (centre.z - nearest.z) * (centre.z - nearest.z);
        if (gap2 > radius * radius) continue; /* the sphere passes beside the top */
        const float lift = root(radius * radius - gap2); /* the centre's height off the top at contact */
        const float t = through - lift / (direction.y < 0.0f ? -direction.y : direction.y);
        if (t < 0.0f || t > max_distance || (found && t >= c->distance)) continue;
        found = 1;
        c->distance = t;
        c->point = nearest;
        c->normal = radius > 0.0f ? sub(add(origin, scale(direction, t)), nearest)
                                  : vec(0.0f, direction.y < 0.0f ? 1.0f : -1.0f, 0.0f);
        c->velocity = s->velocity;
    }
    return found;
}

/* excerpt: raycast */
/* mfp's raycast callback: every ray of the step in one call. Each ray goes to the engine's own
   query with the character's layer mask, as a sphere cast of the ray's radius (the limb's
   foot_radius; 0 is a plain ray cast); hits[i] must be written for every ray, a miss included. */
static int32_t raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user) {
    (void)user; /* the physics world, in a real engine */
    for (int32_t i = 0; i < count; ++i) {
        contact c;
        memset(&c, 0, sizeof c);
        memset(&hits[i], 0, sizeof hits[i]); /* hit = 0: a miss */
        if (!physics_cast(from_mfp(rays[i].origin), from_mfp(rays[i].direction), mfp_fixed_to_float(rays[i].max_distance),
                          mfp_fixed_to_float(rays[i].radius), rays[i].layer_mask, &c))
            continue;
        hits[i].hit = 1;
        hits[i].distance = mfp_fixed_from_float(c.distance); /* how far the sphere's centre went */
        hits[i].point = to_mfp(c.point);                     /* the contact, on the surface */
        hits[i].normal = to_mfp(c.normal);                   /* facing the ray's origin; any length */
        hits[i].surface_velocity = to_mfp(c.velocity);       /* the hit body's: a planted foot rides along */
    }
    return 0; /* non-zero fails the step (MFP_ERR_CALLBACK) and changes nothing */
}
/* excerpt end */

/* ------------------------------------------------------------ the engine's skeleton */

typedef struct {
    vec3f hip, knee, ankle, toe; /* world space */
    quatf foot_rotation;         /* the foot bone's world rotation */
} leg_pose;

typedef struct {
    vec3f root;
    quatf root_rotation;
    vec3f pelvis;
    leg_pose legs[2]; /* left (-x), right (+x) */
} skeleton;

static const int32_t limb_of_leg[2] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT};

/* The animation: an idle pose authored on flat ground at the root's height (the step's top):
   hips 0.95 m above it, ankles 0.1 m, knees bent a little forward (+z), toes 15 cm ahead. */
static void sample_animation(skeleton *s) {
    const quatf identity = {0.0f, 0.0f, 0.0f, 1.0f};
    s->root = vec(0.0f, 0.1f, 0.0f);
    s->root_rotation = identity;
    s->pelvis = vec(0.0f, 1.05f, 0.0f);
    for (int i = 0; i < 2; ++i) {
        const float x = i == 0 ? -0.1f : 0.1f;
        s->legs[i].hip = vec(x, 1.05f, 0.0f);
        s->legs[i].knee = vec(x, 0.62f, 0.06f);
        s->legs[i].ankle = vec(x, 0.2f, 0.0f);
        s->legs[i].toe = vec(x, 0.12f, 0.15f);
        s->legs[i].foot_rotation = identity;
    }
}

/* excerpt: pose */
/* The FK pose as animated this frame, world space: never the last frame's placed pose. */
static void fill_input(const skeleton *s, mfp_fixed dt, mfp_frame_input *in) {
    memset(in, 0, sizeof *in);
    in->struct_size = sizeof *in;
    in->dt = dt;
    in->root_position = to_mfp(s->root);
    in->root_rotation = to_mfp_quat(s->root_rotation);
    for (int i = 0; i < 2; ++i) {
        mfp_limb_pose *pose = &in->limbs[limb_of_leg[i]];
        pose->foot_position = to_mfp(s->legs[i].ankle); /* the ankle joint is "the foot" */
        pose->foot_rotation = to_mfp_quat(s->legs[i].foot_rotation);
        pose->knee_position = to_mfp(s->legs[i].knee);
        pose->hip_position = to_mfp(s->legs[i].hip); /* the hip joint: the thigh bone's origin */
    }
}
/* excerpt end */

/* excerpt: apply */
static void apply_outputs(const mfp_frame_output *out, skeleton *s) {
    /* 1. The pelvis: it carries the hips, and with them everything below. */
    const vec3f offset = from_mfp(out->pelvis_offset);
    s->pelvis = add(s->pelvis, offset);
    for (int i = 0; i < 2; ++i) {
        leg_pose *leg = &s->legs[i];
        leg->hip = add(leg->hip, offset);
        leg->knee = add(leg->knee, offset);
        leg->ankle = add(leg->ankle, offset);
        leg->toe = add(leg->toe, offset);
    }
    /* 2. Each leg from the top down. thigh_rotation and calf_rotation are world-space deltas,
       left-multiplied onto the FK bones' world rotations; ik_rotation is the foot's new world
       rotation, so its delta from the FK rotation turns the toe. */
    for (int i = 0; i < 2; ++i) {
        leg_pose *leg = &s->legs[i];
        const mfp_limb_output *o = &out->limbs[limb_of_leg[i]];
        const vec3f knee = add(leg->hip, rotate(from_mfp_quat(o->thigh_rotation), sub(leg->knee, leg->hip)));
        const vec3f ankle = add(knee, rotate(from_mfp_quat(o->calf_rotation), sub(leg->ankle, leg->knee)));
        const quatf foot = from_mfp_quat(o->ik_rotation);
        const quatf foot_delta = quat_mul(foot, quat_inverse(leg->foot_rotation));
        const vec3f toe = add(ankle, rotate(foot_delta, sub(leg->toe, leg->ankle)));
        leg->knee = knee;
        leg->ankle = ankle;
        leg->toe = toe;
        leg->foot_rotation = foot;
    }
}
/* excerpt end */

/* excerpt: frame */
/* One engine frame: animation, mfp, outputs. */
static mfp_status frame(mfp_character *ch, mfp_fixed dt, skeleton *s, mfp_frame_output *out) {
    mfp_frame_input in;
    sample_animation(s);
    fill_input(s, dt, &in);
    const mfp_status status = mfp_step(ch, &in, out);
    if (status == MFP_OK) apply_outputs(out, s); /* on failure nothing changed: show the animated pose */
    return status;
}
/* excerpt end */

/* excerpt: two_phases */
/* The same frame for an engine that batches its own queries (a job system, an ECS system): mfp
   hands out the rays, the engine casts them its own way, mfp takes the hits. The context needs no
   callback, and the results are those of mfp_step, bit for bit. */
#define MAX_RAYS (6 * MFP_LIMB_COUNT)
static mfp_status frame_in_two_phases(mfp_context *ctx, mfp_character *ch, mfp_fixed dt, skeleton *s,
                                      mfp_frame_output *out) {
    mfp_frame_input in;
    mfp_ray rays[MAX_RAYS];
    mfp_hit hits[MAX_RAYS];
    int32_t ray_count = 0;
    sample_animation(s);
    fill_input(s, dt, &in);
    mfp_status status = mfp_step_begin(ctx, &ch, &in, 1, rays, MAX_RAYS, &ray_count);
    if (status != MFP_OK) return status;
    raycast(rays, hits, ray_count, NULL); /* here: the engine's batched query, on any thread */
    status = mfp_step_end(ctx, hits, ray_count, out);
    if (status == MFP_OK) apply_outputs(out, s);
    return status;
}
/* excerpt end */

static int fail(const char *what, mfp_status status) {
    fprintf(stderr, "engine_frame: %s: %s\n", what, mfp_status_name(status));
    return 1;
}

int main(void) {
    /* excerpt: create */
    mfp_context_def cdef;
    mfp_context_def_default(&cdef);
    cdef.raycast = raycast;
    cdef.raycast_user = NULL; /* handed back to every call of raycast */
    mfp_context *ctx = NULL;
    mfp_status status = mfp_context_create(&cdef, &ctx);
    if (status != MFP_OK) return fail("mfp_context_create", status);

    mfp_limb_def legs[2];
    for (int i = 0; i < 2; ++i) {
        mfp_limb_def_default(&legs[i], limb_of_leg[i]);
        legs[i].forward = to_mfp(vec(0.0f, 0.0f, 1.0f)); /* foot_rotation * forward: ankle toward the toes */
        legs[i].up = to_mfp(vec(0.0f, 1.0f, 0.0f));      /* world up for this limb: rays go along -up */
        legs[i].foot_height = mfp_fixed_from_float(0.1f); /* ankle above the sole, along up */
        legs[i].foot_length = mfp_fixed_from_float(0.15f); /* ankle to the toe ray, along the heading */
        legs[i].foot_half_width = mfp_fixed_from_float(0.05f);
        legs[i].extra_ray_distance = mfp_fixed_from_float(0.25f); /* find ground up to 25 cm below the sole */
        legs[i].solve_leg = 1;                                    /* thigh and calf rotations in the output */
        legs[i].foot_radius = mfp_fixed_from_float(0.02f); /* cast 2 cm spheres: no falling through gaps */
    }
    mfp_pelvis_def pelvis;
    mfp_pelvis_def_default(&pelvis);
    pelvis.adjust_vertically = 1;
    pelvis.max_leg_length = mfp_fixed_from_float(0.85f); /* hip to ankle as animated: no leg stretches more */
    mfp_character_def chdef;
    mfp_character_def_default(&chdef);
    chdef.layer_mask = 1u << LAYER_GROUND; /* carried on every ray */
    chdef.pelvis = &pelvis;
    chdef.limb_count = 2;
    chdef.limbs = legs;
    mfp_character *ch = NULL;
    status = mfp_character_create(ctx, &chdef, &ch);
    if (status != MFP_OK) return fail("mfp_character_create", status);
    /* excerpt end */

    /* excerpt: loop */
    const mfp_fixed dt = MFP_FIXED_ONE / 60; /* the simulation's tick, the same on every client */
    skeleton s;
    mfp_frame_output out;
    memset(&out, 0, sizeof out);
    out.struct_size = sizeof out;
    unsigned char snapshot[MFP_STATE_MAX_SIZE]; /* a rollback client keeps one per frame it may return to */
    size_t snapshot_size = 0;
    for (int f = 0; f < 60; ++f) {
        if (f == 30 && (status = mfp_save_state(ch, snapshot, sizeof snapshot, &snapshot_size)) != MFP_OK)
            return fail("mfp_save_state", status);
        if ((status = frame(ch, dt, &s, &out)) != MFP_OK) return fail("mfp_step", status);
    }
    /* excerpt end */

    printf("placed: pelvis_offset_y=%.4f left_ankle_y=%.4f right_ankle_y=%.4f\n",
           mfp_fixed_to_double(out.pelvis_offset.y), mfp_fixed_to_double(out.limbs[MFP_LIMB_LEFT_FOOT].ik_position.y),
           mfp_fixed_to_double(out.limbs[MFP_LIMB_RIGHT_FOOT].ik_position.y));
    printf("skeleton: pelvis_y=%.4f left_ankle_y=%.4f right_ankle_y=%.4f left_toe_y=%.4f right_toe_y=%.4f\n",
           s.pelvis.y, s.legs[0].ankle.y, s.legs[1].ankle.y, s.legs[0].toe.y, s.legs[1].toe.y);

    /* excerpt: rollback */
    /* Say a late input for frame 30 arrives: back to that frame's snapshot, and simulate 30..59 again.
       Clients that agree have equal state hashes; compare them to detect a desync. */
    uint64_t hash = 0, replayed_hash = 0;
    if ((status = mfp_state_hash(ch, &hash)) != MFP_OK) return fail("mfp_state_hash", status);
    if ((status = mfp_load_state(ch, snapshot, snapshot_size)) != MFP_OK) return fail("mfp_load_state", status);
    for (int f = 30; f < 60; ++f)
        if ((status = frame(ch, dt, &s, &out)) != MFP_OK) return fail("mfp_step", status);
    if ((status = mfp_state_hash(ch, &replayed_hash)) != MFP_OK) return fail("mfp_state_hash", status);
    /* excerpt end */
    printf("rollback: state_hash_equal=%d\n", hash == replayed_hash);

    /* The same 60 frames in two phases, on a context without a callback: the same state. */
    cdef.raycast = NULL;
    mfp_context *batched = NULL;
    mfp_character *twin = NULL;
    if ((status = mfp_context_create(&cdef, &batched)) != MFP_OK) return fail("mfp_context_create", status);
    if ((status = mfp_character_create(batched, &chdef, &twin)) != MFP_OK) return fail("mfp_character_create", status);
    uint64_t twin_hash = 0;
    for (int f = 0; f < 60; ++f)
        if ((status = frame_in_two_phases(batched, twin, dt, &s, &out)) != MFP_OK) return fail("two phases", status);
    if ((status = mfp_state_hash(twin, &twin_hash)) != MFP_OK) return fail("mfp_state_hash", status);
    printf("two_phases: state_hash_equal=%d\n", twin_hash == hash);

    mfp_context_destroy(batched);
    mfp_context_destroy(ctx); /* and its character */
    return 0;
}

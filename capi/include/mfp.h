/*
 * mfp: deterministic foot placement. The public C ABI.
 *
 * Every number that crosses this header is Q16.16 fixed point (mfp_fixed, the
 * same bits as libfixmath's fix16_t), so two clients that feed mfp the same
 * inputs get bit-identical outputs on any compiler and CPU. Convert engine
 * floats with mfp_fixed_from_float and back with mfp_fixed_to_float: both
 * work by bit manipulation and are exact everywhere.
 *
 * Conventions
 * - Every function that can fail returns mfp_status (0 ok, negative error);
 *   results come back through out-parameters. Nothing asserts or aborts, and
 *   a call that fails changes nothing.
 * - A struct with a struct_size field accepts any size from its 2.0 size
 *   (MFP_SIZE_2_0_*) up to this library's sizeof, in multiples of 4, so a
 *   caller built against an older 2.x header keeps working with a newer
 *   library: an input struct's fields past struct_size take their defaults;
 *   an output struct gets only its first struct_size bytes written. Any other
 *   size gives MFP_ERR_STRUCT_SIZE, and nothing is ever read or written past
 *   struct_size. An array of such structs (mfp_character_def.limbs, the
 *   inputs and outputs of mfp_step_many) is strided by its first element's
 *   struct_size, and every element must carry the same one. Every caller passes
 *   sizeof of its own struct: fill one with its *_default() function, which sets
 *   struct_size and every field to its documented default. A *_default
 *   function is given no size, so it writes exactly the struct's 2.0 size
 *   (every field of this header) and sets struct_size to it: safe on a struct
 *   built against any 2.x header. From 2.0 on, structs only grow at their end.
 * - Units: metres, seconds, degrees for user-facing angles.
 * - Coordinates: any right- or left-handed frame. mfp never assumes which way
 *   is up: each limb has its own up vector. The "side" ray goes along
 *   up x heading (the right foot side in Unity's left-handed frame).
 * - A context and its characters are used by one thread at a time; separate
 *   contexts share nothing and may run on separate threads at once.
 *
 * Input ranges (checked; anything outside gives MFP_ERR_RANGE):
 * - positions within +-MFP_MAX_COORDINATE metres on every axis;
 * - every limb joint within MFP_MAX_LIMB_REACH metres of the root, per axis;
 * - lengths and distances in definitions within 0..MFP_MAX_LENGTH metres;
 * - dt within 0 < dt <= 1 s; angles, weights, speeds and soften as each
 *   field documents.
 * Within these, every product that could leave Q16.16 is taken in 64 bits
 * and the rest saturates, so nothing wraps. Each function's comment ends with
 * the statuses it can return; README's "Bad input" table gives, for every
 * function, the status of each kind of bad input.
 */
#ifndef MFP_H
#define MFP_H

#include <stddef.h>
#include <stdint.h>

/* MFP_API marks every function of the C ABI.
 * - Windows: a program that links mfp.dll (through libmfp.dll.a or mfp.lib) defines MFP_DLL, so
 *   that its calls go through the DLL's import table (dllimport). One that links the static
 *   library defines nothing. Building the DLL defines both MFP_DLL and MFP_EXPORTS (dllexport:
 *   the DLL exports exactly these functions).
 * - Elsewhere: building mfp defines MFP_EXPORTS, which gives these functions default visibility
 *   in a -fvisibility=hidden build; everything else stays inside the library.
 * A program never needs MFP_EXPORTS. */
#if defined(_WIN32) || defined(__CYGWIN__)
#if defined(MFP_DLL) && defined(MFP_EXPORTS)
#define MFP_API __declspec(dllexport)
#elif defined(MFP_DLL)
#define MFP_API __declspec(dllimport)
#else
#define MFP_API
#endif
#elif defined(MFP_EXPORTS) && defined(__GNUC__) && __GNUC__ >= 4
#define MFP_API __attribute__((visibility("default")))
#else
#define MFP_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define MFP_VERSION_MAJOR 2
#define MFP_VERSION_MINOR 0
#define MFP_VERSION_PATCH 0

/* ------------------------------------------------------------------ values */

typedef int32_t mfp_fixed; /* Q16.16: same bits as libfixmath fix16_t */
#define MFP_FIXED_ONE 65536

typedef struct mfp_vec3 {
    mfp_fixed x, y, z;
} mfp_vec3;

typedef struct mfp_quat { /* unit quaternion, q * v * conj(q) rotates v */
    mfp_fixed x, y, z, w;
} mfp_quat;

#define MFP_MAX_COORDINATE 16384 /* metres: positions are within +- this */
#define MFP_MAX_LIMB_REACH 64    /* metres: limb joints within this of the root */
#define MFP_MAX_LENGTH 64        /* metres: definition lengths within 0..this */

/* ------------------------------------------------- status, version, layout */

typedef int32_t mfp_status;
#define MFP_OK 0
#define MFP_ERR_NULL -1             /* a required pointer is NULL */
#define MFP_ERR_STRUCT_SIZE -2      /* struct_size is not a size this library accepts (see "Conventions") */
#define MFP_ERR_INVALID_ARG -3      /* not a valid value of its kind: an unknown limb id or layer, a flag
                                       other than 0/1, a duplicate limb, a zero vector, a rotation not
                                       within 10% of unit length, a count or index that does not fit its
                                       data (an index past the vertices, a heightfield under 2 x 2, a
                                       character listed twice) */
#define MFP_ERR_RANGE -4            /* a number (position, length, time, angle, weight, speed, and a
                                       count such as limb_count or a capacity that is negative or past
                                       its limit) outside its documented range */
#define MFP_ERR_NO_MEMORY -5        /* the allocator returned NULL */
#define MFP_ERR_CALLBACK -6         /* the raycast callback reported an error */
#define MFP_ERR_BAD_STATE -7        /* a malformed state buffer */
#define MFP_ERR_BUFFER_TOO_SMALL -8 /* the output buffer cannot hold the result */
#define MFP_ERR_NO_LIMB -9          /* the character has no such limb */
#define MFP_ERR_IN_STEP -10         /* a two-phase step is open on this context (1.1; mfp_step_begin) */

/* "MFP_OK", "MFP_ERR_NULL", ...; "MFP_ERR_UNKNOWN" for other values. Never NULL. */
MFP_API const char *mfp_status_name(mfp_status s);

/* MFP_VERSION_MAJOR << 16 | MINOR << 8 | PATCH of the library actually loaded. */
MFP_API uint32_t mfp_version(void);

/* Type ids for mfp_abi_sizeof. */
#define MFP_TYPE_VEC3 1
#define MFP_TYPE_QUAT 2
#define MFP_TYPE_RAY 3
#define MFP_TYPE_HIT 4
#define MFP_TYPE_ALLOCATOR 5
#define MFP_TYPE_CONTEXT_DEF 6
#define MFP_TYPE_LIMB_DEF 7
#define MFP_TYPE_PELVIS_DEF 8
#define MFP_TYPE_CHARACTER_DEF 9
#define MFP_TYPE_LIMB_POSE 10
#define MFP_TYPE_FRAME_INPUT 11
#define MFP_TYPE_LIMB_OUTPUT 12
#define MFP_TYPE_FRAME_OUTPUT 13
#define MFP_TYPE_DEBUG_RAY 14
#define MFP_TYPE_TWO_BONE_INPUT 15
#define MFP_TYPE_TWO_BONE_OUTPUT 16

/* sizeof the public struct with that id as the library was built, so that a
   binding can check its own layout; -1 for an unknown id. */
MFP_API int32_t mfp_abi_sizeof(int32_t type_id);

/* ------------------------------------------------------------- conversion */

/* Round to nearest (halves away from zero), saturate to the mfp_fixed range,
   NaN -> 0. Exact and identical on every platform (bit manipulation, no FPU
   rounding modes, x87 included). */
MFP_API mfp_fixed mfp_fixed_from_float(float v);
MFP_API mfp_fixed mfp_fixed_from_double(double v);
/* v / 65536: exact for double; for float, rounded to nearest even (what a
   float conversion does), also by bit manipulation. */
MFP_API float mfp_fixed_to_float(mfp_fixed v);
MFP_API double mfp_fixed_to_double(mfp_fixed v);
/* Like mfp_fixed_from_double, but MFP_ERR_RANGE (and *out untouched) for NaN,
   infinities and values that would saturate.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_RANGE. */
MFP_API mfp_status mfp_fixed_from_double_checked(double v, mfp_fixed *out);

/* ------------------------------------------ limbs, rays, hits, the callback */

#define MFP_LIMB_LEFT_FOOT 0
#define MFP_LIMB_RIGHT_FOOT 1
#define MFP_LIMB_LEFT_HAND 2
#define MFP_LIMB_RIGHT_HAND 3
#define MFP_LIMB_COUNT 4

#define MFP_RAY_FOOT 0 /* from above the ankle: the contact */
#define MFP_RAY_TOE 1  /* from above the toe: pitch */
#define MFP_RAY_SIDE 2 /* from above the heel corner: roll */

typedef struct mfp_ray {
    mfp_vec3 origin;       /* world space */
    mfp_vec3 direction;    /* unit length: minus the limb's up vector */
    mfp_fixed max_distance; /* metres along direction */
    mfp_fixed radius;      /* 2.0. 0: a ray; > 0: a sphere of this radius, centred on origin, swept
                              along direction (the limb's foot_radius). The reference ground reports
                              a miss for a negative radius, one past MFP_MAX_LENGTH, or a sphere whose
                              direction is not unit (within 1/64) */
    uint32_t layer_mask;   /* the character's mask: the engine must ignore layers not in it */
    int32_t character;     /* index in the mfp_step_many batch (0 for mfp_step) */
    int32_t limb;          /* MFP_LIMB_* */
    int32_t kind;          /* MFP_RAY_* */
    int32_t from_plant;    /* 1: cast from the planted position */
} mfp_ray;

typedef struct mfp_hit {
    int32_t hit;        /* 0 miss, 1 hit */
    mfp_fixed distance; /* how far the ray (a sphere's centre) travelled, 0..max_distance */
    mfp_vec3 point;     /* the contact on the surface: within radius + 1/256 m of
                           origin + direction * distance (for a ray, that point itself) */
    mfp_vec3 normal;    /* surface normal at the contact, facing the ray origin; any length but zero */
    mfp_vec3 surface_velocity; /* 2.0. m/s of the surface at point (a moving platform); 0 for static
                                  ground. A planted limb moves with it (see "Planting") */
} mfp_hit;

/* Fill hits[i] for rays[i], i < count. Return 0, or non-zero to fail the step
   (MFP_ERR_CALLBACK, nothing changes). A hit that contradicts its ray is
   treated as a miss: hit not 0 or 1, distance outside 0..max_distance, point
   farther than radius + 1/256 m from origin + direction * distance, zero
   normal, or a normal facing away from the ray. surface_velocity is used as
   given (see "Planting"). Every hit arrives cleared to a miss (all
   zero), so a hit left unwritten is a miss. mfp calls it exactly once per
   step, with every ray of the step; it is not called when there are no rays. */
typedef int32_t (*mfp_raycast_fn)(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *user);

/* -------------------------------------------------- context and allocator */

typedef struct mfp_allocator {
    void *(*alloc)(size_t size, size_t align, void *user); /* NULL on failure */
    void (*free)(void *ptr, size_t size, void *user);      /* size as allocated */
    void *user;                                            /* passed to both */
} mfp_allocator;

typedef struct mfp_context_def {
    uint32_t struct_size;            /* sizeof(mfp_context_def) */
    mfp_raycast_fn raycast;          /* NULL (1.1): the context steps in two phases only (mfp_step_begin) */
    void *raycast_user;              /* the callback's last argument */
    const mfp_allocator *allocator;  /* NULL: malloc/free; copied, need not outlive the call */
} mfp_context_def;

typedef struct mfp_context mfp_context;
typedef struct mfp_character mfp_character;

MFP_API void mfp_context_def_default(mfp_context_def *def);
/* Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_NO_MEMORY. */
MFP_API mfp_status mfp_context_create(const mfp_context_def *def, mfp_context **out);
/* Destroys the context and every character still in it. NULL is a no-op. */
MFP_API void mfp_context_destroy(mfp_context *ctx);
/* Stepping never allocates: the context keeps scratch (rays, hits, per
   character working space) for as many characters, and as many rays as they
   can cast (6 per limb), as it has ever held at once, grown by
   mfp_character_create and by mfp_load_state of a state with more limbs.
   reserve grows it up front for `characters` characters of up to four limbs
   (it never shrinks), e.g. before a crowd spawns. MFP_ERR_RANGE for a negative
   count, MFP_ERR_NO_MEMORY.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_RANGE, MFP_ERR_NO_MEMORY, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_context_reserve(mfp_context *ctx, int32_t characters);

/* -------------------------------------------------------------- characters */

typedef struct mfp_limb_def {
    uint32_t struct_size;            /* sizeof(mfp_limb_def) */
    int32_t limb;                    /* MFP_LIMB_* */
    int32_t plant_foot;              /* 0/1, default 1: plant at touch-down (see "Planting" below) */
    mfp_fixed disable_plant_distance; /* m, default 0.30: release distance in the plane normal to up, 0..MFP_MAX_LENGTH */
    mfp_fixed disable_plant_angle;   /* degrees, default 60: release yaw, 0..180 */
    mfp_vec3 forward;                /* reference-pose foot forward, default (0,0,1); non-zero, normalised inside */
    mfp_vec3 up;                     /* default (0,1,0); any non-zero direction, normalised inside */
    mfp_vec3 ik_hint_offset;         /* default 0, in the root's frame, added to the knee hint; within +-MFP_MAX_LENGTH */
    mfp_fixed foot_offset_distance;  /* default 0.5: rays start this far above the FK foot along up */
    mfp_fixed foot_length;           /* default 0.22: ankle to toe ray; > 0 */
    mfp_fixed foot_half_width;       /* default 0.05: ankle to side ray; > 0 */
    mfp_fixed foot_height;           /* default 0.1: ankle above the contact */
    mfp_fixed foot_rotation_limit;   /* degrees, default 45: max pitch and roll, 0..89 */
    mfp_fixed transition_time;       /* s, default 0.2: IK <-> FK fade, 0 (instant)..MFP_MAX_LENGTH */
    mfp_fixed extra_ray_distance;    /* default 0: added to every ray's length */
    int32_t auto_extra_ray_distance; /* 0/1, default 0: choose extra_ray_distance_min/max per step */
    mfp_fixed foot_ground_threshold; /* default 0.1: foot within this of the root along up -> max */
    mfp_fixed extra_ray_distance_min; /* default 0 */
    mfp_fixed extra_ray_distance_max; /* default 2; >= extra_ray_distance_min */
    int32_t debug_rays;              /* 0/1, default 0: keep this limb's rays for mfp_get_debug_rays */
    int32_t solve_leg;               /* 0/1, default 0: solve the leg in mfp_step (see "The leg solve in a step") */
    mfp_fixed leg_soften;            /* 0..1, default 0 (off): the solve's soften (mfp_solve_two_bone) */
    /* 2.0. With every one of these at its default a limb is placed exactly as in 1.x. */
    mfp_fixed foot_radius;           /* m, default 0 (rays): 0..foot_height. Each of the limb's rays is a
                                        sphere of this radius (mfp_ray.radius), so a foot does not fall
                                        through a grate or snag on an edge. The ankle rests foot_height
                                        above where the sphere stopped: origin + direction * distance
                                        + up * (foot_height - foot_radius) */
    mfp_fixed height_smoothing_time; /* s, default 0 (off): 0..MFP_MAX_LENGTH. The placed ankle's offset
                                        along up from this step's placement closes by min(1, dt / T) of
                                        the way each step, so a step onto a stair lip eases in (across
                                        the ground the ankle follows at once). Only while the limb was
                                        placed (IK weight above 0) the step before; no extra state */
    mfp_fixed rotation_smoothing_time; /* s, default 0 (off): 0..MFP_MAX_LENGTH. The same for the placed
                                        rotation (a normalised lerp by min(1, dt / T)) */
    int32_t sole_on_slope;           /* 0/1, default 0 (Mec: contact + up * foot_height, which sinks the
                                        heel by foot_height * (1 - cos slope)). 1: when the foot, toe and
                                        side rays rest on one plane (within 1 cm), the ankle is raised
                                        along up until the lowest corner of the sole touches it (the
                                        sole: the rectangle foot_height under the ankle along the placed
                                        foot's up, to foot_length forward and foot_half_width to each
                                        side). Within foot_rotation_limit the whole sole then rests on
                                        the plane; past it, its lowest corner. On ground that is not one
                                        plane (a stair lip) the placement is Mec's */
    mfp_fixed disable_plant_speed;   /* m/s, default 0 (off): 0..MFP_MAX_LENGTH. A plant also ends, and
                                        none starts, while the FK ankle moves faster than this in the
                                        plane normal to up (see "Planting") */
    int32_t transition_curve;        /* default 0: the IK/FK fades are linear (Mec); 1: they follow a
                                        smoothstep of the same weight, 3w^2 - 2w^3 */
} mfp_limb_def;

/* Every field to its default; limb may be any value (validated on use). */
MFP_API void mfp_limb_def_default(mfp_limb_def *def, int32_t limb);

/* Pelvis adjustment. It considers the two feet (not the hands)
   whose IK weight is above 0, with hip = their FK hip_position and target =
   their final ik_position, each along its own limb's up vector U:
   - lowering: the exact offset s along -U with |hip - s U - target| =
     max_leg_length for the foot that needs the most, when any leg is longer;
   - capped so that the other foot's leg does not get shorter than
     min_leg_length;
   - raising instead, by the exact amount, when a leg is shorter than
     min_leg_length.
   The applied offset moves toward that target at adjust_speed m/s (and back
   toward 0 when adjust_vertically is off); with damp it also covers at most
   the remaining distance * dt / 0.15 s per step, so it eases in and never
   overshoots (damp_time replaces the 0.15 s). With max_offset above 0, the
   target and the applied offset are both shortened to at most max_offset.
   A game typically turns it on for idle states and off for locomotion
   (mfp_set_pelvis_def).

   Body alignment (align_body). Each step, after the plants and before the
   pelvis, the body's target rotation is the shortest rotation taking U (the
   normalised mean of the grounded limbs' up vectors; grounded: MFP_FLAG_GROUNDED)
   onto N, the normal of the ground under the limbs on U's side:
   N = (H - F) x (L - R) normalised, where H, F, L and R are the midpoints of
   the contact points of the grounded hands, feet, left limbs (left foot and
   hand) and right limbs. The pitch comes from hands against feet, the roll
   from left against right: a quadruped on a hill, a climber on a bulge. The
   target is the identity when fewer than three limbs are grounded (a biped
   stays upright), when H, F, L or R has no grounded limb, or when the four
   points are in a line. It is shortened to align_limit degrees from the
   identity. body_rotation turns toward it along the shortest arc by at most
   align_speed * dt degrees a step (by an angle 4 atan(a / 4), a = align_speed
   * dt in radians, whose half-angle sine and cosine are rational in a: no
   trigonometry in the step). Measured between successive body_rotations as
   output, a step is never longer than that; Q16.16 rounding makes it up to
   0.2% shorter at 90 deg/s and 60 Hz (0.06% on average). It snaps to the
   target when closer, so it settles exactly. With align_body off it is the identity
   at once. It is saved in the state. The pivot is the root: with
   solve_leg, each limb's FK chain (hip, knee and ankle) is first turned by
   body_rotation about root_position, then moved by the pelvis offset (feet),
   and solved from there; the pelvis targets use the turned hips as well. */
typedef struct mfp_pelvis_def {
    uint32_t struct_size;            /* sizeof(mfp_pelvis_def) */
    int32_t adjust_vertically;       /* 0/1, default 0 */
    int32_t damp;                    /* 0/1, default 0: ease in near the target */
    mfp_fixed max_leg_length;        /* default 1.0: hip to ankle at full stretch; 0 < max <= MFP_MAX_LENGTH */
    mfp_fixed min_leg_length;        /* default 0.2; 0 <= min <= max */
    mfp_fixed adjust_speed;          /* m/s, default 1.0; 0..MFP_MAX_LENGTH */
    /* 2.0: the defaults below reproduce 1.x exactly. */
    mfp_fixed max_offset;            /* m, default 0 (no cap): the applied pelvis offset's length is at most this; 0..MFP_MAX_LENGTH */
    mfp_fixed damp_time;             /* s, default 0.15: damp's ease time (1.x's fixed 0.15 s); 0 (no ease)..MFP_MAX_LENGTH */
    int32_t align_body;              /* 0/1, default 0: compute mfp_frame_output.body_rotation (see "Body alignment") */
    mfp_fixed align_speed;           /* deg/s, default 90: body_rotation turns toward its target at most this fast; 0..3600 */
    mfp_fixed align_limit;           /* deg, default 30: body_rotation's largest angle from the identity; 0..90 */
} mfp_pelvis_def;
MFP_API void mfp_pelvis_def_default(mfp_pelvis_def *def);

typedef struct mfp_character_def {
    uint32_t struct_size;            /* sizeof(mfp_character_def) */
    uint32_t layer_mask;             /* default 0xFFFFFFFF: carried on every ray */
    const mfp_pelvis_def *pelvis;    /* NULL: defaults */
    int32_t limb_count;              /* 1..4, ids unique; default 0 (must be set) */
    const mfp_limb_def *limbs;       /* limb_count definitions, copied */
} mfp_character_def;
MFP_API void mfp_character_def_default(mfp_character_def *def);

/* Every limb starts active, at IK weight 0 (FK): on ground it fades in over
   transition_time. One allocation, sized to the limbs given (and debug-ray
   room only when one of them draws them), plus the context's scratch when it
   must grow.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE,
   MFP_ERR_NO_MEMORY, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_character_create(mfp_context *ctx, const mfp_character_def *def, mfp_character **out);
MFP_API void mfp_character_destroy(mfp_character *ch); /* NULL is a no-op */

/* Planting. A planted limb stays where it touched down, with
   the heading it had, while the animation slides on; it still follows the
   ground height there, because its three rays are cast from the plant too
   (mfp_ray.from_plant = 1, six rays for the limb). Each step, after the rays:
   - a plant ENDS, and the limb waits for lift-off before it may plant again,
     when the FK ankle is farther than disable_plant_distance from the plant
     in the plane normal to up, or its heading is more than
     disable_plant_angle from the plant's, or the foot ray cast from the plant
     misses, or plant_foot was turned off;
   - a plant also ENDS at lift-off: the FK foot ray misses, or the limb is
     inactive. Lift-off ends the wait as well;
   - a plant STARTS at touch-down: the limb is active, plant_foot is on, its
     FK foot ray hits, and it is neither planted nor waiting. The plant is
     that step's placement (the ankle's position in the plane normal to up,
     and the heading).
   - (2.0) with disable_plant_speed on, a plant also ENDS when the FK ankle
     moved faster than it, in the plane normal to up, since the last step, and
     none STARTS while it does; the limb does not wait for lift-off, so it
     plants again once the ankle is slower.
   - (2.0) on moving ground a plant moves with the surface: each step, after
     placing the foot, the plant moves by the surface_velocity of the foot ray
     cast from it (at touch-down, of the FK foot ray) times dt, summed exactly
     over the steps (the rounding is carried in the state). With every
     velocity 0 nothing moves. An engine that moves its platform by a tick
     Q16.16 cannot hold (1/60 s is 1092/65536 s to mfp) sees the plant lag by
     the velocity times that rounding: 0.24 mm per second at 1 m/s and 60 Hz.
   While planted, plantedness is 1; after a plant ends it fades to 0 over
   transition_time. The placed target blends unplanted -> planted by
   plant_blend_weight * plantedness (mfp_limb_output.plant_weight). */

/* The original component's run-time functions. */

/* An inactive limb casts no rays; its IK weight fades to 0 over
   transition_time with the last placed target held, after which its output is
   the FK pose exactly. Reactivating fades it back in.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_NO_LIMB, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_set_limb_active(mfp_character *ch, int32_t limb, int32_t active);
/* Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_NO_LIMB. */
MFP_API mfp_status mfp_is_limb_active(const mfp_character *ch, int32_t limb, int32_t *out);
/* Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_set_layer_mask(mfp_character *ch, uint32_t mask);
/* Returns: MFP_OK, MFP_ERR_NULL. */
MFP_API mfp_status mfp_get_layer_mask(const mfp_character *ch, uint32_t *out);
/* The plant blend weight starts at 1 for a limb whose plant_foot is on, else 0.
   enable/disable move it toward 1 / 0 by blend_speed per second at each step
   (blend_speed >= 0, else MFP_ERR_RANGE; 0 leaves it where it is). set_plant_blend_weight sets it
   at once (0..1) and cancels a pending enable/disable.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_NO_LIMB, MFP_ERR_RANGE, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_enable_plant(mfp_character *ch, int32_t limb, mfp_fixed blend_speed);
/* Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_NO_LIMB, MFP_ERR_RANGE, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_disable_plant(mfp_character *ch, int32_t limb, mfp_fixed blend_speed);
/* Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_NO_LIMB, MFP_ERR_RANGE, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_set_plant_blend_weight(mfp_character *ch, int32_t limb, mfp_fixed weight);
/* Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_NO_LIMB. */
MFP_API mfp_status mfp_get_plant_blend_weight(const mfp_character *ch, int32_t limb, mfp_fixed *out);
/* Re-tune a limb at run time (up vector, extra ray, ...). def->limb picks the
   limb, which must exist. Keeps the limb's run-time state (weights, held
   target, activation). A character keeps room for debug rays only while a limb
   draws them, so the first limb to turn debug_rays on allocates it:
   MFP_ERR_NO_MEMORY, and nothing changed, when the allocator fails.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG, MFP_ERR_NO_LIMB,
   MFP_ERR_RANGE, MFP_ERR_NO_MEMORY, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_set_limb_def(mfp_character *ch, const mfp_limb_def *def);
/* The getters need out->struct_size set (e.g. by the *_default function): a
   caller built against another layout gets MFP_ERR_STRUCT_SIZE, never an
   overrun.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG, MFP_ERR_NO_LIMB. */
MFP_API mfp_status mfp_get_limb_def(const mfp_character *ch, int32_t limb, mfp_limb_def *out);
/* Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE,
   MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_set_pelvis_def(mfp_character *ch, const mfp_pelvis_def *def);
/* Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE. */
MFP_API mfp_status mfp_get_pelvis_def(const mfp_character *ch, mfp_pelvis_def *out);

/* ---------------------------------------------------------------- stepping */

typedef struct mfp_limb_pose {   /* FK pose from the animation, world space */
    mfp_vec3 foot_position;      /* ankle joint */
    mfp_quat foot_rotation;      /* within 10% of unit length (else MFP_ERR_INVALID_ARG); normalised inside */
    mfp_vec3 knee_position;      /* knee (or elbow) */
    mfp_vec3 hip_position;       /* hip (or shoulder) */
} mfp_limb_pose;

typedef struct mfp_frame_input {
    uint32_t struct_size;        /* sizeof(mfp_frame_input) */
    mfp_fixed dt;                /* s, 0 < dt <= 1 */
    mfp_vec3 root_position;      /* the character's root, world space */
    mfp_quat root_rotation;      /* as foot_rotation */
    mfp_limb_pose limbs[MFP_LIMB_COUNT]; /* indexed by limb id; entries for absent limbs are ignored */
} mfp_frame_input;

#define MFP_FLAG_ACTIVE 1    /* the limb is active */
#define MFP_FLAG_GROUNDED 2  /* its foot ray hit this step */
#define MFP_FLAG_PLANTED 4   /* it is planted */
#define MFP_FLAG_TOE_HIT 8   /* its toe ray hit this step */
#define MFP_FLAG_SIDE_HIT 16 /* its side ray hit this step */
#define MFP_FLAG_REACHED 32  /* solve_leg: the solved ankle is within 1/1024 m of ik_position */

typedef struct mfp_limb_output {
    mfp_vec3 ik_position;        /* final ankle, already blended FK <-> placed by ik_weight */
    mfp_quat ik_rotation;        /* final foot rotation: ground delta * FK rotation, blended likewise */
    mfp_vec3 hint_position;      /* knee (or elbow) hint: toe contact + calf vector + root * ik_hint_offset */
    mfp_fixed ik_weight;         /* 0 = FK .. 1 = placed: the weight of the blend (eased by transition_curve) */
    mfp_fixed plant_weight;      /* effective planted contribution: plant blend weight * plantedness, 0..1 */
    int32_t flags;               /* MFP_FLAG_* */
    mfp_vec3 contact_point;      /* last foot-ray contact (held while the ray misses) */
    mfp_vec3 contact_normal;     /* its unit normal, facing up the ray */
    mfp_quat thigh_rotation;     /* solve_leg: world delta, left-multiplied: new thigh world = this * FK thigh world */
    mfp_quat calf_rotation;      /* solve_leg: world delta, left-multiplied: new calf world = this * FK calf world */
    mfp_vec3 knee_solved;        /* solve_leg: solved knee; without solve_leg: identity, identity, FK knee */
} mfp_limb_output;

/* The leg solve in a step (limb setting solve_leg). After the pelvis, each
   such limb is solved as mfp_solve_two_bone would with the FK leg moved as
   the body carries it: hip, knee and ankle each turned by body_rotation about
   root_position (see "Body alignment"; nothing turns while it is the
   identity), then + pelvis_offset (feet; a hand's chain is not offset),
   target = ik_position, hint = that knee moved toward
   hint_position by ik_weight (so in FK the leg keeps its own plane), soften
   = leg_soften * ik_weight (softening fades with the IK, so a nearly straight
   leg does not pop back when the weight reaches 0). With ik_weight 0 and no
   pelvis offset the leg is exactly the FK leg. thigh_rotation and
   calf_rotation stay deltas from the FK bones, so they include body_rotation:
   an engine that turns the spine root by body_rotation and then sets each
   bone's world rotation to delta * FK world gets the solved leg. A bone of
   zero length leaves it unsolved (no MFP_FLAG_REACHED; both rotations are
   body_rotation). */

typedef struct mfp_frame_output {
    uint32_t struct_size;        /* sizeof(mfp_frame_output) */
    mfp_vec3 pelvis_offset;      /* add to the hips: along a foot's up vector (see mfp_pelvis_def) */
    mfp_limb_output limbs[MFP_LIMB_COUNT]; /* indexed by limb id; absent limbs are zeroed */
    mfp_quat body_rotation;      /* 2.0: world-space delta to left-multiply onto the pelvis/spine root, turning
                                    about root_position (see "Body alignment"); identity unless align_body */
} mfp_frame_output;

/* Each struct's 2.0 size: where its last 2.0 field ends. The smallest struct_size a 2.x
   library accepts (see "Conventions"); later headers keep these values. */
#define MFP_SIZE_2_0_CONTEXT_DEF ((uint32_t)(offsetof(mfp_context_def, allocator) + sizeof(void *)))
#define MFP_SIZE_2_0_LIMB_DEF ((uint32_t)(offsetof(mfp_limb_def, transition_curve) + sizeof(int32_t)))
#define MFP_SIZE_2_0_PELVIS_DEF ((uint32_t)(offsetof(mfp_pelvis_def, align_limit) + sizeof(mfp_fixed)))
#define MFP_SIZE_2_0_CHARACTER_DEF ((uint32_t)(offsetof(mfp_character_def, limbs) + sizeof(void *)))
#define MFP_SIZE_2_0_FRAME_INPUT ((uint32_t)(offsetof(mfp_frame_input, limbs) + MFP_LIMB_COUNT * sizeof(mfp_limb_pose)))
#define MFP_SIZE_2_0_FRAME_OUTPUT ((uint32_t)(offsetof(mfp_frame_output, body_rotation) + sizeof(mfp_quat)))

/* One step of dt seconds: casts every ray of the character in one raycast
   call, places each limb (then plants, the pelvis, and the leg solve for
   limbs with solve_leg) and writes out. On any error nothing changes,
   including out. Allocates nothing.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE,
   MFP_ERR_CALLBACK, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_step(mfp_character *ch, const mfp_frame_input *in, mfp_frame_output *out);

/* Steps count distinct characters of ctx, chars[i] with inputs[i] into
   outputs[i], with ALL their rays in exactly one raycast call (mfp_ray.character
   is the index i), so an engine can run them as one batched physics query.
   The results are bit-identical to stepping each with mfp_step. Everything is
   checked first: NULL (MFP_ERR_NULL), a negative count (MFP_ERR_RANGE), a
   character of another context or one listed twice (MFP_ERR_INVALID_ARG), and
   each input and output as mfp_step does. On any error, a failing callback
   included, no character and no output changes. count 0 does nothing.
   Allocates nothing.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE,
   MFP_ERR_CALLBACK, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_step_many(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                         mfp_frame_output *outputs, int32_t count);

/* Stepping in two phases (1.1), for engines that batch their own ray casts (Unity's
   RaycastCommand, a spatial query in an ECS system, a batched scene query): mfp_step_begin
   hands out the rays, the engine casts them its own way, and mfp_step_end takes the hits.
   mfp_step and mfp_step_many are these two with the context's callback in between, so the two
   paths give the same outputs and state hashes, bit for bit.

   Phase one of a step of count characters, checked exactly as mfp_step_many checks them.
   Writes the rays the step needs into rays[0..capacity) and their number into *ray_count. A
   capacity below that number gives MFP_ERR_BUFFER_TOO_SMALL, with *ray_count the number
   needed and nothing changed (rays NULL with capacity 0 asks). Reads chars and inputs only
   during this call. On success the step stays open until mfp_step_end or mfp_step_cancel.
   While it is open, these give MFP_ERR_IN_STEP and change nothing:
   - any call that would change, save or load one of its characters (mfp_set_limb_active,
     mfp_set_layer_mask, mfp_enable_plant, mfp_disable_plant, mfp_set_plant_blend_weight,
     mfp_set_limb_def, mfp_set_pelvis_def, mfp_save_state, mfp_load_state);
   - stepping any character of the context (mfp_step, mfp_step_many, another mfp_step_begin:
     the context's scratch is in use);
   - mfp_character_create and mfp_context_reserve on the context.
   mfp_character_destroy of one of its characters and mfp_context_destroy of the context
   return void: they do nothing, and the objects stay valid. Getters, mfp_state_hash and
   mfp_get_debug_rays still answer, from the state before the step. Characters of the context
   that are not in the open step may still be changed, saved, loaded and destroyed.
   Allocates nothing.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE,
   MFP_ERR_BUFFER_TOO_SMALL, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_step_begin(mfp_context *ctx, mfp_character *const *chars, const mfp_frame_input *inputs,
                                  int32_t count, mfp_ray *rays, int32_t capacity, int32_t *ray_count);

/* Phase two: hits[i] answers rays[i] of the open step. A hit_count other than its ray count
   gives MFP_ERR_INVALID_ARG, and the step stays open (as it does for a NULL or a wrong
   struct_size among the outputs). Otherwise finishes the step exactly as mfp_step_many would
   have with a callback that returned those hits: the same outputs and state hashes, bit for
   bit; hits that contradict their ray are misses, as for the callback. outputs[i] is for
   chars[i] of mfp_step_begin. No open step: MFP_ERR_INVALID_ARG. Allocates nothing.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG. */
MFP_API mfp_status mfp_step_end(mfp_context *ctx, const mfp_hit *hits, int32_t hit_count, mfp_frame_output *outputs);

/* Closes the open step; nothing changes. A no-op when none is open, and for NULL. */
MFP_API void mfp_step_cancel(mfp_context *ctx);

/* Stepping a crowd on a job system (2.0): the forms above with the per-character work split
   across the engine's parallel-for (Unity's IJobParallelFor, Bevy's task pool, an engine's job
   scheduler), bit-identical to the serial forms (outputs, rays, state hashes, debug rays) however
   it splits the work and in whatever order and on whatever threads it runs the pieces. The rays
   still go out in one batch: one raycast call per mfp_step_many_parallel, on the calling thread;
   all of a step's rays from one mfp_step_begin_parallel and its hits into one
   mfp_step_end_parallel. Everything is checked exactly as the serial form checks it: the same
   statuses, in the same order, and on any error nothing changes. The context, the count, the
   arrays and the hits are checked on the calling thread; each character, input and output in a
   pass, on the thread that goes on to step it (the first pass; mfp_step_end_parallel's outputs in
   a pass before the one that writes them), so that a step does not pull every character through
   the calling thread's cache (a bad one then costs that pass).

   A piece of mfp's work: items [first, first + count) of a pass, an item being the character at
   that index of the batch. The engine's parallel-for calls it with the job it was given. Safe to
   call from any thread, on disjoint ranges at once; it allocates nothing and takes no lock. */
typedef void (*mfp_job_fn)(void *job, int32_t first, int32_t count);

/* The engine's parallel-for: must call run(job, first, n) for ranges that together cover
   [0, count) exactly once each, from any threads (the calling one included), in any order, and
   return only when every call has returned, synchronised with them (as any join is: what they
   wrote is visible to the calling thread). user is the pointer given with it. Returns 0, or
   non-zero when it could not run every range.

   mfp calls it once per pass, never with count 0: mfp_step_many_parallel three times (checking
   each character and counting its rays, building them, and after the raycast finishing each
   character), mfp_step_begin_parallel twice (the first two), mfp_step_end_parallel twice
   (checking each output, then finishing each character); a batch found bad in the first pass
   stops there. Between the passes the calling thread
   only reads two int32_t per character (the first pass's verdict and ray count) and makes the
   raycast call. A static partition (the same thread for the same items in every pass and frame)
   keeps each character's data in one core's cache.

   A parallel-for that does not do this costs time, never results: each item is marked as it
   starts, so an item handed out twice runs once and a range outside [0, count) is ignored, and
   when the parallel-for returns (whatever it returns) mfp runs every item it left unrun on the
   calling thread. Every character is still stepped exactly once, exactly as the serial form
   would. What mfp cannot detect is a parallel-for that returns while a call it made is still
   running: that breaks this contract, and the results are undefined.

   While a parallel form runs, its context and characters are in use by the engine's threads too;
   as ever, nothing else may use them until it returns. An item's work touches only its own
   character, output and slice of the step's rays and hits. */
typedef int32_t (*mfp_parallel_for_fn)(mfp_job_fn run, void *job, int32_t count, void *user);

/* mfp_step_many with its work split across parallel_for (parallel_user: its user pointer): the
   same checks, outputs and state hashes, and one raycast call with every ray. NULL parallel_for
   is mfp_step_many itself. Allocates nothing.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE,
   MFP_ERR_CALLBACK, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_step_many_parallel(mfp_context *ctx, mfp_character *const *chars,
                                          const mfp_frame_input *inputs, mfp_frame_output *outputs, int32_t count,
                                          mfp_parallel_for_fn parallel_for, void *parallel_user);

/* mfp_step_begin with its work split across parallel_for: the same checks, the same rays, and
   the same open step, which mfp_step_end or mfp_step_end_parallel ends (or mfp_step_cancel
   cancels). A capacity below the rays needed gives MFP_ERR_BUFFER_TOO_SMALL, with *ray_count the
   number needed, after the first pass only. NULL parallel_for is mfp_step_begin itself.
   Allocates nothing.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE,
   MFP_ERR_BUFFER_TOO_SMALL, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_step_begin_parallel(mfp_context *ctx, mfp_character *const *chars,
                                           const mfp_frame_input *inputs, int32_t count, mfp_ray *rays,
                                           int32_t capacity, int32_t *ray_count, mfp_parallel_for_fn parallel_for,
                                           void *parallel_user);

/* mfp_step_end with its work split across parallel_for: the same checks, outputs and state
   hashes, for a step opened by either begin. NULL parallel_for is mfp_step_end itself.
   Allocates nothing.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_INVALID_ARG. */
MFP_API mfp_status mfp_step_end_parallel(mfp_context *ctx, const mfp_hit *hits, int32_t hit_count,
                                         mfp_frame_output *outputs, mfp_parallel_for_fn parallel_for,
                                         void *parallel_user);

#define MFP_DEBUG_RGBA_FOOT 0xFF0000FFu /* red */
#define MFP_DEBUG_RGBA_SIDE 0x00FF00FFu /* green */
#define MFP_DEBUG_RGBA_TOE 0x0000FFFFu  /* blue */

typedef struct mfp_debug_ray {
    mfp_vec3 from;               /* ray origin */
    mfp_vec3 to;                 /* origin + direction * max_distance */
    mfp_vec3 hit_point;          /* the hit, or `to` on a miss */
    int32_t hit;                 /* 0/1 */
    int32_t limb;                /* MFP_LIMB_* */
    int32_t kind;                /* MFP_RAY_* */
    uint32_t rgba;               /* MFP_DEBUG_RGBA_* by kind */
} mfp_debug_ray;

/* The rays of the last successful step of every limb with debug_rays on, in
   cast order. *count gets how many there are. out may be NULL with capacity 0
   to ask; a capacity below the count gives MFP_ERR_BUFFER_TOO_SMALL and
   writes none.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_RANGE, MFP_ERR_BUFFER_TOO_SMALL. */
MFP_API mfp_status mfp_get_debug_rays(const mfp_character *ch, mfp_debug_ray *out, int32_t capacity, int32_t *count);

/* --------------------------------------------- state (rollback, desync checks) */

/* A character's state: everything that affects its future steps (its
   definitions, layer mask, activation, plant blend weights and ramps, IK
   weights, held targets, plants, pelvis offset), but not the last step's
   debug rays. The bytes are versioned, little-endian, field by field, with
   an XXH64 checksum, and the same on every platform; capi/STATE_FORMAT.md
   describes them. Saving at frame k and loading later continues exactly as if
   the character had never stopped. */
#define MFP_STATE_MAX_SIZE 1244 /* bytes, for a character with four limbs */

/* buffer NULL: *written = the size needed (at most MFP_STATE_MAX_SIZE).
   A capacity below it gives MFP_ERR_BUFFER_TOO_SMALL, with *written the size
   needed and nothing written.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_BUFFER_TOO_SMALL, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_save_state(const mfp_character *ch, void *buffer, size_t capacity, size_t *written);
/* Replaces ch's state (definitions and limb set included) with a saved one.
   MFP_ERR_BAD_STATE, and ch unchanged, on anything malformed: bad magic,
   version or reserved bytes, truncated or extra bytes, a bad checksum, a flag
   byte other than 0/1, a definition or run-time value out of range. The
   loaded character has no debug rays until its next step. A character holds
   only the limbs it has, so a state with more limbs (or with debug rays where
   the character had none) allocates: MFP_ERR_NO_MEMORY, and ch unchanged,
   when the allocator fails.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_BAD_STATE, MFP_ERR_NO_MEMORY, MFP_ERR_IN_STEP. */
MFP_API mfp_status mfp_load_state(mfp_character *ch, const void *buffer, size_t size);
/* A 64-bit hash of the state (its checksum): equal states hash equal on every
   platform. Compare it across clients every frame to detect a desync.
   Returns: MFP_OK, MFP_ERR_NULL. */
MFP_API mfp_status mfp_state_hash(const mfp_character *ch, uint64_t *out);

/* ----------------------------------------------------- two-bone IK on its own */

/* Closed-form two-bone IK (hip -> knee -> ankle, or shoulder -> elbow -> wrist)
   by the law of cosines, in fixed point, with no trigonometry.
   - Bone lengths are kept. The knee lies in the plane of hip, target and
     hint, on the hint's side of the hip-target line. Within 1 cm of that
     line the hint's side is blended with the current knee's, so a hint
     crossing the line cannot flip the knee between frames.
   - A target out of reach gets the leg straight toward it; one closer than
     |thigh - calf| gets it folded toward it. reached is 1 when the solved
     ankle is within 1/1024 m of the target.
   - soften (0..1) removes the knee pop at full extension: past L - s, with
     L = thigh + calf and s = soften * L / 10, the reach used is
     L - s^2 / (s + d - (L - s)) for a target at distance d: it follows d
     with a continuous slope and only approaches L.
   - The rotations are world-space deltas, LEFT-multiplied: the thigh's new
     world rotation is upper_rotation * its old world rotation, and the
     calf's is lower_rotation * its old world rotation (the calf's total
     world delta, not one relative to the thigh: for a local rotation, use
     inverse(new thigh world) * new calf world). Each maps its bone's old
     direction and old bend normal onto the new ones, so the knee stays a
     hinge. upper_rotation * (knee - hip) = solved knee - hip, and
     lower_rotation * (ankle - knee) = solved ankle - solved knee. */
typedef struct mfp_two_bone_input {
    mfp_vec3 hip, knee, ankle;  /* current joint positions; every point within MFP_MAX_LIMB_REACH of hip */
    mfp_vec3 target;            /* where the ankle should go */
    mfp_vec3 hint;              /* the knee bends toward it */
    mfp_fixed soften;           /* 0 off .. 1 */
} mfp_two_bone_input;

typedef struct mfp_two_bone_output {
    mfp_quat upper_rotation;    /* world-space delta for hip->knee (left-multiplied) */
    mfp_quat lower_rotation;    /* world-space delta for knee->ankle (left-multiplied) */
    mfp_vec3 knee, ankle;       /* solved positions */
    int32_t reached;            /* 1: the ankle is within 1/1024 m of the target */
} mfp_two_bone_output;

/* MFP_ERR_RANGE for a position or soften out of range, MFP_ERR_INVALID_ARG
   for a bone of zero length.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE. */
MFP_API mfp_status mfp_solve_two_bone(const mfp_two_bone_input *in, mfp_two_bone_output *out);

/* -------------------------------------------------------- reference ground */

/* A deterministic ray caster over planes, boxes, heightfields and triangle
   meshes, in integer arithmetic: for tests, tools and engines without a
   physics engine. Every shape is on a layer 0..31; a ray sees the layers in
   its mask and reports the nearest hit, with the normal facing the ray. Planes
   and triangles are two-sided; a ray that starts inside a box does not hit it.
   The add functions copy their input; a layer outside 0..31, a bad count or
   index, a zero normal or a non-rotation gives MFP_ERR_INVALID_ARG, and a
   coordinate or size out of range MFP_ERR_RANGE. */
typedef struct mfp_ground mfp_ground;

/* Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_NO_MEMORY. */
MFP_API mfp_status mfp_ground_create(const mfp_allocator *allocator, mfp_ground **out); /* allocator may be NULL */
MFP_API void mfp_ground_destroy(mfp_ground *g); /* NULL is a no-op */
/* normal: any non-zero direction.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE, MFP_ERR_NO_MEMORY. */
MFP_API mfp_status mfp_ground_add_plane(mfp_ground *g, mfp_vec3 point, mfp_vec3 normal, int32_t layer);
/* half_extents > 0 on each axis; rotation as mfp_limb_pose.foot_rotation. A box with a corner
   outside +-MFP_MAX_COORDINATE gives MFP_ERR_RANGE (so every box added can be moved back).
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE, MFP_ERR_NO_MEMORY. */
MFP_API mfp_status mfp_ground_add_box(mfp_ground *g, mfp_vec3 center, mfp_vec3 half_extents, mfp_quat rotation,
                              int32_t layer);
/* A grid of columns x rows heights (each >= 2), y up: vertex (c, r) is at
   origin + (c * cell_size, heights[r * columns + c], r * cell_size). Each cell
   is two triangles split along its (c, r)-(c+1, r+1) diagonal. Copied.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE, MFP_ERR_NO_MEMORY. */
MFP_API mfp_status mfp_ground_add_heightfield(mfp_ground *g, mfp_vec3 origin, mfp_fixed cell_size, int32_t columns,
                                      int32_t rows, const mfp_fixed *heights, int32_t layer);
/* index_count / 3 triangles over vertex_count vertices. Copied.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG, MFP_ERR_RANGE, MFP_ERR_NO_MEMORY. */
MFP_API mfp_status mfp_ground_add_triangles(mfp_ground *g, const mfp_vec3 *vertices, int32_t vertex_count,
                                    const int32_t *indices, int32_t index_count, int32_t layer);
/* Shapes are numbered in the order they were added, from 0, whatever their kind. */

/* 2.0. The velocity (m/s, each component within +-MFP_MAX_LENGTH) that hits on the shape report
   as mfp_hit.surface_velocity: a moving platform. It does not move the shape; the engine (or
   mfp_ground_move_shape) does. Every shape starts at 0.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG (no such shape), MFP_ERR_RANGE. */
MFP_API mfp_status mfp_ground_set_velocity(mfp_ground *g, int32_t shape, mfp_vec3 velocity);
/* 2.0. Moves the shape by delta, for tools and tests that animate a platform. MFP_ERR_RANGE, and
   the shape unmoved, when any of its points would leave +-MFP_MAX_COORDINATE.
   Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_INVALID_ARG (no such shape), MFP_ERR_RANGE. */
MFP_API mfp_status mfp_ground_move_shape(mfp_ground *g, int32_t shape, mfp_vec3 delta);

/* An mfp_raycast_fn: pass it with the ground as user pointer. A ray with radius > 0 sweeps a
   sphere, exactly, in integers: the hit is the first contact of the sphere centred on
   origin + direction * distance, point the contact on the surface and normal the surface's
   normal there (for an edge or a corner, from the contact toward the centre). A sphere that
   starts touching or inside a shape does not hit it (a mesh or a heightfield:
   touching any one of its triangles). Returns non-zero only for NULL arguments
   or a negative count. It only reads the ground: contexts on several threads may cast into one
   ground at once, as long as no shape is being added, moved or given a velocity. */
MFP_API int32_t mfp_ground_raycast(const mfp_ray *rays, mfp_hit *hits, int32_t count, void *ground);

#ifdef __cplusplus
}
#endif

#endif /* MFP_H */

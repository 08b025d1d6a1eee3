/* A rollback's load (capi/STATE_FORMAT.md) brings back, nearly always, the definitions the
   character holds; the library then keeps what it derived from them (the foot's rotation limit's
   tangent, the release angle's cosine, the unit up and forward, the body alignment's limits)
   instead of rebuilding it. Either way the character must step on exactly as one that rebuilt
   them, and as one that never stopped: the same outputs and the same state bytes, frame by frame.
   The scene makes those derived values decide the outputs: a quadruped with align_body on a
   slope steeper than both its rotation limit and its alignment limit, so its feet and body stop
   at the limits, which the geometry gives here independently. Also: the hash is XXH64 of the
   saved bytes, and a corrupt state changes nothing even when its definitions are the character's. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#define XXH_INLINE_ALL
#include <xxhash.h>

#include "double_quat.h"
#include "ground_scene.h"
#include "mfp.h"
#include "quadruped_pose.h"
#include "test_scene.h"

static const int32_t ALL[4] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_LEFT_HAND, MFP_LIMB_RIGHT_HAND};

/* The slope: 20 degrees up along the body, 6 across. */
#define PITCH 20.0
#define ROLL 6.0
/* The tuned definitions' limits, both below the slope's tilt. */
#define ROTATION_LIMIT 10.0
#define ALIGN_LIMIT 8.0

/* Offsets from capi/STATE_FORMAT.md. */
#define PAYLOAD 12
#define ALIGN_LIMIT_AT (PAYLOAD + 31)
#define LIMB(i) (PAYLOAD + 64 + 290 * (i)) /* limb i's settings (the i-th present) */
#define STATE(i) (LIMB(i) + 113)           /* its run-time values */
#define DISABLE_PLANT_ANGLE 5
#define FOOT_LENGTH 49
#define FOOT_HEIGHT 57
#define FOOT_ROTATION_LIMIT 61

enum { LOAD_AT = 12, AFTER = 50 };

static dvec slope(void) { return slope_normal(0, PITCH, ROLL); }

static void tune(mfp_limb_def *d) {
    d->foot_rotation_limit = fx(ROTATION_LIMIT);
    d->disable_plant_angle = fx(20);
    d->up = v3(0, 2, 0); /* not unit: the derived up is its normal */
}

static mfp_pelvis_def tuned_pelvis(void) { return aligning_pelvis(45, ALIGN_LIMIT); }

static mfp_pelvis_def default_pelvis(void) {
    mfp_pelvis_def p;
    mfp_pelvis_def_default(&p);
    return p;
}

/* A quadruped's first `count` limbs on the slope, tuned or at the defaults. */
static void open_on_slope(ground_scene *s, int count, int tuned) {
    ground_scene_open_on_plane(s, ALL, count, tuned ? tune : NULL, slope(), tuned ? tuned_pelvis() : default_pelvis());
}

/* Frame f: the stance on the slope, each paw sliding 8 cm to and fro along the body so that its
   plant holds, drifts and releases. */
static mfp_frame_input frame(int f) {
    mfp_frame_input in = quadruped_on(slope(), 0, DT);
    for (int l = 0; l < 4; ++l) {
        const double x = dbl(in.limbs[l].foot_position.x);
        const double z = dbl(in.limbs[l].foot_position.z) + 0.08 * sin(2 * PI * f / 40 + l * PI / 2);
        set_paw(&in, l, slope(), x, z, body_forward(0));
    }
    return in;
}

static size_t save(mfp_character *ch, uint8_t *buf) {
    size_t n = 0;
    assert_int_equal(mfp_save_state(ch, buf, MFP_STATE_MAX_SIZE, &n), MFP_OK);
    return n;
}

static void put32(uint8_t *p, uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = (uint8_t)(v >> (8 * i));
}

static uint64_t le64(const uint8_t *p) {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= (uint64_t)p[i] << (8 * i);
    return v;
}

/* Rewrites the checksum so that only the field checks (or the definitions' comparison) see a change. */
static void reseal(uint8_t *buf, size_t n) {
    const uint64_t sum = XXH64(buf, n - 8, 0);
    for (int i = 0; i < 8; ++i) buf[n - 8 + i] = (uint8_t)(sum >> (8 * i));
}

/* Steps every character of chars[0..count) from frame `from` for AFTER frames with the same
   inputs; each frame, all give the first one's output and state bytes. */
static void step_alike(mfp_character **chars, int count, int from) {
    for (int f = from; f < from + AFTER; ++f) {
        const mfp_frame_input in = frame(f);
        const mfp_frame_output first = step_character(chars[0], &in);
        uint8_t first_bytes[MFP_STATE_MAX_SIZE], bytes[MFP_STATE_MAX_SIZE];
        const size_t n = save(chars[0], first_bytes);
        for (int c = 1; c < count; ++c) {
            const mfp_frame_output out = step_character(chars[c], &in);
            if (memcmp(&out, &first, sizeof out)) fail_msg("character %d's output differs at frame %d", c, f);
            assert_int_equal(save(chars[c], bytes), n);
            if (memcmp(bytes, first_bytes, n)) fail_msg("character %d's state differs at frame %d", c, f);
        }
    }
}

/* The body's tilt from upright and a hind foot's pitch, in degrees, after the character has
   settled for 60 more frames of the stance. */
static void settle_and_measure(mfp_character *ch, double *body, double *foot_pitch) {
    const mfp_frame_input in = quadruped_on(slope(), 0, DT);
    const mfp_frame_output out = step_character_n(ch, &in, 60);
    *body = dquat_angle_deg(dquat_of(out.body_rotation));
    *foot_pitch = elevation_deg(out.limbs[MFP_LIMB_LEFT_FOOT].ik_rotation, Z_AXIS, Y_AXIS);
}

/* The slope's tilt and pitch along the body, from the geometry alone. */
static double slope_tilt(void) { return acos(slope().y) * 180 / PI; }

/* ------------------------------------------------------------ keeping */

static void a_load_keeping_the_definitions_steps_as_one_that_rebuilt_them(void **state) {
    (void)state;
    ground_scene never, kept, rebuilt, other_limbs;
    open_on_slope(&never, 4, 1);
    open_on_slope(&kept, 4, 1);
    open_on_slope(&rebuilt, 4, 0);     /* the same limbs at the defaults: rebuilt in place */
    open_on_slope(&other_limbs, 2, 0); /* two limbs: new storage, rebuilt */
    uint8_t at_k[MFP_STATE_MAX_SIZE];
    size_t n = 0;
    for (int f = 0; f < LOAD_AT + 9; ++f) {
        const mfp_frame_input in = frame(f);
        if (f == LOAD_AT) n = save(kept.ch, at_k);
        if (f < LOAD_AT) step_character(never.ch, &in);
        step_character(kept.ch, &in); /* nine frames past the save, which the load takes back */
    }
    assert_int_equal(mfp_load_state(kept.ch, at_k, n), MFP_OK);
    assert_int_equal(mfp_load_state(rebuilt.ch, at_k, n), MFP_OK);
    assert_int_equal(mfp_load_state(other_limbs.ch, at_k, n), MFP_OK);
    mfp_character *chars[] = {never.ch, kept.ch, rebuilt.ch, other_limbs.ch};
    step_alike(chars, 4, LOAD_AT);
    /* The limits decided the outputs: the tuned ones, below the slope's tilt, hold the body and
       the feet (at the defaults, 30 and 45 degrees, neither would bind). */
    assert_true(slope_tilt() > ALIGN_LIMIT + 5 && PITCH > ROTATION_LIMIT + 5);
    for (int c = 0; c < 4; ++c) {
        double body, foot_pitch;
        settle_and_measure(chars[c], &body, &foot_pitch);
        assert_near(body, ALIGN_LIMIT, ANGLE_TOL);
        assert_near(foot_pitch, ROTATION_LIMIT, 0.5);
    }
    ground_scene_close(&never);
    ground_scene_close(&kept);
    ground_scene_close(&rebuilt);
    ground_scene_close(&other_limbs);
}

/* A state whose bytes hold a changed definition, loaded into the character that held the old one
   and into a fresh one: both rebuild, and step alike. */
static void load_changed(const uint8_t *bytes, size_t n, int from, double *body, double *foot_pitch) {
    ground_scene held, fresh;
    open_on_slope(&held, 4, 1);
    open_on_slope(&fresh, 4, 0);
    for (int f = 0; f < from; ++f) {
        const mfp_frame_input in = frame(f);
        step_character(held.ch, &in);
    }
    assert_int_equal(mfp_load_state(held.ch, bytes, n), MFP_OK);
    assert_int_equal(mfp_load_state(fresh.ch, bytes, n), MFP_OK);
    mfp_character *chars[] = {fresh.ch, held.ch};
    step_alike(chars, 2, from);
    settle_and_measure(held.ch, body, foot_pitch);
    ground_scene_close(&held);
    ground_scene_close(&fresh);
}

static void a_load_changing_a_definition_rebuilds_it(void **state) {
    (void)state;
    ground_scene s;
    open_on_slope(&s, 4, 1);
    for (int f = 0; f < LOAD_AT; ++f) {
        const mfp_frame_input in = frame(f);
        step_character(s.ch, &in);
    }
    uint8_t good[MFP_STATE_MAX_SIZE], changed[MFP_STATE_MAX_SIZE];
    const size_t n = save(s.ch, good);
    ground_scene_close(&s);
    double body, foot_pitch;

    /* A wider alignment limit: the body turns on to the slope's tilt, past the old limit. */
    memcpy(changed, good, n);
    put32(changed + ALIGN_LIMIT_AT, (uint32_t)fx(30));
    reseal(changed, n);
    load_changed(changed, n, LOAD_AT, &body, &foot_pitch);
    assert_near(body, slope_tilt(), 0.2);

    /* A wider rotation limit on every limb: the feet pitch on with the slope. */
    memcpy(changed, good, n);
    for (int l = 0; l < 4; ++l) put32(changed + LIMB(l) + FOOT_ROTATION_LIMIT, (uint32_t)fx(45));
    reseal(changed, n);
    load_changed(changed, n, LOAD_AT, &body, &foot_pitch);
    assert_near(body, ALIGN_LIMIT, ANGLE_TOL);
    assert_true(foot_pitch > ROTATION_LIMIT + 5);

    /* A lower foot (nothing derived from it) and a wider release angle on one limb. */
    memcpy(changed, good, n);
    put32(changed + LIMB(2) + FOOT_HEIGHT, (uint32_t)fx(0.08));
    put32(changed + LIMB(3) + DISABLE_PLANT_ANGLE, (uint32_t)fx(90));
    reseal(changed, n);
    load_changed(changed, n, LOAD_AT, &body, &foot_pitch);
    assert_near(body, ALIGN_LIMIT, ANGLE_TOL);
    assert_near(foot_pitch, ROTATION_LIMIT, 0.5);
}

static void a_load_changing_the_limb_set_steps_as_a_fresh_character(void **state) {
    (void)state;
    for (int limbs = 3; limbs <= 4; ++limbs) {
        /* A state of `limbs` tuned limbs into tuned characters of the other count and fresh ones. */
        ground_scene source, other, fresh;
        open_on_slope(&source, limbs, 1);
        open_on_slope(&other, 7 - limbs, 1);
        open_on_slope(&fresh, 4, 0);
        for (int f = 0; f < LOAD_AT; ++f) {
            const mfp_frame_input in = frame(f);
            step_character(source.ch, &in);
            step_character(other.ch, &in);
        }
        uint8_t bytes[MFP_STATE_MAX_SIZE];
        const size_t n = save(source.ch, bytes);
        assert_int_equal(mfp_load_state(other.ch, bytes, n), MFP_OK);
        assert_int_equal(mfp_load_state(fresh.ch, bytes, n), MFP_OK);
        mfp_character *chars[] = {source.ch, other.ch, fresh.ch};
        step_alike(chars, 3, LOAD_AT);
        ground_scene_close(&source);
        ground_scene_close(&other);
        ground_scene_close(&fresh);
    }
}

/* ----------------------------------------------------------------- hash */

static void expect_hash_is_checksum(mfp_character *ch, size_t expected_size) {
    uint8_t bytes[MFP_STATE_MAX_SIZE];
    const size_t n = save(ch, bytes);
    assert_int_equal(n, expected_size);
    const uint64_t sum = XXH64(bytes, n - 8, 0);
    assert_true(le64(bytes + n - 8) == sum);
    assert_true(hash_of(ch) == sum);
}

static void the_hash_is_xxh64_of_the_saved_bytes(void **state) {
    (void)state;
    const size_t biped = 12 + 64 + 2 * 290 + 8, quadruped = 12 + 64 + 4 * 290 + 8;
    ground_scene two, four;
    open_on_slope(&two, 2, 0);
    open_on_slope(&four, 4, 1);
    expect_hash_is_checksum(two.ch, biped);
    expect_hash_is_checksum(four.ch, quadruped);
    for (int f = 0; f < 30; ++f) {
        const mfp_frame_input in = frame(f);
        step_character(two.ch, &in);
        step_character(four.ch, &in);
        expect_hash_is_checksum(two.ch, biped);
        expect_hash_is_checksum(four.ch, quadruped);
    }
    /* After a new definition and a new pelvis. */
    mfp_limb_def d;
    mfp_limb_def_default(&d, MFP_LIMB_RIGHT_HAND);
    d.foot_height = fx(0.12);
    d.debug_rays = 1;
    assert_int_equal(mfp_set_limb_def(four.ch, &d), MFP_OK);
    expect_hash_is_checksum(four.ch, quadruped);
    mfp_pelvis_def p = tuned_pelvis();
    p.align_limit = fx(25);
    set_pelvis_def(two.ch, &p);
    expect_hash_is_checksum(two.ch, biped);
    ground_scene_close(&two);
    ground_scene_close(&four);
}

/* ------------------------------------------------------------ bad states */

static void expect_rejected(mfp_character *ch, const uint8_t *buf, size_t n, const char *what) {
    const uint64_t before = hash_of(ch);
    const mfp_status s = mfp_load_state(ch, buf, n);
    if (s != MFP_ERR_BAD_STATE) fail_msg("%s: status %s, expected MFP_ERR_BAD_STATE", what, mfp_status_name(s));
    assert_true(hash_of(ch) == before);
}

/* The character that saved the state, a few frames on (its definitions still the state's, so
   the load compares them and would keep them), refuses every corruption, and steps on as a twin
   that never saw any of it. */
static void a_corrupt_state_changes_nothing_when_the_definitions_match(void **state) {
    (void)state;
    ground_scene s, twin;
    open_on_slope(&s, 4, 1);
    open_on_slope(&twin, 4, 1);
    uint8_t good[MFP_STATE_MAX_SIZE], bad[MFP_STATE_MAX_SIZE];
    size_t n = 0;
    for (int f = 0; f < LOAD_AT + 5; ++f) {
        const mfp_frame_input in = frame(f);
        if (f == LOAD_AT) n = save(s.ch, good);
        step_character(s.ch, &in);
        step_character(twin.ch, &in);
    }
    struct {
        const char *what;
        size_t offset;
        uint32_t value;
        int width; /* bytes; 0: flip the byte's low bit without resealing */
    } edits[] = {
        {"a flipped bit in the last limb's run-time values", STATE(3) + 20, 0, 0},
        {"a flipped bit in the first limb's settings", LIMB(0) + FOOT_HEIGHT, 0, 0},
        {"the last limb's ik weight 1.5", STATE(3) + 1, (uint32_t)fx(1.5), 4},
        {"the last limb planted 2", STATE(3) + 18 + 40 + 24, 2, 1},
        {"the second limb's foot_length 0", LIMB(1) + FOOT_LENGTH, 0, 4},
        {"the third limb's rotation limit 90", LIMB(2) + FOOT_ROTATION_LIMIT, (uint32_t)fx(90), 4},
        {"the pelvis's align_limit 91", ALIGN_LIMIT_AT, (uint32_t)fx(91), 4},
        {"a limb mask naming three limbs", PAYLOAD + 63, 7, 1},
    };
    for (size_t e = 0; e < sizeof edits / sizeof edits[0]; ++e) {
        memcpy(bad, good, n);
        uint8_t *p = bad + edits[e].offset;
        if (edits[e].width == 0) p[0] ^= 1;
        else if (edits[e].width == 4) put32(p, edits[e].value);
        else p[0] = (uint8_t)edits[e].value;
        if (edits[e].width) reseal(bad, n);
        expect_rejected(s.ch, bad, n, edits[e].what);
    }
    expect_rejected(s.ch, good, n - 1, "one byte short");
    mfp_character *chars[] = {twin.ch, s.ch};
    step_alike(chars, 2, LOAD_AT + 5);
    ground_scene_close(&s);
    ground_scene_close(&twin);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_load_keeping_the_definitions_steps_as_one_that_rebuilt_them),
        cmocka_unit_test(a_load_changing_a_definition_rebuilds_it),
        cmocka_unit_test(a_load_changing_the_limb_set_steps_as_a_fresh_character),
        cmocka_unit_test(the_hash_is_xxh64_of_the_saved_bytes),
        cmocka_unit_test(a_corrupt_state_changes_nothing_when_the_definitions_match),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

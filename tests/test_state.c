/* State save/load/hash (capi/STATE_FORMAT.md): the documented bytes,
   rollback (GGPO style), and the rejection of anything malformed. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#define XXH_INLINE_ALL
#include <xxhash.h>

#include "mfp.h"
#include "test_scene.h"

static const int32_t ALL[4] = {0, 1, 2, 3};

static void tune_rich(mfp_limb_def *d) {
    d->solve_leg = d->limb < 2;
    d->leg_soften = fx(0.25);
    d->auto_extra_ray_distance = d->limb == 1;
    d->debug_rays = 1;
    d->ik_hint_offset = v3(0.01 * d->limb, 0, 0.2);
    /* The 2.0 settings, so that rollback covers what they keep from step to step. */
    d->foot_radius = fx(0.02);
    d->height_smoothing_time = fx(0.05);
    d->rotation_smoothing_time = fx(0.04);
    d->sole_on_slope = 1;
    d->disable_plant_speed = fx(3);
    d->transition_curve = d->limb == 1;
}

/* Flat ground, then a 0.2 m step up at z > 1, then a slope beyond z = 2. */
static void build(test_world *w) {
    test_world_add_plane(w, 0, 0, 0, 0, 1, 0, 0);
    test_world_limit_last(w, -10, 1);
    test_world_add_plane(w, 0, 0.2, 0, 0, 1, 0, 0);
    test_world_limit_last(w, 1, 2);
    test_world_add_plane(w, 0, 0.2, 2, 0, 1, -0.25, 0);
    test_world_limit_last(w, 2, 10);
}

static mfp_frame_input walk(int frame) {
    double t = frame * DT;
    double z = 0.6 * t;
    mfp_frame_input in = test_frame(DT, v3(0, 0, z), quat_axis_angle(0, 1, 0, 0));
    in.root_position = v3(0, 0, z);
    for (int l = 0; l < 4; ++l) {
        double phase = 2 * PI * t + l * PI / 2;
        double ground = z < 1 ? 0 : (z < 2 ? 0.2 : 0.2 + 0.25 * (z - 2));
        double lift = sin(phase) > 0.3 ? 0.2 * (sin(phase) - 0.3) : 0;
        test_frame_set_limb(&in, l, v3(l % 2 ? 0.1 : -0.1, ground + 0.08 + lift, z + 0.2 * cos(phase)),
                            quat_axis_angle(0, 1, 0, 15 * sin(phase)));
        in.limbs[l].hip_position.y = fx(ground + 0.9);
    }
    return in;
}

typedef struct rig {
    scene s;
} rig;

static void rig_open(rig *r, int limbs) {
    scene_open(&r->s, ALL, limbs, tune_rich);
    build(&r->s.world);
    mfp_pelvis_def p;
    mfp_pelvis_def_default(&p);
    p.adjust_vertically = 1;
    p.damp = 1;
    p.max_leg_length = fx(0.8);
    p.max_offset = fx(0.25);
    p.damp_time = fx(0.3);
    p.align_body = 1;
    p.align_speed = fx(45);
    p.align_limit = fx(20);
    assert_int_equal(mfp_set_pelvis_def(r->s.ch, &p), MFP_OK);
}

static size_t save(mfp_character *ch, uint8_t *buf) {
    size_t n = 0;
    assert_int_equal(mfp_save_state(ch, buf, MFP_STATE_MAX_SIZE, &n), MFP_OK);
    return n;
}

/* Offsets from capi/STATE_FORMAT.md. */
#define PAYLOAD 12
#define LIMB0 (PAYLOAD + 64) /* the first limb's settings */
#define STATE0 (LIMB0 + 113) /* its run-time values */

static uint32_t le32(const uint8_t *p) { return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24; }

/* ------------------------------------------------------------------ bytes */

static void the_bytes_are_as_documented(void **state) {
    (void)state;
    for (int limbs = 1; limbs <= 4; ++limbs) {
        rig r;
        rig_open(&r, limbs);
        assert_int_equal(mfp_set_layer_mask(r.s.ch, 0xA1B2C3D4u), MFP_OK);
        size_t needed = 0;
        assert_int_equal(mfp_save_state(r.s.ch, NULL, 0, &needed), MFP_OK);
        assert_int_equal(needed, 12 + 64 + 290 * (size_t)limbs + 8);
        uint8_t buf[MFP_STATE_MAX_SIZE];
        size_t n = 0;
        assert_int_equal(mfp_save_state(r.s.ch, buf, needed - 1, &n), MFP_ERR_BUFFER_TOO_SMALL);
        assert_int_equal(n, needed);
        assert_int_equal(save(r.s.ch, buf), needed);
        assert_memory_equal(buf, "MFPS", 4);
        assert_int_equal(buf[4] | buf[5] << 8, 2); /* version */
        assert_int_equal(buf[6] | buf[7] << 8, 0);
        assert_int_equal(le32(buf + 8), needed - 20);
        assert_int_equal(le32(buf + 12), 0xA1B2C3D4u);       /* layer mask */
        assert_int_equal(buf[16], 1);                        /* pelvis adjust */
        assert_int_equal(buf[17], 1);                        /* damp */
        assert_int_equal(le32(buf + 18), (uint32_t)fx(0.8)); /* max leg */
        assert_int_equal(le32(buf + PAYLOAD + 18), (uint32_t)fx(0.25)); /* max_offset, the first 2.0 pelvis field */
        assert_int_equal(le32(buf + PAYLOAD + 22), (uint32_t)fx(0.3));  /* damp_time */
        assert_int_equal(buf[PAYLOAD + 26], 1);                         /* align_body */
        assert_int_equal(le32(buf + PAYLOAD + 27), (uint32_t)fx(45));   /* align_speed */
        assert_int_equal(le32(buf + PAYLOAD + 31), (uint32_t)fx(20));   /* align_limit */
        assert_int_equal(le32(buf + PAYLOAD + 59), (uint32_t)fx(1));     /* body_rotation.w, after the pelvis offset */
        assert_int_equal(buf[PAYLOAD + 63], (1u << limbs) - 1);        /* limb mask */
        /* The first limb's settings: plant_foot, the release distance, ... */
        assert_int_equal(buf[LIMB0], 1);
        assert_int_equal(le32(buf + LIMB0 + 1), (uint32_t)fx(0.30));
        assert_int_equal(le32(buf + LIMB0 + 49), (uint32_t)fx(0.22)); /* foot_length */
        assert_int_equal(buf[LIMB0 + 86], 1);                         /* debug_rays */
        assert_int_equal(le32(buf + LIMB0 + 92), (uint32_t)fx(0.02)); /* foot_radius, the first 2.0 setting */
        assert_int_equal(le32(buf + LIMB0 + 100), (uint32_t)fx(0.04)); /* rotation_smoothing_time */
        assert_int_equal(buf[LIMB0 + 104], 1);                        /* sole_on_slope */
        assert_int_equal(le32(buf + LIMB0 + 105), (uint32_t)fx(3));   /* disable_plant_speed */
        assert_int_equal(le32(buf + LIMB0 + 109), 0);                 /* transition_curve */
        assert_int_equal(buf[STATE0], 1);                             /* active */
        uint64_t sum = XXH64(buf, needed - 8, 0), stored = 0;
        for (int i = 0; i < 8; ++i) stored |= (uint64_t)buf[needed - 8 + i] << (8 * i);
        assert_true(sum == stored);
        assert_true(hash_of(r.s.ch) == stored);
        scene_close(&r.s);
    }
}

/* --------------------------------------------------------------- rollback */

static void rollback_every_frame_resimulates_identically(void **state) {
    (void)state;
    rig r;
    rig_open(&r, 4);
    uint8_t buf[MFP_STATE_MAX_SIZE];
    int planted = 0;
    for (int frame = 0; frame < 400; ++frame) {
        mfp_frame_input in = walk(frame);
        const size_t n = save(r.s.ch, buf);
        mfp_frame_output first = step(&r.s, &in);
        const uint64_t h1 = hash_of(r.s.ch);
        assert_int_equal(mfp_load_state(r.s.ch, buf, n), MFP_OK);
        mfp_frame_output again = step(&r.s, &in);
        assert_true(hash_of(r.s.ch) == h1);
        assert_memory_equal(&first, &again, sizeof first);
        for (int l = 0; l < 4; ++l) planted += (first.limbs[l].flags & MFP_FLAG_PLANTED) != 0;
    }
    assert_true(planted > 100);
    scene_close(&r.s);
}

static void a_state_loaded_elsewhere_replays_the_same_hashes(void **state) {
    (void)state;
    enum { K = 150, N = 250 };
    rig a, b;
    rig_open(&a, 4);
    rig_open(&b, 2); /* a different limb set: loading replaces it */
    uint64_t hashes[K + N];
    mfp_frame_output outs[K + N];
    uint8_t at_k[MFP_STATE_MAX_SIZE];
    size_t n = 0;
    for (int frame = 0; frame < K + N; ++frame) {
        if (frame == K) n = save(a.s.ch, at_k);
        mfp_frame_input in = walk(frame);
        outs[frame] = step(&a.s, &in);
        hashes[frame] = hash_of(a.s.ch);
    }
    assert_int_equal(mfp_load_state(b.s.ch, at_k, n), MFP_OK);
    int32_t count = -1;
    assert_int_equal(mfp_get_debug_rays(b.s.ch, NULL, 0, &count), MFP_OK);
    assert_int_equal(count, 0); /* debug rays are not state */
    for (int frame = K; frame < K + N; ++frame) {
        mfp_frame_input in = walk(frame);
        mfp_frame_output o = step(&b.s, &in);
        assert_memory_equal(&o, &outs[frame], sizeof o);
        assert_true(hash_of(b.s.ch) == hashes[frame]);
    }
    /* Equal states hash equal; a different one does not. */
    assert_true(hash_of(a.s.ch) == hash_of(b.s.ch));
    assert_int_equal(mfp_set_plant_blend_weight(b.s.ch, 0, fx(0.5)), MFP_OK);
    assert_true(hash_of(a.s.ch) != hash_of(b.s.ch));
    scene_close(&a.s);
    scene_close(&b.s);
}

/* ------------------------------------------------------------ bad states */

/* Rewrites the checksum so that only the field check can catch a change. */
static void reseal(uint8_t *buf, size_t n) {
    uint64_t sum = XXH64(buf, n - 8, 0);
    for (int i = 0; i < 8; ++i) buf[n - 8 + i] = (uint8_t)(sum >> (8 * i));
}

static void put32(uint8_t *p, uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = (uint8_t)(v >> (8 * i));
}

static void expect_rejected(mfp_character *ch, const uint8_t *buf, size_t n, const char *what) {
    const uint64_t before = hash_of(ch);
    mfp_status s = mfp_load_state(ch, buf, n);
    if (s != MFP_ERR_BAD_STATE) fail_msg("%s: status %s, expected MFP_ERR_BAD_STATE", what, mfp_status_name(s));
    assert_true(hash_of(ch) == before);
}

static void malformed_states_are_rejected_and_change_nothing(void **state) {
    (void)state;
    rig r, target;
    rig_open(&r, 2);
    rig_open(&target, 3);
    for (int frame = 0; frame < 90; ++frame) {
        mfp_frame_input in = walk(frame);
        step(&r.s, &in);
        step(&target.s, &in);
    }
    uint8_t good[MFP_STATE_MAX_SIZE], bad[MFP_STATE_MAX_SIZE + 4];
    const size_t n = save(r.s.ch, good);
    mfp_character *t = target.s.ch;

    assert_int_equal(mfp_load_state(NULL, good, n), MFP_ERR_NULL);
    assert_int_equal(mfp_load_state(t, NULL, n), MFP_ERR_NULL);
    assert_int_equal(mfp_state_hash(t, NULL), MFP_ERR_NULL);
    size_t w;
    assert_int_equal(mfp_save_state(NULL, good, n, &w), MFP_ERR_NULL);
    assert_int_equal(mfp_save_state(r.s.ch, good, n, NULL), MFP_ERR_NULL);

    for (size_t len = 0; len < n; ++len) expect_rejected(t, good, len, "truncated");
    memcpy(bad, good, n);
    bad[n] = 0;
    expect_rejected(t, bad, n + 1, "an extra byte");
    /* Any flipped bit anywhere: the header checks or the checksum catch it. */
    for (size_t i = 0; i < n; ++i) {
        memcpy(bad, good, n);
        bad[i] ^= (uint8_t)(1u << (i % 8));
        expect_rejected(t, bad, n, "a flipped bit");
    }
    struct {
        const char *what;
        size_t offset;
        uint32_t value;
        int width;
    } fields[] = {
        {"bad magic", 0, 0x5350464E, 4},
        {"version 1 (a 1.x state)", 4, 1, 2},
        {"version 3", 4, 3, 2},
        {"reserved 1", 6, 1, 2},
        {"pelvis flag 2", PAYLOAD + 4, 2, 1},
        {"min leg above max", PAYLOAD + 10, (uint32_t)fx(2), 4},
        {"pelvis speed -1", PAYLOAD + 14, (uint32_t)-1, 4},
        {"max_offset -1 raw", PAYLOAD + 18, (uint32_t)-1, 4},
        {"damp_time beyond the longest length", PAYLOAD + 22, (uint32_t)fx(20000), 4},
        {"align_body 2", PAYLOAD + 26, 2, 1},
        {"align_speed 3601", PAYLOAD + 27, (uint32_t)fx(3601), 4},
        {"align_limit 91", PAYLOAD + 31, (uint32_t)fx(91), 4},
        {"body rotation zero", PAYLOAD + 47, 0, 16},
        {"limb mask 0", PAYLOAD + 63, 0, 1},
        {"limb mask 16", PAYLOAD + 63, 16, 1},
        {"limb mask naming 3 limbs", PAYLOAD + 63, 7, 1},
        {"plant_foot 2", LIMB0, 2, 1},
        {"forward zero", LIMB0 + 9, 0, 0},
        {"foot_length 0", LIMB0 + 49, 0, 4},
        {"rotation limit 90", LIMB0 + 61, (uint32_t)fx(90), 4},
        {"debug_rays 3", LIMB0 + 86, 3, 1},
        {"foot_radius above foot_height", LIMB0 + 92, (uint32_t)fx(0.2), 4},
        {"height smoothing -1 raw", LIMB0 + 96, (uint32_t)-1, 4},
        {"sole_on_slope 2", LIMB0 + 104, 2, 1},
        {"disable_plant_speed 65", LIMB0 + 105, (uint32_t)fx(65), 4},
        {"transition_curve 2", LIMB0 + 109, 2, 4},
        {"active 7", STATE0, 7, 1},
        {"ik weight 1.5", STATE0 + 1, (uint32_t)fx(1.5), 4},
        {"negative blend speed", STATE0 + 13, (uint32_t)fx(-1), 4},
        {"held position beyond the world", STATE0 + 18, (uint32_t)fx(20000), 4},
        {"held rotation zero", STATE0 + 30, 0, 16},
        {"planted 2", STATE0 + 18 + 40 + 24, 2, 1},
        {"plantedness 2", STATE0 + 18 + 40 + 24 + 2, (uint32_t)fx(2), 4},
        {"carry remainder 2^15 + 1", STATE0 + 152, 32769, 4},
        {"carry remainder -2^15 - 1", STATE0 + 160, (uint32_t)-32769, 4},
        {"has a last FK ankle 2", STATE0 + 164, 2, 1},
        {"last FK ankle beyond the world", STATE0 + 169, (uint32_t)fx(-20000), 4},
    };
    for (size_t f = 0; f < sizeof fields / sizeof fields[0]; ++f) {
        memcpy(bad, good, n);
        uint8_t *p = bad + fields[f].offset;
        if (fields[f].width == 0) memset(p, 0, 12);            /* a whole vec3 */
        else if (fields[f].width == 16) memset(p, 0, 16);      /* a whole quat */
        else if (fields[f].width == 4) put32(p, fields[f].value);
        else if (fields[f].width == 2) p[0] = (uint8_t)fields[f].value, p[1] = 0;
        else p[0] = (uint8_t)fields[f].value;
        reseal(bad, n);
        expect_rejected(t, bad, n, fields[f].what);
    }
    /* The target still steps exactly as a twin that never saw any of it. */
    rig twin;
    rig_open(&twin, 3);
    for (int frame = 0; frame < 90; ++frame) {
        mfp_frame_input in = walk(frame);
        step(&twin.s, &in);
    }
    for (int frame = 90; frame < 150; ++frame) {
        mfp_frame_input in = walk(frame);
        mfp_frame_output a = step(&target.s, &in), b = step(&twin.s, &in);
        assert_memory_equal(&a, &b, sizeof a);
    }
    /* And the untouched bytes still load. */
    assert_int_equal(mfp_load_state(t, good, n), MFP_OK);
    assert_true(hash_of(t) == hash_of(r.s.ch));
    scene_close(&r.s);
    scene_close(&target.s);
    scene_close(&twin.s);
}

/* A state may hold any body rotation within 10% of unit length (capi/STATE_FORMAT.md). One that
   cannot turn (align_speed 0) toward its target (a biped's: the identity) is kept as it is, and
   still comes out a unit quaternion, as every output rotation does. */
static void a_loaded_body_rotation_comes_out_unit(void **state) {
    (void)state;
    rig r;
    rig_open(&r, 2);
    mfp_pelvis_def p;
    mfp_pelvis_def_default(&p);
    assert_int_equal(mfp_get_pelvis_def(r.s.ch, &p), MFP_OK);
    p.align_speed = 0;
    assert_int_equal(mfp_set_pelvis_def(r.s.ch, &p), MFP_OK);
    uint8_t buf[MFP_STATE_MAX_SIZE];
    const size_t n = save(r.s.ch, buf);
    /* 15 degrees about x (within the rig's 20 degree limit), 5% long. */
    const double half = 7.5 * PI / 180, scale = 1.05;
    put32(buf + PAYLOAD + 47, (uint32_t)fx(scale * sin(half)));
    put32(buf + PAYLOAD + 51, 0);
    put32(buf + PAYLOAD + 55, 0);
    put32(buf + PAYLOAD + 59, (uint32_t)fx(scale * cos(half)));
    reseal(buf, n);
    assert_int_equal(mfp_load_state(r.s.ch, buf, n), MFP_OK);
    mfp_frame_input in = walk(0);
    const mfp_frame_output out = step(&r.s, &in);
    const mfp_quat b = out.body_rotation;
    const double x = dbl(b.x), y = dbl(b.y), z = dbl(b.z), w = dbl(b.w);
    const double length = sqrt(x * x + y * y + z * z + w * w);
    if (fabs(length - 1) > 4.0 / 65536) fail_msg("body_rotation's length %.6f", length);
    /* It did not turn: still 15 degrees about x. */
    assert_true(fabs(2 * atan2(x, w) * 180 / PI - 15) < 0.01);
    scene_close(&r.s);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_bytes_are_as_documented),
        cmocka_unit_test(rollback_every_frame_resimulates_identically),
        cmocka_unit_test(a_state_loaded_elsewhere_replays_the_same_hashes),
        cmocka_unit_test(malformed_states_are_rejected_and_change_nothing),
        cmocka_unit_test(a_loaded_body_rotation_comes_out_unit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* The 2.0 pelvis controls (mfp.h above mfp_pelvis_def): max_offset caps the offset, damp_time sets
   damp's ease, their defaults are 1.x's, and every new field is range-checked. Two feet on an
   analytic ground, the right one over a dip; the expected offsets are closed forms in double. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "double_quat.h"
#include "ground_scene.h"
#include "mfp.h"
#include "pelvis_geometry.h"
#include "test_scene.h"

static const int32_t FEET[2] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT};
static const dvec UP = {0, 1, 0};
#define HALF_MM 0.0005
#define DIP 0.5 /* under the right foot */

static void tune_reach_the_dip(mfp_limb_def *d) { d->extra_ray_distance = fx(DIP + 0.1); }

/* The floor y = 0 under the left foot (z < 0.5), y = -DIP under the right; both feet 0.09 above
   the floor and the hips at 0.95, so the right leg needs the pelvis 0.355 m lower. */
static mfp_frame_input open_over_the_dip(scene *s) {
    scene_open(s, FEET, 2, tune_reach_the_dip);
    test_world_add_plane(&s->world, 0, 0, 0, 0, 1, 0, 0);
    test_world_limit_last(&s->world, -1, 0.5);
    test_world_add_plane(&s->world, 0, -DIP, 0, 0, 1, 0, 0);
    test_world_limit_last(&s->world, 0.5, 2);
    mfp_frame_input in = standing_at(0, 0.09, 0);
    test_frame_set_limb(&in, MFP_LIMB_RIGHT_FOOT, v3(0.1, 0.09, 1.0), quat_axis_angle(0, 1, 0, 0));
    in.limbs[MFP_LIMB_LEFT_FOOT].hip_position = v3(0, 0.95, 0.05);
    in.limbs[MFP_LIMB_RIGHT_FOOT].hip_position = v3(0.1, 0.95, 0.9);
    return in;
}

/* The lowering the right leg needs (its target is DIP - 0.1 under the floor), from the geometry. */
static double needed_lowering(void) {
    const double s = offset_for_leg_length(dvec_make(0, 0.95 + DIP - 0.1, -0.1), UP, 1.0);
    /* The left leg (0.85 long) stays above min_leg_length 0.2 at that: no cap from it. */
    assert_true(0.85 - s > 0.2);
    return s;
}

static mfp_pelvis_def pelvis_on(int damp, double speed) {
    mfp_pelvis_def p;
    mfp_pelvis_def_default(&p);
    p.adjust_vertically = 1;
    p.damp = damp;
    p.adjust_speed = fx(speed);
    return p;
}

static double offset_length(const mfp_frame_output *o) { return dvec_length(dvec_of(o->pelvis_offset)); }

/* The feet faded in and settled with the pelvis off, so that its target is fixed from the start. */
static void settle_feet(scene *s, const mfp_frame_input *in, mfp_pelvis_def pelvis) {
    mfp_pelvis_def off = pelvis;
    off.adjust_vertically = 0;
    set_pelvis_def(s->ch, &off);
    settle(s, in);
    set_pelvis_def(s->ch, &pelvis);
}

/* ------------------------------------------------------------- max_offset */

/* With max_offset 0.1 the offset never grows past 0.1 and ends there, straight down; with 0 (no
   cap) or a cap above the need it reaches the closed form, as in 1.x. */
static void max_offset_caps_the_offset(void **state) {
    (void)state;
    const double caps[3] = {0.1, 0, 0.6};
    for (int i = 0; i < 3; ++i) {
        scene s;
        const mfp_frame_input in = open_over_the_dip(&s);
        mfp_pelvis_def p = pelvis_on(0, 1.0);
        p.max_offset = fx(caps[i]);
        set_pelvis_def(s.ch, &p);
        mfp_frame_output out = test_output();
        for (int n = 0; n < 90; ++n) {
            out = step(&s, &in);
            if (caps[i] > 0) assert_true(offset_length(&out) <= caps[i] + ULP);
        }
        const double expected = caps[i] > 0 && caps[i] < needed_lowering() ? caps[i] : needed_lowering();
        assert_int_equal(out.pelvis_offset.x, 0);
        assert_int_equal(out.pelvis_offset.z, 0);
        assert_near(dbl(out.pelvis_offset.y), -expected, caps[i] == 0.1 ? 2 * ULP : HALF_MM);
        scene_close(&s);
    }
}

/* A cap set while the offset is larger shortens the applied offset itself at the next step. */
static void a_lower_cap_shortens_the_applied_offset_at_once(void **state) {
    (void)state;
    scene s;
    const mfp_frame_input in = open_over_the_dip(&s);
    mfp_pelvis_def p = pelvis_on(0, 1.0);
    set_pelvis_def(s.ch, &p);
    mfp_frame_output out = test_output();
    for (int n = 0; n < 90; ++n) out = step(&s, &in);
    assert_near(offset_length(&out), needed_lowering(), HALF_MM);
    p.max_offset = fx(0.05);
    set_pelvis_def(s.ch, &p);
    for (int n = 0; n < 10; ++n) {
        out = step(&s, &in);
        assert_true(offset_length(&out) <= 0.05 + ULP);
    }
    assert_near(dbl(out.pelvis_offset.y), -0.05, 2 * ULP);
    scene_close(&s);
}

/* -------------------------------------------------------------- damp_time */

/* From 0 down to `target` (m), with damp: each step covers min(adjust_speed * dt,
   remaining * dt / damp_time), so the remaining distance falls linearly while the speed binds and
   then by (1 - dt / damp_time) a step. Checked against the previous output (each step's rule) and
   against the series worked out from the closed-form target alone. */
static void assert_damped_series(scene *s, const mfp_frame_input *in, double speed, double damp_time,
                                 double target) {
    const double dt = dbl(in->dt);
    double series = target, previous = target;
    int linear = 0, eased = 0;
    for (int n = 1; n <= 240 && previous > 64 * ULP; ++n) {
        const mfp_frame_output out = step(s, in);
        assert_int_equal(out.pelvis_offset.x, 0);
        assert_int_equal(out.pelvis_offset.z, 0);
        const double remaining = target + dbl(out.pelvis_offset.y);
        const double rule = fmin(speed * dt, previous * dt / damp_time);
        assert_near(remaining, previous - rule, 3 * ULP);
        series -= fmin(speed * dt, series * dt / damp_time);
        assert_near(remaining, series, 16 * ULP);
        if (speed * dt < previous * dt / damp_time) linear++; else eased++;
        previous = remaining;
    }
    assert_true(linear >= 3 && eased >= 8); /* both regimes were seen */
    assert_true(previous <= 64 * ULP);
}

/* damp_time 0.3 and 0.05 s: the ease follows each one's series. */
static void damp_time_sets_the_ease(void **state) {
    (void)state;
    const double times[2] = {0.3, 0.05};
    for (int i = 0; i < 2; ++i) {
        scene s;
        const mfp_frame_input in = open_over_the_dip(&s);
        mfp_pelvis_def p = pelvis_on(1, 1.0);
        p.damp_time = fx(times[i]);
        settle_feet(&s, &in, p);
        assert_damped_series(&s, &in, 1.0, dbl(p.damp_time), needed_lowering());
        scene_close(&s);
    }
}

/* With damp the offset eases in toward the capped target (0.2 of the 0.355 needed), not the
   uncapped one. */
static void damp_eases_toward_the_capped_target(void **state) {
    (void)state;
    scene s;
    const mfp_frame_input in = open_over_the_dip(&s);
    mfp_pelvis_def p = pelvis_on(1, 0.5);
    p.damp_time = fx(0.3);
    p.max_offset = fx(0.2);
    settle_feet(&s, &in, p);
    assert_damped_series(&s, &in, 0.5, dbl(p.damp_time), dbl(p.max_offset));
    scene_close(&s);
}

/* damp_time 0: no ease, the offset moves at adjust_speed to the target, exactly as without damp. */
static void damp_time_zero_does_not_ease(void **state) {
    (void)state;
    scene damped, plain;
    const mfp_frame_input in = open_over_the_dip(&damped);
    open_over_the_dip(&plain);
    mfp_pelvis_def p = pelvis_on(1, 1.0);
    p.damp_time = 0;
    settle_feet(&damped, &in, p);
    settle_feet(&plain, &in, pelvis_on(0, 1.0));
    double previous = 0;
    for (int n = 0; n < 60; ++n) {
        const mfp_frame_output a = step(&damped, &in), b = step(&plain, &in);
        assert_memory_equal(&a, &b, sizeof a);
        const double moved = previous - dbl(a.pelvis_offset.y);
        if (n < 21) assert_near(moved, dbl(in.dt), ULP); /* 0.355 m at 1/60 m a step */
        previous = dbl(a.pelvis_offset.y);
    }
    assert_near(previous, -needed_lowering(), HALF_MM);
    scene_close(&damped);
    scene_close(&plain);
}

/* The defaults are 1.x's: damp eases over 0.15 s; and a def left at its defaults, one with
   damp_time 0.15 and max_offset 0 set by hand, and one of the 2.0 size step alike, outputs and
   state hashes bit for bit. */
static void the_defaults_reproduce_1x(void **state) {
    (void)state;
    mfp_pelvis_def got;
    mfp_pelvis_def_default(&got);
    assert_int_equal(got.max_offset, 0);
    assert_int_equal(got.damp_time, fx(0.15));

    scene series;
    const mfp_frame_input in = open_over_the_dip(&series);
    settle_feet(&series, &in, pelvis_on(1, 1.0));
    assert_damped_series(&series, &in, 1.0, dbl(fx(0.15)), needed_lowering());
    scene_close(&series);

    mfp_pelvis_def defs[3] = {pelvis_on(1, 1.0), pelvis_on(1, 1.0), pelvis_on(1, 1.0)};
    defs[1].damp_time = fx(0.15);
    defs[1].max_offset = 0;
    defs[2].struct_size = MFP_SIZE_2_0_PELVIS_DEF;
    scene s[3];
    for (int c = 0; c < 3; ++c) {
        open_over_the_dip(&s[c]);
        settle_feet(&s[c], &in, defs[c]);
    }
    for (int n = 0; n < 90; ++n) {
        const mfp_frame_output first = step(&s[0], &in);
        for (int c = 1; c < 3; ++c) {
            const mfp_frame_output out = step(&s[c], &in);
            assert_memory_equal(&out, &first, sizeof out);
            assert_true(hash_of(s[c].ch) == hash_of(s[0].ch));
        }
    }
    for (int c = 0; c < 3; ++c) scene_close(&s[c]);
}

/* ------------------------------------------------------------ range checks */

typedef struct bad_field {
    const char *name;
    size_t offset;    /* of the int32 field in mfp_pelvis_def */
    int32_t value;
    mfp_status status;
} bad_field;

#define FIELD(f) #f, offsetof(mfp_pelvis_def, f)
static const bad_field kBad[] = {
    {FIELD(max_offset), -1, MFP_ERR_RANGE},
    {FIELD(max_offset), MFP_MAX_LENGTH * MFP_FIXED_ONE + 1, MFP_ERR_RANGE},
    {FIELD(damp_time), -1, MFP_ERR_RANGE},
    {FIELD(damp_time), MFP_MAX_LENGTH * MFP_FIXED_ONE + 1, MFP_ERR_RANGE},
    {FIELD(align_body), 2, MFP_ERR_INVALID_ARG},
    {FIELD(align_body), -1, MFP_ERR_INVALID_ARG},
    {FIELD(align_speed), -1, MFP_ERR_RANGE},
    {FIELD(align_speed), 3600 * MFP_FIXED_ONE + 1, MFP_ERR_RANGE},
    {FIELD(align_limit), -1, MFP_ERR_RANGE},
    {FIELD(align_limit), 90 * MFP_FIXED_ONE + 1, MFP_ERR_RANGE},
};
/* Each field's ends, accepted. */
static const bad_field kEnds[] = {
    {FIELD(max_offset), 0, MFP_OK},    {FIELD(max_offset), MFP_MAX_LENGTH * MFP_FIXED_ONE, MFP_OK},
    {FIELD(damp_time), 0, MFP_OK},     {FIELD(damp_time), MFP_MAX_LENGTH * MFP_FIXED_ONE, MFP_OK},
    {FIELD(align_body), 0, MFP_OK},    {FIELD(align_body), 1, MFP_OK},
    {FIELD(align_speed), 0, MFP_OK},   {FIELD(align_speed), 3600 * MFP_FIXED_ONE, MFP_OK},
    {FIELD(align_limit), 0, MFP_OK},   {FIELD(align_limit), 90 * MFP_FIXED_ONE, MFP_OK},
};

static mfp_pelvis_def with_field(mfp_pelvis_def p, const bad_field *f) {
    memcpy((char *)&p + f->offset, &f->value, sizeof f->value);
    return p;
}

/* Each new field out of range (or a flag not 0/1) is refused by mfp_set_pelvis_def and by
   mfp_character_create, and changes nothing: the definition read back, the state hash, the
   pointer out. Each field's ends are accepted. */
static void out_of_range_fields_change_nothing(void **state) {
    (void)state;
    scene s;
    const mfp_frame_input in = open_over_the_dip(&s);
    mfp_pelvis_def base = pelvis_on(1, 1.0);
    base.max_offset = fx(0.3), base.damp_time = fx(0.2), base.align_body = 1;
    base.align_speed = fx(45), base.align_limit = fx(20);
    set_pelvis_def(s.ch, &base);
    step(&s, &in);
    const uint64_t hash = hash_of(s.ch);
    for (size_t i = 0; i < sizeof kBad / sizeof kBad[0]; ++i) {
        const mfp_pelvis_def bad = with_field(base, &kBad[i]);
        if (mfp_set_pelvis_def(s.ch, &bad) != kBad[i].status) fail_msg("%s = %d", kBad[i].name, (int)kBad[i].value);
        mfp_pelvis_def got;
        mfp_pelvis_def_default(&got);
        assert_int_equal(mfp_get_pelvis_def(s.ch, &got), MFP_OK);
        assert_memory_equal(&got, &base, sizeof got);
        assert_true(hash_of(s.ch) == hash);

        mfp_limb_def limbs[2];
        mfp_limb_def_default(&limbs[0], MFP_LIMB_LEFT_FOOT);
        mfp_limb_def_default(&limbs[1], MFP_LIMB_RIGHT_FOOT);
        mfp_character_def def;
        mfp_character_def_default(&def);
        def.limb_count = 2, def.limbs = limbs, def.pelvis = &bad;
        mfp_character *untouched = (mfp_character *)&def; /* any address: it must stay */
        assert_int_equal(mfp_character_create(s.ctx, &def, &untouched), kBad[i].status);
        assert_ptr_equal(untouched, &def);
    }
    for (size_t i = 0; i < sizeof kEnds / sizeof kEnds[0]; ++i) {
        const mfp_pelvis_def end = with_field(base, &kEnds[i]);
        if (mfp_set_pelvis_def(s.ch, &end) != MFP_OK) fail_msg("%s = %d", kEnds[i].name, (int)kEnds[i].value);
        mfp_pelvis_def got;
        mfp_pelvis_def_default(&got);
        assert_int_equal(mfp_get_pelvis_def(s.ch, &got), MFP_OK);
        assert_memory_equal(&got, &end, sizeof got);
        step(&s, &in);
    }
    /* A 1.x-sized def (up to adjust_speed) is below the 2.0 size: refused ("Conventions"). */
    mfp_pelvis_def old = base;
    old.struct_size = (uint32_t)offsetof(mfp_pelvis_def, max_offset);
    assert_int_equal(mfp_set_pelvis_def(s.ch, &old), MFP_ERR_STRUCT_SIZE);
    scene_close(&s);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(max_offset_caps_the_offset),
        cmocka_unit_test(a_lower_cap_shortens_the_applied_offset_at_once),
        cmocka_unit_test(damp_eases_toward_the_capped_target),
        cmocka_unit_test(damp_time_sets_the_ease),
        cmocka_unit_test(damp_time_zero_does_not_ease),
        cmocka_unit_test(the_defaults_reproduce_1x),
        cmocka_unit_test(out_of_range_fields_change_nothing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* Two-bone IK (mfp_solve_two_bone): random chains from a fixed seed, checked
   against the geometry of their inputs in double precision. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "mfp.h"
#include "test_scene.h"

#define TENTH_MM 0.0001

typedef struct { double x, y, z; } d3;

static d3 D(mfp_vec3 v) { d3 r = {dbl(v.x), dbl(v.y), dbl(v.z)}; return r; }
static mfp_vec3 F(d3 v) { return v3(v.x, v.y, v.z); }
static d3 add3(d3 a, d3 b) { d3 r = {a.x + b.x, a.y + b.y, a.z + b.z}; return r; }
static d3 sub3(d3 a, d3 b) { d3 r = {a.x - b.x, a.y - b.y, a.z - b.z}; return r; }
static d3 mul3(d3 a, double s) { d3 r = {a.x * s, a.y * s, a.z * s}; return r; }
static double dot3(d3 a, d3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static double len3(d3 a) { return sqrt(dot3(a, a)); }
static d3 unit3(d3 a) { return mul3(a, 1 / len3(a)); }
static d3 cross3(d3 a, d3 b) {
    d3 r = {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    return r;
}
static d3 rot3(mfp_quat q, d3 v) {
    double in[3] = {v.x, v.y, v.z}, out[3];
    rotate_d(q, in, out);
    d3 r = {out[0], out[1], out[2]};
    return r;
}

/* xorshift64*: a fixed sequence on every platform. */
static uint64_t g_rng = 0x9E3779B97F4A7C15ull;
static double uniform(double lo, double hi) {
    g_rng ^= g_rng >> 12, g_rng ^= g_rng << 25, g_rng ^= g_rng >> 27;
    uint64_t r = g_rng * 0x2545F4914F6CDD1Dull;
    return lo + (hi - lo) * (double)(r >> 11) / 9007199254740992.0;
}
static d3 random_unit(void) {
    for (;;) {
        d3 v = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        double l = len3(v);
        if (l > 0.1 && l <= 1) return mul3(v, 1 / l);
    }
}

typedef struct chain {
    mfp_two_bone_input in;
    d3 hip, knee, ankle, target, hint; /* the fixed-point inputs, in double */
    double thigh, calf;
} chain;

/* A random chain with its target at distance_of(thigh, calf) from the hip,
   and a hint at least 5 cm off the hip-target line. */
static chain random_chain(double (*distance_of)(double, double)) {
    chain c;
    memset(&c, 0, sizeof c);
    d3 hip = {uniform(-3, 3), uniform(-1, 2), uniform(-3, 3)};
    d3 knee = add3(hip, mul3(random_unit(), uniform(0.25, 0.6)));
    d3 ankle = add3(knee, mul3(random_unit(), uniform(0.25, 0.6)));
    c.in.hip = F(hip), c.in.knee = F(knee), c.in.ankle = F(ankle);
    c.hip = D(c.in.hip), c.knee = D(c.in.knee), c.ankle = D(c.in.ankle);
    c.thigh = len3(sub3(c.knee, c.hip)), c.calf = len3(sub3(c.ankle, c.knee));
    d3 u = random_unit();
    c.in.target = F(add3(c.hip, mul3(u, distance_of(c.thigh, c.calf))));
    c.target = D(c.in.target);
    d3 side = unit3(cross3(u, random_unit()));
    c.in.hint = F(add3(add3(c.hip, mul3(u, uniform(0, 0.8))), mul3(side, uniform(0.05, 0.5))));
    c.hint = D(c.in.hint);
    return c;
}

static double reachable(double a, double b) { return uniform(fabs(a - b) + 0.01, a + b - 0.01); }
static double too_far(double a, double b) { return uniform(a + b + 0.01, a + b + 1.5); }
static double too_near(double a, double b) { return fabs(a - b) < 0.03 ? 0 : uniform(0, fabs(a - b) - 0.01); }

static mfp_two_bone_output solve(const mfp_two_bone_input *in) {
    mfp_two_bone_output out;
    assert_int_equal(mfp_solve_two_bone(in, &out), MFP_OK);
    return out;
}

static void reachable_targets_are_reached_with_the_bones_kept(void **state) {
    (void)state;
    for (int i = 0; i < 5000; ++i) {
        chain c = random_chain(reachable);
        mfp_two_bone_output o = solve(&c.in);
        d3 k = D(o.knee), a = D(o.ankle);
        assert_int_equal(o.reached, 1);
        assert_near(len3(sub3(k, c.hip)), c.thigh, TENTH_MM);
        assert_near(len3(sub3(a, k)), c.calf, TENTH_MM);
        assert_near(len3(sub3(a, c.target)), 0, TENTH_MM);
        /* In the plane of hip, target and hint, on the hint's side. */
        d3 u = unit3(sub3(c.target, c.hip));
        d3 hint_side = sub3(sub3(c.hint, c.hip), mul3(u, dot3(sub3(c.hint, c.hip), u)));
        d3 normal = unit3(cross3(u, hint_side));
        assert_near(dot3(sub3(k, c.hip), normal), 0, TENTH_MM);
        assert_true(dot3(sub3(k, c.hip), hint_side) > 0);
        /* The deltas carry the input bones onto the solved ones. */
        d3 thigh = rot3(o.upper_rotation, sub3(c.knee, c.hip));
        d3 calf = rot3(o.lower_rotation, sub3(c.ankle, c.knee));
        assert_near(len3(sub3(thigh, sub3(k, c.hip))), 0, TENTH_MM);
        assert_near(len3(sub3(calf, sub3(a, k))), 0, TENTH_MM);
        /* ...and keep the knee a hinge: both map the old bend normal to the new. */
        d3 old_n = cross3(sub3(c.knee, c.hip), sub3(c.ankle, c.knee));
        d3 new_n = cross3(sub3(k, c.hip), sub3(a, k));
        if (len3(old_n) > 1e-3 && len3(new_n) > 1e-3) {
            assert_near(len3(sub3(unit3(rot3(o.upper_rotation, old_n)), unit3(new_n))), 0, 1e-3);
            assert_near(len3(sub3(unit3(rot3(o.lower_rotation, old_n)), unit3(new_n))), 0, 1e-3);
        }
    }
}

static void unreachable_targets_get_the_leg_straight_or_folded(void **state) {
    (void)state;
    for (int i = 0; i < 2000; ++i) {
        const int far = i % 2 == 0;
        chain c = random_chain(far ? too_far : too_near);
        if (!far && len3(sub3(c.target, c.hip)) < 1e-3) continue; /* no direction to fold toward */
        mfp_two_bone_output o = solve(&c.in);
        d3 u = unit3(sub3(c.target, c.hip));
        double reach = far ? c.thigh + c.calf : fabs(c.thigh - c.calf);
        assert_int_equal(o.reached, 0);
        assert_near(len3(sub3(D(o.ankle), add3(c.hip, mul3(u, reach)))), 0, TENTH_MM);
        if (far) assert_near(len3(sub3(D(o.knee), add3(c.hip, mul3(u, c.thigh)))), 0, TENTH_MM);
        assert_near(len3(sub3(D(o.knee), c.hip)), c.thigh, TENTH_MM);
        assert_near(len3(sub3(D(o.ankle), D(o.knee))), c.calf, TENTH_MM);
    }
}

/* A leg of 0.45 + 0.45 along +Y below the hip, the hint in front (+Z). */
static mfp_two_bone_input straight_down_leg(double target_distance, double soften) {
    mfp_two_bone_input in;
    memset(&in, 0, sizeof in);
    in.hip = v3(0, 1, 0);
    in.knee = v3(0, 0.55, 0.02);
    in.ankle = v3(0, 0.1, 0);
    in.target = v3(0, 1 - target_distance, 0);
    in.hint = v3(0, 0.55, 0.5);
    in.soften = fx(soften);
    return in;
}

/* Largest knee move between targets 1 mm apart, from 0.6 to 1.1 of reach. */
static double largest_knee_step(double soften, double *largest_reach_drop) {
    double worst = 0, prev_reach = 0;
    *largest_reach_drop = 0;
    d3 prev = {0, 0, 0};
    for (int i = 0; i <= 500; ++i) {
        double d = 0.54 + 0.001 * i;
        mfp_two_bone_input in = straight_down_leg(d, soften);
        mfp_two_bone_output o = solve(&in);
        d3 k = D(o.knee);
        double reach = len3(sub3(D(o.ankle), D(in.hip)));
        if (i > 0) {
            double s = len3(sub3(k, prev));
            if (s > worst) worst = s;
            if (prev_reach - reach > *largest_reach_drop) *largest_reach_drop = prev_reach - reach;
        }
        double full = len3(sub3(D(in.knee), D(in.hip))) + len3(sub3(D(in.ankle), D(in.knee)));
        assert_true(reach <= full + 2 * ULP);
        prev = k, prev_reach = reach;
    }
    return worst;
}

/* fuzz_two_bone found it: a straight leg along a diagonal, the knee within ulps of the hip-target
   line, the target past reach in the soft zone, and the hint 5 mm across the line from the knee.
   Blending the hint's side with the knee's cancelled, and the knee went onto the line: the thigh
   5.6 mm long. The knee must instead stand off the line by the triangle's height. */
static void a_hint_across_the_line_within_a_centimetre_keeps_the_bones(void **state) {
    (void)state;
    mfp_two_bone_input in;
    memset(&in, 0, sizeof in);
    in.hip = (mfp_vec3){-4369901, -5303533, -5303533};
    in.knee = (mfp_vec3){-4365027, -5298659, -5298673};
    in.ankle = (mfp_vec3){-4360153, -5359435, -5293799};
    in.target = (mfp_vec3){-4299486, -5233118, -5233118};
    in.hint = (mfp_vec3){-4430563, -5364195, -5363794};
    in.soften = 6790;
    mfp_two_bone_output o = solve(&in);
    const d3 hip = D(in.hip), u = unit3(sub3(D(in.target), hip));
    const double thigh = len3(sub3(D(in.knee), hip)), calf = len3(sub3(D(in.ankle), D(in.knee)));
    assert_near(len3(sub3(D(o.knee), hip)), thigh, TENTH_MM);
    assert_near(len3(sub3(D(o.ankle), D(o.knee))), calf, TENTH_MM);
    /* The ankle on the hip-target line at the softened reach (two_bone.h: L - s^2 / (s + d - (L -
       s)), s = soften L / 10); the knee off the line by the height of (thigh, calf, reach). */
    const double full = thigh + calf, s = dbl(in.soften) * full / 10, d = len3(sub3(D(in.target), hip));
    const double reach = full - s * s / (s + d - (full - s));
    const d3 ankle = sub3(D(o.ankle), hip), knee = sub3(D(o.knee), hip);
    assert_near(len3(sub3(ankle, mul3(u, reach))), 0, TENTH_MM);
    const double along = (thigh * thigh - calf * calf + reach * reach) / (2 * reach);
    assert_near(len3(sub3(knee, mul3(u, dot3(knee, u)))), sqrt(thigh * thigh - along * along), TENTH_MM);
}

static void soften_removes_the_knee_pop(void **state) {
    (void)state;
    double drop;
    /* Without soften, the last millimetre before full extension swings the
       knee by sqrt(L * 1 mm / 2), about 2 cm: the pop. */
    double hard = largest_knee_step(0, &drop);
    print_message("  largest knee step per 1 mm of target: soften 0 -> %.4f m\n", hard);
    assert_true(hard > 0.015);
    assert_true(drop <= 2 * ULP);
    /* With it, the knee moves at most a few times the target's 1 mm, and the
       reach never goes back (monotonic). */
    for (int s = 1; s <= 4; ++s) {
        double soft = largest_knee_step(0.25 * s, &drop);
        print_message("  largest knee step per 1 mm of target: soften %.2f -> %.4f m\n", 0.25 * s, soft);
        assert_true(drop <= 2 * ULP);
        if (s == 4) assert_true(soft < 0.003);
        assert_true(soft < hard);
    }
    /* Outside the soft zone soften changes nothing; inside, the ankle falls
       short of a target at full reach and reached says so. */
    mfp_two_bone_input in = straight_down_leg(0.7, 1);
    mfp_two_bone_output soft = solve(&in), hard_o;
    in.soften = 0;
    hard_o = solve(&in);
    assert_memory_equal(&soft.ankle, &hard_o.ankle, sizeof(mfp_vec3));
    in = straight_down_leg(0.9, 1);
    soft = solve(&in);
    assert_int_equal(soft.reached, 0);
    assert_true(dbl(soft.ankle.y) > 0.1 + 0.005);
}

static void a_smooth_sweep_gives_a_smooth_knee_path(void **state) {
    (void)state;
    /* The target circles in front of the hip; then the hint moves across
       the hip-target line, sideways to the knee. */
    d3 prev = {0, 0, 0};
    for (int i = 0; i <= 3600; ++i) {
        double a = i * PI / 1800;
        mfp_two_bone_input in = straight_down_leg(0.7, 0);
        in.target = v3(0.3 * sin(a), 0.35 + 0.1 * cos(a), 0.2 + 0.1 * sin(2 * a));
        mfp_two_bone_output o = solve(&in);
        d3 k = D(o.knee);
        if (i > 0) assert_true(len3(sub3(k, prev)) < 0.01); /* targets move ~1 mm a sample */
        prev = k;
    }
    for (int i = 0; i <= 2000; ++i) {
        mfp_two_bone_input in = straight_down_leg(0.8, 0);
        in.knee = v3(0, 0.55, 0.05);          /* the current knee bends toward +Z */
        in.hint = v3(0.05 - 0.00005 * i, 0.55, 0.0); /* crosses the line along x */
        mfp_two_bone_output o = solve(&in);
        d3 k = D(o.knee);
        if (i > 0) assert_true(len3(sub3(k, prev)) < 0.005);
        prev = k;
        if (i == 1000) assert_true(k.z > 0.1); /* on the line: the current knee's side */
    }
}

static void bad_input_gets_a_status(void **state) {
    (void)state;
    mfp_two_bone_input in = straight_down_leg(0.7, 0);
    mfp_two_bone_output out, before;
    memset(&out, 0xA5, sizeof out);
    before = out;
    assert_int_equal(mfp_solve_two_bone(NULL, &out), MFP_ERR_NULL);
    assert_int_equal(mfp_solve_two_bone(&in, NULL), MFP_ERR_NULL);
    in.soften = -1;
    assert_int_equal(mfp_solve_two_bone(&in, &out), MFP_ERR_RANGE);
    in.soften = MFP_FIXED_ONE + 1;
    assert_int_equal(mfp_solve_two_bone(&in, &out), MFP_ERR_RANGE);
    in = straight_down_leg(0.7, 0);
    in.target.y = fx(100); /* 99 m from the hip */
    assert_int_equal(mfp_solve_two_bone(&in, &out), MFP_ERR_RANGE);
    in = straight_down_leg(0.7, 0);
    in.hip.x = fx(20000);
    assert_int_equal(mfp_solve_two_bone(&in, &out), MFP_ERR_RANGE);
    in = straight_down_leg(0.7, 0);
    in.knee = in.hip; /* a thigh of length zero */
    assert_int_equal(mfp_solve_two_bone(&in, &out), MFP_ERR_INVALID_ARG);
    in = straight_down_leg(0.7, 0);
    in.ankle = in.knee;
    assert_int_equal(mfp_solve_two_bone(&in, &out), MFP_ERR_INVALID_ARG);
    assert_memory_equal(&out, &before, sizeof out);
    assert_int_equal(mfp_abi_sizeof(MFP_TYPE_TWO_BONE_INPUT), sizeof(mfp_two_bone_input));
    assert_int_equal(mfp_abi_sizeof(MFP_TYPE_TWO_BONE_OUTPUT), sizeof(mfp_two_bone_output));
}

/* ------------------------------------------------------------ in a step */

static void tune_solve(mfp_limb_def *d) {
    d->solve_leg = 1;
    d->leg_soften = fx(0.3);
    d->extra_ray_distance = fx(0.5);
}

static void legs_solved_in_a_step_match_the_solver(void **state) {
    (void)state;
    scene s;
    const int32_t feet[2] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT};
    scene_open(&s, feet, 2, tune_solve);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    test_world_limit_last(&s.world, -1, 0.5);
    test_world_add_plane(&s.world, 0, -0.2, 1.0, 0, 1, -0.2, 0); /* a sloping hole, -0.2 at z = 1 */
    test_world_limit_last(&s.world, 0.5, 2);
    mfp_pelvis_def p;
    mfp_pelvis_def_default(&p);
    p.adjust_vertically = 1;
    p.max_leg_length = fx(0.85);
    assert_int_equal(mfp_set_pelvis_def(s.ch, &p), MFP_OK);
    mfp_frame_input in = test_frame(DT, v3(0, 0, 0), quat_axis_angle(0, 1, 0, 0));
    test_frame_set_limb(&in, 0, v3(-0.1, 0.09, 0.1), quat_axis_angle(0, 1, 0, 5));
    test_frame_set_limb(&in, 1, v3(0.1, 0.09, 1.0), quat_axis_angle(0, 1, 0, -5));
    for (int l = 0; l < 2; ++l) {
        in.limbs[l].knee_position.z += fx(0.06); /* a bent FK knee */
        in.limbs[l].hip_position.y = fx(0.92);
    }
    mfp_frame_output out = test_output();
    for (int n = 0; n < 90; ++n) out = step(&s, &in);
    assert_true(out.pelvis_offset.y < 0); /* the hole lowers the pelvis */
    for (int l = 0; l < 2; ++l) {
        const mfp_limb_output *o = &out.limbs[l];
        assert_int_equal(o->ik_weight, MFP_FIXED_ONE);
        mfp_two_bone_input ti;
        ti.hip = in.limbs[l].hip_position;
        ti.hip.x += out.pelvis_offset.x, ti.hip.y += out.pelvis_offset.y, ti.hip.z += out.pelvis_offset.z;
        /* The pelvis carries the whole FK leg. */
        ti.knee = in.limbs[l].knee_position;
        ti.knee.x += out.pelvis_offset.x, ti.knee.y += out.pelvis_offset.y, ti.knee.z += out.pelvis_offset.z;
        ti.ankle = in.limbs[l].foot_position;
        ti.ankle.x += out.pelvis_offset.x, ti.ankle.y += out.pelvis_offset.y, ti.ankle.z += out.pelvis_offset.z;
        ti.target = o->ik_position;
        ti.hint = o->hint_position; /* the weight is 1 */
        ti.soften = fx(0.3);
        mfp_two_bone_output to = solve(&ti);
        assert_memory_equal(&o->thigh_rotation, &to.upper_rotation, sizeof(mfp_quat));
        assert_memory_equal(&o->calf_rotation, &to.lower_rotation, sizeof(mfp_quat));
        assert_memory_equal(&o->knee_solved, &to.knee, sizeof(mfp_vec3));
        assert_int_equal((o->flags & MFP_FLAG_REACHED) != 0, to.reached);
        /* And physically: both bones keep their FK lengths from the moved hip. */
        double thigh = len3(sub3(D(in.limbs[l].knee_position), D(in.limbs[l].hip_position)));
        double calf = len3(sub3(D(in.limbs[l].foot_position), D(in.limbs[l].knee_position)));
        assert_near(len3(sub3(D(o->knee_solved), D(ti.hip))), thigh, TENTH_MM);
        if (o->flags & MFP_FLAG_REACHED)
            assert_near(len3(sub3(D(o->ik_position), D(o->knee_solved))), calf, TENTH_MM);
    }
    assert_true(out.limbs[0].flags & MFP_FLAG_REACHED);

    /* An inactive leg, faded to FK with the pelvis back at rest: exactly the FK leg. */
    p.adjust_vertically = 0;
    assert_int_equal(mfp_set_pelvis_def(s.ch, &p), MFP_OK);
    assert_int_equal(mfp_set_limb_active(s.ch, 1, 0), MFP_OK);
    for (int n = 0; n < 60; ++n) out = step(&s, &in);
    assert_int_equal(out.pelvis_offset.y, 0);
    const mfp_quat identity = {0, 0, 0, MFP_FIXED_ONE};
    assert_memory_equal(&out.limbs[1].thigh_rotation, &identity, sizeof identity);
    assert_memory_equal(&out.limbs[1].calf_rotation, &identity, sizeof identity);
    assert_memory_equal(&out.limbs[1].knee_solved, &in.limbs[1].knee_position, sizeof(mfp_vec3));
    assert_true(out.limbs[1].flags & MFP_FLAG_REACHED);
    scene_close(&s);
}

static void tune_soft_leg(mfp_limb_def *d) {
    d->solve_leg = 1;
    d->leg_soften = MFP_FIXED_ONE;
}

/* A nearly straight FK leg is inside the soft zone, where a softened solve is shorter than the FK
   leg. Fading the IK out must bring the leg back to FK smoothly: the knee's last move, onto the FK
   knee when the weight reaches 0 and the solve stops, is no bigger than its moves during the fade
   (the weight falls by dt / transition_time = 1/12 a frame). */
static void a_softened_leg_fades_out_without_a_pop(void **state) {
    (void)state;
    scene s;
    const int32_t left[1] = {MFP_LIMB_LEFT_FOOT};
    scene_open(&s, left, 1, tune_soft_leg);
    test_world_add_plane(&s.world, 0, 0, 0, 0, 1, 0, 0);
    mfp_frame_input in = test_frame(DT, v3(0, 0, 0), quat_axis_angle(0, 1, 0, 0));
    test_frame_set_limb(&in, 0, v3(0, 0.1, 0), quat_axis_angle(0, 1, 0, 0));
    in.limbs[0].knee_position = v3(0, 0.5, 0.01); /* 1 cm of bend over a 0.9 m leg */
    in.limbs[0].hip_position = v3(0, 0.9, 0);
    mfp_frame_output out = test_output();
    for (int n = 0; n < 60; ++n) out = step(&s, &in);
    assert_int_equal(out.limbs[0].ik_weight, MFP_FIXED_ONE);
    assert_int_equal(mfp_set_limb_active(s.ch, 0, 0), MFP_OK);
    double largest_fade_move = 0, last_move = -1;
    mfp_vec3 knee = out.limbs[0].knee_solved;
    for (int n = 0; n < 30 && last_move < 0; ++n) {
        out = step(&s, &in);
        const double move = len3(sub3(D(out.limbs[0].knee_solved), D(knee)));
        knee = out.limbs[0].knee_solved;
        if (out.limbs[0].ik_weight == 0) last_move = move;
        else if (move > largest_fade_move) largest_fade_move = move;
    }
    assert_true(last_move >= 0); /* the fade ended */
    assert_memory_equal(&knee, &in.limbs[0].knee_position, sizeof knee);
    print_message("softened fade-out: knee moves at most %.2f mm a frame, last %.2f mm\n", largest_fade_move * 1000,
                  last_move * 1000);
    assert_true(last_move <= largest_fade_move + 1e-4);
    scene_close(&s);
}

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reachable_targets_are_reached_with_the_bones_kept),
        cmocka_unit_test(unreachable_targets_get_the_leg_straight_or_folded),
        cmocka_unit_test(a_hint_across_the_line_within_a_centimetre_keeps_the_bones),
        cmocka_unit_test(soften_removes_the_knee_pop),
        cmocka_unit_test(a_smooth_sweep_gives_a_smooth_knee_path),
        cmocka_unit_test(bad_input_gets_a_status),
        cmocka_unit_test(legs_solved_in_a_step_match_the_solver),
        cmocka_unit_test(a_softened_leg_fades_out_without_a_pop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

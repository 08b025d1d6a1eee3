// ABI 2.0's pelvis settings through the C++ binding: max_offset .. align_limit default to 1.x's
// pelvis, round-trip through the library and are refused when bad without a change; and
// FrameOutput::body_rotation held to the geometry of a quadruped on a slope rising along +z
// (normal (0, cos a, -sin a)): the body turns the legs' up onto the normal, by at most align_limit;
// a biped stays upright.
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <vector>
extern "C" {
#include <cmocka.h>
}

#include <mfp.hpp>

#include "expect_error.hpp"

namespace {

// Field by field, so that padding never matters.
bool same_new_settings(const mfp_pelvis_def &a, const mfp_pelvis_def &b) {
    return a.max_offset == b.max_offset && a.damp_time == b.damp_time && a.align_body == b.align_body &&
           a.align_speed == b.align_speed && a.align_limit == b.align_limit;
}

mfp::PelvisDef tuned() {
    mfp::PelvisDef d;
    d.max_offset = mfp::Fixed::from_double(0.05).raw();
    d.damp_time = mfp::Fixed::from_double(0.4).raw();
    d.align_body = 1;
    d.align_speed = 45 * MFP_FIXED_ONE;
    d.align_limit = 12 * MFP_FIXED_ONE;
    return d;
}

// mfp.h: no offset cap, 1.x's 0.15 s ease, no body alignment (90 deg/s and 30 degrees once on).
void the_new_settings_default_to_1x(void **) {
    const mfp::PelvisDef d;
    assert_int_equal(d.max_offset, 0);
    assert_int_equal(d.damp_time, mfp::Fixed::from_double(0.15).raw());
    assert_int_equal(d.align_body, 0);
    assert_int_equal(d.align_speed, 90 * MFP_FIXED_ONE);
    assert_int_equal(d.align_limit, 30 * MFP_FIXED_ONE);
}

void the_new_settings_round_trip_and_bad_ones_are_refused(void **) {
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0));
    mfp::Context context(ground);
    const mfp::PelvisDef pelvis = tuned();
    mfp::Character hero(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT), mfp::LimbDef(MFP_LIMB_RIGHT_FOOT)}, &pelvis);
    assert_true(same_new_settings(hero.pelvis_def(), tuned()));
    mfp::PelvisDef retuned = tuned();
    retuned.align_body = 0;
    retuned.damp_time = 0;
    hero.set_pelvis_def(retuned);
    assert_true(same_new_settings(hero.pelvis_def(), retuned));

    // Each range is its own field's: 91 degrees is a fine speed but not a limit.
    const uint64_t before = hero.state_hash();
    const mfp_fixed past_length = MFP_MAX_LENGTH * MFP_FIXED_ONE + 1;
    const struct {
        mfp_fixed mfp_pelvis_def::*field;
        mfp_fixed value;
        mfp_status status;
    } cases[] = {
        {&mfp_pelvis_def::max_offset, -1, MFP_ERR_RANGE},
        {&mfp_pelvis_def::max_offset, past_length, MFP_ERR_RANGE},
        {&mfp_pelvis_def::damp_time, -1, MFP_ERR_RANGE},
        {&mfp_pelvis_def::align_speed, 3600 * MFP_FIXED_ONE + 1, MFP_ERR_RANGE},
        {&mfp_pelvis_def::align_limit, -1, MFP_ERR_RANGE},
        {&mfp_pelvis_def::align_limit, 90 * MFP_FIXED_ONE + 1, MFP_ERR_RANGE},
        {&mfp_pelvis_def::align_body, 2, MFP_ERR_INVALID_ARG},
    };
    for (const auto &c : cases) {
        mfp::PelvisDef bad = retuned;
        bad.*c.field = c.value;
        expect_error([&] { hero.set_pelvis_def(bad); }, c.status);
    }
    assert_true(hero.state_hash() == before);
    assert_true(same_new_settings(hero.pelvis_def(), retuned));
    mfp::PelvisDef edges = retuned;
    edges.align_speed = 3600 * MFP_FIXED_ONE;
    edges.align_limit = 90 * MFP_FIXED_ONE;
    hero.set_pelvis_def(edges);
    edges.align_speed = 91 * MFP_FIXED_ONE;
    hero.set_pelvis_def(edges);
}

const double kPi = 3.14159265358979323846;

// The slope's character: feet 0.4 m behind the root, hands 0.4 m ahead, 0.15 m to each side, every
// ankle 5 cm over the slope with its knee and hip above it; frames steps, the last output.
mfp::FrameOutput settle_on_slope(double degrees, const std::vector<int32_t> &limbs, int32_t align_body) {
    const double a = degrees * kPi / 180;
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, std::cos(a), -std::sin(a)));
    mfp::Context context(ground);
    std::vector<mfp::LimbDef> defs;
    mfp::FrameInput in;
    in.root_position = mfp::Vec3::from_double(0, 0.7, 0);
    for (int32_t limb : limbs) {
        defs.push_back(mfp::LimbDef(limb));
        const bool left = limb == MFP_LIMB_LEFT_FOOT || limb == MFP_LIMB_LEFT_HAND;
        const bool hand = limb == MFP_LIMB_LEFT_HAND || limb == MFP_LIMB_RIGHT_HAND;
        const double x = left ? -0.15 : 0.15, z = hand ? 0.4 : -0.4, y = z * std::tan(a) + 0.05;
        mfp_limb_pose &pose = in.limbs[limb];
        pose.foot_position = mfp::Vec3::from_double(x, y, z);
        pose.knee_position = mfp::Vec3::from_double(x, y + 0.3, z + 0.05);
        pose.hip_position = mfp::Vec3::from_double(x, y + 0.6, z);
    }
    mfp::PelvisDef pelvis;  // 90 deg/s, 30 degrees
    pelvis.align_body = align_body;
    mfp::Character body(context, defs, &pelvis);
    mfp::FrameOutput out;
    for (int frame = 0; frame < 60; ++frame) out = body.step(in);  // 1 s at 1/60 s
    return out;
}

// The angle in degrees of q, and between where q takes +y and (0, cos t, -sin t).
double angle(const mfp_quat &q) {
    const double x = q.x, y = q.y, z = q.z, w = q.w;
    return 2 * std::acos(std::fmin(1, std::fabs(w) / std::sqrt(x * x + y * y + z * z + w * w))) * 180 / kPi;
}
double up_off_tilt(const mfp_quat &q, double degrees) {
    const double n = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z + double(q.w) * q.w);
    const double x = q.x / n, y = q.y / n, z = q.z / n, w = q.w / n, t = degrees * kPi / 180;
    // q (0, 1, 0) conj(q): the second column of q's rotation matrix.
    const double up[3] = {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
    return std::acos(std::fmin(1, up[1] * std::cos(t) - up[2] * std::sin(t))) * 180 / kPi;
}

const std::vector<int32_t> kQuadruped = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_LEFT_HAND,
                                         MFP_LIMB_RIGHT_HAND};

void a_quadruped_turns_its_up_onto_the_slope_normal(void **) {
    const mfp::FrameOutput out = settle_on_slope(20, kQuadruped, 1);
    assert_true(up_off_tilt(out.body_rotation, 20) < 0.01);
    assert_true(std::fabs(angle(out.body_rotation) - 20) < 0.01);
}

void the_body_turns_at_most_align_limit(void **) {
    const mfp::FrameOutput out = settle_on_slope(40, kQuadruped, 1);
    assert_true(std::fabs(angle(out.body_rotation) - 30) < 0.01);
    assert_true(up_off_tilt(out.body_rotation, 30) < 0.01);
}

void a_biped_or_alignment_off_stays_upright(void **) {
    assert_true(settle_on_slope(20, {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT}, 1).body_rotation == mfp::Quat());
    assert_true(settle_on_slope(20, kQuadruped, 0).body_rotation == mfp::Quat());
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_new_settings_default_to_1x),
        cmocka_unit_test(the_new_settings_round_trip_and_bad_ones_are_refused),
        cmocka_unit_test(a_quadruped_turns_its_up_onto_the_slope_normal),
        cmocka_unit_test(the_body_turns_at_most_align_limit),
        cmocka_unit_test(a_biped_or_alignment_off_stays_upright),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

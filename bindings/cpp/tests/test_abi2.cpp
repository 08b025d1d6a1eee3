// ABI 2.0's additions through the C++ binding: the six limb settings (foot_radius ..
// transition_curve) default to 0, round-trip through the library and are refused when bad without a
// change; the reference ground's moving shapes (Ground::set_velocity, Ground::move_shape), held to
// geometry: vertical rays onto an axis-aligned box top and a plane.
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstring>
extern "C" {
#include <cmocka.h>
}

#include <mfp.hpp>

#include "expect_error.hpp"

namespace {

const int32_t kLimbs[] = {MFP_LIMB_LEFT_FOOT, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_LEFT_HAND, MFP_LIMB_RIGHT_HAND};

// Field by field, so that padding never matters.
bool same_new_settings(const mfp_limb_def &a, const mfp_limb_def &b) {
    return a.foot_radius == b.foot_radius && a.height_smoothing_time == b.height_smoothing_time &&
           a.rotation_smoothing_time == b.rotation_smoothing_time && a.sole_on_slope == b.sole_on_slope &&
           a.disable_plant_speed == b.disable_plant_speed && a.transition_curve == b.transition_curve;
}

mfp::LimbDef tuned(int32_t limb) {
    mfp::LimbDef d(limb);
    d.foot_radius = mfp::Fixed::from_double(0.03).raw();
    d.height_smoothing_time = mfp::Fixed::from_double(0.1).raw();
    d.rotation_smoothing_time = mfp::Fixed::from_double(0.15).raw();
    d.sole_on_slope = 1;
    d.disable_plant_speed = mfp::Fixed::from_double(2.5).raw();
    d.transition_curve = 1;
    return d;
}

// mfp.h: thin rays, no smoothing, Mec's sole, no speed release, linear fades.
void the_new_settings_default_to_zero(void **) {
    for (int32_t limb : kLimbs) {
        const mfp::LimbDef d(limb);
        assert_int_equal(d.foot_radius, 0);
        assert_int_equal(d.height_smoothing_time, 0);
        assert_int_equal(d.rotation_smoothing_time, 0);
        assert_int_equal(d.sole_on_slope, 0);
        assert_int_equal(d.disable_plant_speed, 0);
        assert_int_equal(d.transition_curve, 0);
    }
}

void the_new_settings_round_trip_and_bad_ones_are_refused(void **) {
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0));
    mfp::Context context(ground);
    mfp::Character hero(context, {tuned(MFP_LIMB_LEFT_FOOT), mfp::LimbDef(MFP_LIMB_RIGHT_FOOT)});
    assert_true(same_new_settings(hero.limb_def(MFP_LIMB_LEFT_FOOT), tuned(MFP_LIMB_LEFT_FOOT)));
    hero.set_limb_def(tuned(MFP_LIMB_RIGHT_FOOT));
    assert_true(same_new_settings(hero.limb_def(MFP_LIMB_RIGHT_FOOT), tuned(MFP_LIMB_RIGHT_FOOT)));

    const uint64_t before = hero.state_hash();
    mfp::LimbDef bad = tuned(MFP_LIMB_LEFT_FOOT);
    bad.foot_radius = bad.foot_height + 1;  // past foot_height
    expect_error([&] { hero.set_limb_def(bad); }, MFP_ERR_RANGE);
    bad = tuned(MFP_LIMB_LEFT_FOOT);
    bad.height_smoothing_time = -1;
    expect_error([&] { hero.set_limb_def(bad); }, MFP_ERR_RANGE);
    bad = tuned(MFP_LIMB_LEFT_FOOT);
    bad.rotation_smoothing_time = -1;
    expect_error([&] { hero.set_limb_def(bad); }, MFP_ERR_RANGE);
    bad = tuned(MFP_LIMB_LEFT_FOOT);
    bad.disable_plant_speed = -1;
    expect_error([&] { hero.set_limb_def(bad); }, MFP_ERR_RANGE);
    bad = tuned(MFP_LIMB_LEFT_FOOT);
    bad.sole_on_slope = 2;
    expect_error([&] { hero.set_limb_def(bad); }, MFP_ERR_INVALID_ARG);
    bad = tuned(MFP_LIMB_LEFT_FOOT);
    bad.transition_curve = 2;
    expect_error([&] { hero.set_limb_def(bad); }, MFP_ERR_INVALID_ARG);
    assert_true(hero.state_hash() == before);
    assert_true(same_new_settings(hero.limb_def(MFP_LIMB_LEFT_FOOT), tuned(MFP_LIMB_LEFT_FOOT)));
}

// Shape 0 the plane y = 0, shape 1 a box whose top is at kCenter.y + kHalf.y.
const mfp::Vec3 kCenter = mfp::Vec3::from_double(0, 0.2, 0), kHalf = mfp::Vec3::from_double(0.5, 0.1, 0.5);

mfp::Ground plane_and_box() {
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0)).add_box(kCenter, kHalf);
    return ground;
}

mfp::Hit cast_down(const mfp::Ground &ground, double x) {
    mfp::Ray ray{};
    ray.origin = mfp::Vec3::from_double(x, 1, 0);
    ray.direction = mfp::Vec3::from_double(0, -1, 0);
    ray.max_distance = 2 * MFP_FIXED_ONE;
    ray.layer_mask = ~0u;
    mfp::Hit hit{};
    ground.raycast(&ray, &hit, 1);
    assert_int_equal(hit.hit, 1);
    return hit;
}

void a_hit_reports_its_shapes_velocity(void **) {
    mfp::Ground ground = plane_and_box();
    const mfp::Vec3 v = mfp::Vec3::from_double(1, 0, -0.5);
    ground.set_velocity(1, v);
    assert_true(cast_down(ground, 0).surface_velocity == v);                // on the box
    assert_true(cast_down(ground, 2).surface_velocity == mfp::Vec3());      // on the plane
    ground.set_velocity(1, mfp::Vec3());
    assert_true(cast_down(ground, 0).surface_velocity == mfp::Vec3());      // set back to zero
}

void a_moved_shapes_hit_moves_by_the_delta(void **) {
    mfp::Ground ground = plane_and_box();
    const int32_t top = kCenter.y + kHalf.y;
    const mfp::Hit before = cast_down(ground, 0);
    assert_int_equal(before.distance, MFP_FIXED_ONE - top);
    assert_int_equal(before.point.y, top);
    const mfp_fixed up = mfp::Fixed::from_double(0.25).raw();
    ground.move_shape(1, mfp::Vec3(mfp::Fixed(), mfp::Fixed::from_raw(up), mfp::Fixed()));
    const mfp::Hit after = cast_down(ground, 0);
    assert_int_equal(after.distance, MFP_FIXED_ONE - top - up);
    assert_int_equal(after.point.y, top + up);
    assert_int_equal(cast_down(ground, 2).point.y, 0);  // the plane did not move
}

void bad_shape_calls_are_refused_and_change_nothing(void **) {
    mfp::Ground ground = plane_and_box();
    const mfp::Hit before = cast_down(ground, 0);
    const mfp::Vec3 x = mfp::Vec3::from_double(1, 0, 0);
    const mfp::Vec3 far(mfp::Fixed::from_int(MFP_MAX_COORDINATE), mfp::Fixed(), mfp::Fixed());
    const mfp::Vec3 fast(mfp::Fixed::from_raw(MFP_MAX_LENGTH * MFP_FIXED_ONE + 1), mfp::Fixed(), mfp::Fixed());
    expect_error([&] { ground.set_velocity(2, x); }, MFP_ERR_INVALID_ARG);
    expect_error([&] { ground.set_velocity(-1, x); }, MFP_ERR_INVALID_ARG);
    expect_error([&] { ground.move_shape(2, x); }, MFP_ERR_INVALID_ARG);
    expect_error([&] { ground.set_velocity(1, fast); }, MFP_ERR_RANGE);
    expect_error([&] { ground.move_shape(1, far); }, MFP_ERR_RANGE);
    assert_int_equal(ground.try_set_velocity(2, x).status(), MFP_ERR_INVALID_ARG);  // the try_ form too
    const mfp::Hit after = cast_down(ground, 0);
    assert_int_equal(after.distance, before.distance);
    assert_true(after.point == mfp::Vec3(before.point));
    assert_true(after.surface_velocity == mfp::Vec3());
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_new_settings_default_to_zero),
        cmocka_unit_test(the_new_settings_round_trip_and_bad_ones_are_refused),
        cmocka_unit_test(a_hit_reports_its_shapes_velocity),
        cmocka_unit_test(a_moved_shapes_hit_moves_by_the_delta),
        cmocka_unit_test(bad_shape_calls_are_refused_and_change_nothing),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

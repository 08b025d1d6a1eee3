// The C++ binding's result-returning API (the try_ forms, mfp::Result), which is all there is
// when exceptions are off. cpp.mk builds this file twice: as user code is (exceptions and RTTI on,
// MFP_TEST_EXCEPTIONS=1, both forms present) and with -fno-exceptions -fno-rtti
// (MFP_TEST_EXCEPTIONS=0, the try_ forms only). Expected statuses are the C ABI's documented ones;
// expected placements come from the geometry (a foot rests foot_height above a flat floor).
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstring>
#include <type_traits>
#include <utility>
#include <vector>
extern "C" {
#include <cmocka.h>
}

#include <mfp.hpp>

#include "standing_pose.hpp"

#ifndef MFP_TEST_EXCEPTIONS
#error "build with -DMFP_TEST_EXCEPTIONS=0 or 1: whether the compiler has exceptions on"
#endif

namespace {

// The configuration is detected from the compiler, and the throwing forms exist exactly when
// exceptions are on (detected by whether the calls compile).
static_assert(MFP_CPP_EXCEPTIONS == MFP_TEST_EXCEPTIONS, "MFP_CPP_EXCEPTIONS follows the compiler");

template <class T, class = void>
struct has_throwing_forms : std::false_type {};
template <class T>
struct has_throwing_forms<T, std::void_t<decltype(std::declval<T &>().state_hash()),
                                         decltype(std::declval<T &>().step(std::declval<const mfp_frame_input &>()))>>
    : std::true_type {};
template <class T, class = void>
struct has_throwing_constructor : std::false_type {};
template <class T>
struct has_throwing_constructor<T, std::void_t<decltype(T(std::declval<const mfp::Ground &>()))>> : std::true_type {};

static_assert(has_throwing_forms<mfp::Character>::value == bool(MFP_TEST_EXCEPTIONS), "Character's throwing forms");
static_assert(has_throwing_constructor<mfp::Context>::value == bool(MFP_TEST_EXCEPTIONS), "Context's constructor");
static_assert(std::is_default_constructible_v<mfp::Ground> == bool(MFP_TEST_EXCEPTIONS), "Ground's constructor");

// A flat floor at y = 0 (every call through the try_ forms; value() aborts or throws on failure).
mfp::Ground floor_ground() {
    mfp::Ground ground = mfp::Ground::try_create().value();
    assert_true(ground.try_add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0)).ok());
    return ground;
}

template <class T>
void assert_failed(const mfp::Result<T> &result, mfp_status status, const char *function) {
    assert_false(result.ok());
    assert_false(bool(result));
    assert_int_equal(result.status(), status);
    assert_string_equal(result.name(), mfp_status_name(status));
    assert_string_equal(result.function(), function);
}

uint64_t hash_of(const mfp::Character &character) { return character.try_state_hash().value(); }

void placement_through_results(void **) {
    mfp::Ground ground = floor_ground();
    mfp::Result<mfp::Context> context = mfp::Context::try_create(ground);
    assert_true(context.ok());
    assert_int_equal(context.status(), MFP_OK);
    assert_string_equal(context.function(), "");
    mfp::Result<mfp::Character> hero = mfp::Character::try_create(*context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
    assert_true(hero.ok());
    mfp::FrameOutput out;
    for (int frame = 0; frame < 60; ++frame) assert_true(hero->try_step(standing_pose(), out).ok());
    const mfp_limb_output &foot = out.limbs[MFP_LIMB_LEFT_FOOT];
    assert_int_equal(foot.ik_weight, MFP_FIXED_ONE);
    assert_int_equal(foot.ik_position.y, hero->try_limb_def(MFP_LIMB_LEFT_FOOT)->foot_height);
    assert_int_equal(foot.contact_point.y, 0);
    const mfp::Result<mfp::FrameOutput> again = hero->try_step(standing_pose());
    assert_memory_equal(&again.value(), &out, sizeof out);  // settled: the same placement
}

void failures_come_back_as_results_and_change_nothing(void **) {
    mfp::Ground ground = floor_ground();
    mfp::Context context = mfp::Context::try_create(ground).value();
    mfp::Character hero = mfp::Character::try_create(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}).value();
    for (int frame = 0; frame < 10; ++frame) assert_true(hero.try_step(standing_pose()).ok());
    const uint64_t before = hash_of(hero);

    assert_failed(hero.try_set_limb_active(MFP_LIMB_LEFT_HAND, false), MFP_ERR_NO_LIMB, "mfp_set_limb_active");
    assert_failed(hero.try_limb_active(9), MFP_ERR_INVALID_ARG, "mfp_is_limb_active");
    mfp::LimbDef bad(MFP_LIMB_LEFT_FOOT);
    bad.foot_length = -MFP_FIXED_ONE;
    assert_failed(hero.try_set_limb_def(bad), MFP_ERR_RANGE, "mfp_set_limb_def");
    assert_failed(hero.try_enable_plant(MFP_LIMB_LEFT_FOOT, mfp::Fixed::from_int(-1)), MFP_ERR_RANGE,
                  "mfp_enable_plant");
    std::vector<uint8_t> state = hero.try_save_state().value();
    state[state.size() / 2] ^= 1;
    assert_failed(hero.try_load_state(state), MFP_ERR_BAD_STATE, "mfp_load_state");
    uint8_t tiny[8];
    assert_failed(hero.try_save_state(tiny, sizeof tiny), MFP_ERR_BUFFER_TOO_SMALL, "mfp_save_state");
    mfp::FrameInput late = standing_pose();
    late.dt = 2 * MFP_FIXED_ONE;  // dt must be at most 1 s
    assert_failed(hero.try_step(late), MFP_ERR_RANGE, "mfp_step");
    assert_true(hash_of(hero) == before);

    assert_failed(ground.try_add_plane(mfp::Vec3(), mfp::Vec3(), 0), MFP_ERR_INVALID_ARG, "mfp_ground_add_plane");
    assert_failed(ground.try_add_heightfield(mfp::Vec3(), mfp::Fixed::one(), 2, 2, {0, 0, 0}), MFP_ERR_INVALID_ARG,
                  "mfp_ground_add_heightfield");
    assert_failed(mfp::Character::try_create(context, std::vector<mfp::LimbDef>{}), MFP_ERR_RANGE,
                  "mfp_character_create");
    assert_failed(context.try_reserve(-1), MFP_ERR_RANGE, "mfp_context_reserve");
    mfp_two_bone_input chain{};  // every joint at the origin: zero-length bones
    assert_failed(mfp::try_solve_two_bone(chain), MFP_ERR_INVALID_ARG, "mfp_solve_two_bone");

    mfp::Character moved = std::move(hero);  // a moved-from object holds nothing
    assert_failed(hero.try_state_hash(), MFP_ERR_NULL, "mfp_state_hash");
    assert_failed(hero.try_step(standing_pose()), MFP_ERR_NULL, "mfp_step");
    assert_true(hash_of(moved) == before);
    mfp::Ground kept = std::move(ground);
    assert_failed(mfp::Context::try_create(ground), MFP_ERR_NULL, "mfp_context_create");
    assert_true(mfp::Context::try_create(kept).ok());
}

// Without exceptions a raycaster fails the step by returning false: MFP_ERR_CALLBACK, nothing
// changed, one call for a whole batch; true (or a void raycaster) lets it through.
void a_raycaster_returning_false_fails_the_step(void **) {
    mfp::Ground ground = floor_ground();
    bool refuse = false;
    int calls = 0;
    mfp::Context context = mfp::Context::try_create([&](mfp::RaySpan rays, mfp::HitSpan hits) {
                               ++calls;
                               return !refuse && ground.try_raycast(rays.data(), hits.data(), int32_t(rays.size())).ok();
                           }).value();
    mfp::Context plain = mfp::Context::try_create(ground).value();
    mfp::Character a = mfp::Character::try_create(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}).value();
    mfp::Character b = mfp::Character::try_create(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}).value();
    mfp::Character twin = mfp::Character::try_create(plain, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}).value();
    mfp::FrameOutput out, want;
    assert_true(a.try_step(standing_pose(), out).ok());
    assert_true(twin.try_step(standing_pose(), want).ok());
    assert_memory_equal(&out, &want, sizeof out);
    const uint64_t hash_a = hash_of(a), hash_b = hash_of(b);

    refuse = true;
    const mfp::FrameOutput kept = out;
    assert_failed(a.try_step(standing_pose(), out), MFP_ERR_CALLBACK, "mfp_step");
    assert_memory_equal(&out, &kept, sizeof out);
    mfp::Batch batch;
    batch.add(a), batch.add(b);
    batch.input(0) = standing_pose(), batch.input(1) = standing_pose();
    const int before = calls;
    assert_failed(context.try_step_many(batch), MFP_ERR_CALLBACK, "mfp_step_many");
    assert_int_equal(calls, before + 1);
    assert_true(hash_of(a) == hash_a && hash_of(b) == hash_b);

    refuse = false;
    assert_true(context.try_step_many(batch).ok());
    assert_true(twin.try_step(standing_pose(), want).ok());
    assert_memory_equal(&batch.output(0), &want, sizeof want);
}

// The two-phase path through results: refusals while open are statuses, a wrong hit count leaves
// the step open, an unended step is cancelled, and the result is the callback path's.
void two_phase_through_results(void **) {
    mfp::Ground ground = floor_ground();
    mfp::Context engine = mfp::Context::try_create(mfp::two_phase_only).value();
    mfp::Context plain = mfp::Context::try_create(ground).value();
    mfp::Character hero = mfp::Character::try_create(engine, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}).value();
    mfp::Character twin = mfp::Character::try_create(plain, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}).value();
    std::vector<mfp::Ray> rays;
    std::vector<mfp::Hit> hits;
    mfp::FrameOutput out;
    assert_failed(hero.try_step(standing_pose(), out), MFP_ERR_NULL, "mfp_step");  // no raycaster
    const uint64_t before = hash_of(hero);
    {
        mfp::Result<mfp::OpenStep> open = hero.try_step_begin(standing_pose(), rays, out);
        assert_true(open.ok() && open->is_open());
        assert_true(!rays.empty());
        assert_failed(hero.try_set_layer_mask(1), MFP_ERR_IN_STEP, "mfp_set_layer_mask");
        assert_failed(hero.try_step_begin(standing_pose(), rays, out), MFP_ERR_IN_STEP, "mfp_step_begin");
        assert_failed(mfp::Character::try_create(engine, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}), MFP_ERR_IN_STEP,
                      "mfp_character_create");
        hits.assign(rays.size() + 1, mfp::Hit{});
        assert_failed(open->try_end(hits), MFP_ERR_INVALID_ARG, "mfp_step_end");
        assert_true(open->is_open());
    }  // cancelled
    assert_true(hash_of(hero) == before);

    for (int frame = 0; frame < 20; ++frame) {
        mfp::OpenStep open = hero.try_step_begin(standing_pose(), rays, out).value();
        hits.resize(rays.size());
        assert_true(ground.try_raycast(rays.data(), hits.data(), int32_t(rays.size())).ok());
        assert_true(open.try_end(hits).ok());
        assert_false(open.is_open());
        const mfp::FrameOutput want = twin.try_step(standing_pose()).value();
        assert_memory_equal(&out, &want, sizeof out);
        assert_true(hash_of(hero) == hash_of(twin));
    }
    assert_true(hash_of(hero) != before);
}

// The Ground is shared by the contexts built on it: a context outlives its Ground object (and one
// built on a temporary Ground works), stepping exactly as one whose Ground is still in scope.
void a_context_outlives_its_ground(void **) {
    mfp::Ground kept = floor_ground();
    mfp::Character reference = mfp::Character::try_create(mfp::Context::try_create(kept).value(),
                                                          {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)})
                                   .value();
    mfp::Result<mfp::Context> context = mfp::Context::try_create(floor_ground());  // a temporary Ground
    {
        mfp::Ground scoped = floor_ground();
        context = mfp::Context::try_create(scoped);
    }  // the Ground object is gone; the context still casts into its ground
    mfp::Character hero = mfp::Character::try_create(*context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}).value();
    for (int frame = 0; frame < 30; ++frame) {
        const mfp::FrameOutput got = hero.try_step(standing_pose()).value();
        const mfp::FrameOutput want = reference.try_step(standing_pose()).value();
        assert_memory_equal(&got, &want, sizeof got);
        assert_true(got.limbs[MFP_LIMB_LEFT_FOOT].flags & MFP_FLAG_GROUNDED);  // the floor was there
    }
}

#if MFP_CPP_EXCEPTIONS
// With exceptions, insisting on a failed Result throws the Error the throwing form would.
void value_of_a_failure_throws_its_error(void **) {
    mfp::Ground ground = floor_ground();
    mfp::Context context(ground);
    mfp::Character hero(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
    const mfp::Result<bool> failed = hero.try_limb_active(MFP_LIMB_LEFT_HAND);
    try {
        (void)failed.value();
        fail_msg("value() of a failure returned");
    } catch (const mfp::Error &e) {
        assert_int_equal(e.status(), MFP_ERR_NO_LIMB);
        assert_string_equal(e.what(), "mfp_is_limb_active: MFP_ERR_NO_LIMB");
    }
}
#endif

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(placement_through_results),
        cmocka_unit_test(failures_come_back_as_results_and_change_nothing),
        cmocka_unit_test(a_raycaster_returning_false_fails_the_step),
        cmocka_unit_test(two_phase_through_results),
        cmocka_unit_test(a_context_outlives_its_ground),
#if MFP_CPP_EXCEPTIONS
        cmocka_unit_test(value_of_a_failure_throws_its_error),
#endif
    };
    return cmocka_run_group_tests_name(MFP_CPP_EXCEPTIONS ? "cpp_results" : "cpp_results_no_exceptions", tests, nullptr,
                                       nullptr);
}

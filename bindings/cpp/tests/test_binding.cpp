// The C++ binding (bindings/cpp/mfp.hpp): Fixed arithmetic, GLM conversions, RAII and destruction
// order, errors as exceptions, exceptions thrown by a lambda raycaster, batching, two-phase
// stepping, parallel stepping, and placement on analytic ground through the wrappers. Expected values come from arithmetic and geometry.
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <thread>
extern "C" {
#include <cmocka.h>
}
#include <libfixmath/fix16.h>

#include <mfp.hpp>
#include <mfp/glm.hpp>

#include <glm/gtc/quaternion.hpp>

#include "expect_error.hpp"
#include "standing_pose.hpp"

namespace {

const double kPi = 3.14159265358979323846;
const mfp_fixed kUlp = 1;

// ------------------------------------------------------------------------------------- Fixed

void fixed_arithmetic_is_exact_rounded_and_saturating(void **) {
    using mfp::Fixed;
    const Fixed a = Fixed::from_double(1.5), b = Fixed::from_double(2.25);
    assert_int_equal((a * b).raw(), 3 * MFP_FIXED_ONE + MFP_FIXED_ONE * 3 / 8);  // 3.375
    assert_int_equal((a + b).raw(), 3 * MFP_FIXED_ONE + MFP_FIXED_ONE * 3 / 4);  // 3.75
    assert_int_equal((a - b).raw(), -(MFP_FIXED_ONE * 3 / 4));                   // -0.75
    assert_int_equal((-a * b).raw(), -(3 * MFP_FIXED_ONE + MFP_FIXED_ONE * 3 / 8));
    // Products below one ulp: half an ulp rounds away from zero, less rounds to zero.
    const Fixed half = Fixed::from_raw(MFP_FIXED_ONE / 2), ulp = Fixed::from_raw(kUlp);
    assert_int_equal((ulp * half).raw(), 1);
    assert_int_equal((-ulp * half).raw(), -1);
    assert_int_equal((ulp * Fixed::from_raw(MFP_FIXED_ONE / 2 - 1)).raw(), 0);
    // Division: 1/3 = 21845.33 ulps, 2/3 = 43690.67 ulps.
    const Fixed one = Fixed::one(), two = Fixed::from_int(2), three = Fixed::from_int(3);
    assert_int_equal((one / three).raw(), 21845);
    assert_int_equal((two / three).raw(), 43691);
    assert_int_equal((-two / three).raw(), -43691);
    assert_int_equal((two / -three).raw(), -43691);
    // Saturation instead of wrapping, and division by zero toward the sign.
    assert_true(Fixed::max() + one == Fixed::max());
    assert_true(Fixed::min() - one == Fixed::min());
    assert_true(Fixed::max() * two == Fixed::max());
    assert_true(Fixed::min() * two == Fixed::min());
    assert_true(-Fixed::min() == Fixed::max());
    bool threw = false;
    try {
        (void)(one / Fixed());
    } catch (const std::domain_error &) {
        threw = true;
    }
    assert_true(threw);
    assert_true(Fixed::from_int(30000) / Fixed::from_double(0.25) == Fixed::max());
    assert_true(Fixed::from_int(40000) == Fixed::max() && Fixed::from_int(-40000) == Fixed::min());
    assert_true(a < b && b > a && a <= a && a != b);
}

// Bit for bit libfixmath's fix16_mul wherever that does not overflow, over a spread of operands.
void fixed_multiply_matches_fix16_mul(void **) {
    uint32_t seed = 12345;
    auto next = [&seed] { return seed = seed * 1664525u + 1013904223u; };
    int compared = 0;
    for (int i = 0; i < 200000; ++i) {
        const int shift_a = int(next() % 31), shift_b = int(next() % 31);
        const int32_t a = int32_t(next()) >> shift_a, b = int32_t(next()) >> shift_b;
        const fix16_t want = fix16_mul(a, b);
        if (want == fix16_overflow) continue;
        assert_int_equal((mfp::Fixed::from_raw(a) * mfp::Fixed::from_raw(b)).raw(), want);
        ++compared;
    }
    assert_true(compared > 100000);
}

// Division is the exact quotient rounded half away from zero (by remainder: the truncated
// quotient, one more in magnitude when twice the remainder reaches the divisor), then clamped.
void fixed_divide_is_the_exact_quotient(void **) {
    uint32_t seed = 777;
    auto next = [&seed] { return seed = seed * 1664525u + 1013904223u; };
    for (int i = 0; i < 200000; ++i) {
        const int32_t a = int32_t(next()) >> (next() % 31), b = int32_t(next()) >> (next() % 31);
        if (b == 0) continue;
        const int64_t n = int64_t(a) * 65536;
        int64_t q = n / b;
        const int64_t r = n % b;
        if (2 * (r < 0 ? -r : r) >= (b < 0 ? -int64_t(b) : int64_t(b))) q += (n < 0) == (b < 0) ? 1 : -1;
        const int32_t want = q > INT32_MAX ? INT32_MAX : q < INT32_MIN ? INT32_MIN : int32_t(q);
        assert_int_equal((mfp::Fixed::from_raw(a) / mfp::Fixed::from_raw(b)).raw(), want);
    }
}

void fixed_conversions_round_to_nearest(void **) {
    assert_int_equal(mfp::Fixed::from_float(1.5f).raw(), 98304);
    assert_int_equal(mfp::Fixed::from_double(-2.25).raw(), -147456);
    assert_int_equal(mfp::Fixed::from_double(1.5 / 65536).raw(), 2);    // a tie, away from zero
    assert_int_equal(mfp::Fixed::from_double(-1.5 / 65536).raw(), -2);
    assert_int_equal(mfp::Fixed::from_double(1e9).raw(), INT32_MAX);    // saturated
    assert_int_equal(mfp::Fixed::from_double(std::nan("")).raw(), 0);
    assert_true(mfp::Fixed::from_raw(1).to_double() == 1.0 / 65536);
    assert_true(mfp::Fixed::from_raw(-3 * MFP_FIXED_ONE).to_float() == -3.0f);
}

// --------------------------------------------------------------------------------------- GLM

void glm_conversions_keep_values_and_quaternion_order(void **) {
    const mfp::Vec3 v = mfp::from_glm(glm::vec3(1.5f, -2.0f, 0.25f));
    assert_int_equal(v.x, 98304), assert_int_equal(v.y, -131072), assert_int_equal(v.z, 16384);
    const glm::dvec3 d = mfp::to_dvec3(mfp::Vec3(mfp::Fixed::from_raw(1), mfp::Fixed::from_raw(-7), mfp::Fixed()));
    assert_true(d.x == 1.0 / 65536 && d.y == -7.0 / 65536 && d.z == 0.0);
    assert_true(mfp::from_glm(mfp::to_dvec3(v)) == v);
    assert_true(mfp::to_vec3(v) == glm::vec3(1.5f, -2.0f, 0.25f));

    // 90 degrees about +Y: x and z zero, y and w both sqrt(1/2) (46341 ulps, rounded).
    const glm::quat turn = glm::angleAxis(float(kPi / 2), glm::vec3(0, 1, 0));
    const mfp::Quat q = mfp::from_glm(turn);
    assert_int_equal(q.x, 0), assert_int_equal(q.z, 0);
    assert_int_equal(q.y, 46341), assert_int_equal(q.w, 46341);
    const glm::dquat back = mfp::to_dquat(q);
    const glm::dvec3 turned = back * glm::dvec3(0, 0, 1);  // +Z turns to +X about +Y
    assert_true(std::fabs(turned.x - 1) < 1e-4 && std::fabs(turned.z) < 1e-4);
    assert_true(mfp::from_glm(mfp::to_quat(q)) == q);
    assert_true(mfp::from_glm(glm::dquat(1, 0, 0, 0)) == mfp::Quat::identity());  // GLM: w first
}

// ----------------------------------------------------------------------- placement on ground

// A foot settled on the ground for a second (IK fully in), FK ankle at `ankle`.
mfp::FrameOutput settle(mfp::Character &hero, const mfp::Vec3 &ankle) {
    mfp::FrameInput in;
    in.root_position = mfp::Vec3(ankle.fx(), mfp::Fixed(), ankle.fz());
    in.limbs[MFP_LIMB_LEFT_FOOT].foot_position = ankle;
    in.limbs[MFP_LIMB_LEFT_FOOT].knee_position = mfp::Vec3::from_double(0, 0.5, 0);
    in.limbs[MFP_LIMB_LEFT_FOOT].knee_position.z = ankle.z;
    in.limbs[MFP_LIMB_LEFT_FOOT].hip_position = mfp::Vec3(ankle.fx(), mfp::Fixed::from_double(0.95), ankle.fz());
    mfp::FrameOutput out;
    for (int frame = 0; frame < 60; ++frame) hero.step(in, out);
    return out;
}

void flat_ground_rests_the_ankle_foot_height_above_it(void **) {
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0));
    mfp::Context context(ground);
    mfp::Character hero(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
    const mfp::FrameOutput out = settle(hero, mfp::Vec3::from_double(0.3, 0.08, 1.0));
    const mfp_limb_output &foot = out.limbs[MFP_LIMB_LEFT_FOOT];
    assert_int_equal(foot.ik_weight, MFP_FIXED_ONE);
    assert_int_equal(foot.ik_position.y, hero.limb_def(MFP_LIMB_LEFT_FOOT).foot_height);  // to the bit
    assert_int_equal(foot.contact_point.y, 0);
    assert_true(foot.flags & MFP_FLAG_GROUNDED);
}

// On y = z tan 20, the foot's forward axis rises 20 degrees, measured through the GLM conversion.
void slope_pitches_the_foot_by_the_slope_angle(void **) {
    const double slope = 20 * kPi / 180;
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, std::cos(slope), -std::sin(slope)));
    mfp::Context context(ground);
    mfp::Character hero(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
    const mfp::FrameOutput out = settle(hero, mfp::Vec3::from_double(0, std::tan(slope) + 0.09, 1.0));
    const mfp_limb_output &foot = out.limbs[MFP_LIMB_LEFT_FOOT];
    const glm::dvec3 forward = mfp::to_dquat(foot.ik_rotation) * glm::dvec3(0, 0, 1);
    const double pitch = std::asin(forward.y / glm::length(forward)) * 180 / kPi;
    assert_true(std::fabs(pitch - 20) < 0.1);
    const glm::dvec3 contact = mfp::to_dvec3(foot.contact_point);
    assert_true(std::fabs(contact.y - contact.z * std::tan(slope)) < 1e-4);  // on the plane
}

// ------------------------------------------------------------------------------ errors, RAII

void failing_calls_throw_their_status_and_change_nothing(void **) {
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0));
    mfp::Context context(ground);
    mfp::Character hero(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT), mfp::LimbDef(MFP_LIMB_RIGHT_FOOT)});
    settle(hero, mfp::Vec3::from_double(0, 0.09, 0));
    const uint64_t before = hero.state_hash();

    expect_error([&] { hero.set_limb_active(MFP_LIMB_LEFT_HAND, false); }, MFP_ERR_NO_LIMB);
    expect_error([&] { hero.set_limb_active(9, false); }, MFP_ERR_INVALID_ARG);
    mfp::LimbDef bad(MFP_LIMB_LEFT_FOOT);
    bad.foot_length = -MFP_FIXED_ONE;
    expect_error([&] { hero.set_limb_def(bad); }, MFP_ERR_RANGE);
    expect_error([&] { hero.enable_plant(MFP_LIMB_LEFT_FOOT, mfp::Fixed::from_int(-1)); }, MFP_ERR_RANGE);
    std::vector<uint8_t> state = hero.save_state();
    state[state.size() / 2] ^= 1;
    expect_error([&] { hero.load_state(state); }, MFP_ERR_BAD_STATE);
    uint8_t tiny[8];
    expect_error([&] { hero.save_state(tiny, sizeof tiny); }, MFP_ERR_BUFFER_TOO_SMALL);
    mfp::FrameInput late;
    late.dt = 2 * MFP_FIXED_ONE;  // dt must be at most 1 s
    expect_error([&] { hero.step(late); }, MFP_ERR_RANGE);
    assert_true(hero.state_hash() == before);

    expect_error([&] { ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0), 32); }, MFP_ERR_INVALID_ARG);
    expect_error([&] { ground.add_plane(mfp::Vec3(), mfp::Vec3(), 0); }, MFP_ERR_INVALID_ARG);
    expect_error([&] { mfp::Character(context, std::vector<mfp::LimbDef>{}); }, MFP_ERR_RANGE);
    mfp_two_bone_input chain{};  // every joint at the origin: zero-length bones
    expect_error([&] { mfp::solve_two_bone(chain); }, MFP_ERR_INVALID_ARG);

    mfp::Character moved = std::move(hero);  // a moved-from object holds nothing
    assert_null(hero.get());
    expect_error([&] { hero.state_hash(); }, MFP_ERR_NULL);
    expect_error([&] { hero.step(mfp::FrameInput()); }, MFP_ERR_NULL);
    assert_true(moved.state_hash() == before);
}

// A raycaster's exception comes out of the step that ran it, unchanged, and the step changed
// nothing; the next step works. The same for a batch.
void raycaster_exceptions_are_rethrown_after_the_step(void **) {
    bool boom = false;
    int calls = 0;
    mfp::Context context([&](mfp::RaySpan rays, mfp::HitSpan hits) {
        ++calls;
        if (boom) throw std::logic_error("boom");
        for (size_t i = 0; i < rays.size(); ++i) hits[i] = mfp_hit{};  // all misses
    });
    mfp::Character a(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}), b(context, {mfp::LimbDef(MFP_LIMB_RIGHT_FOOT)});
    mfp::FrameInput in;
    mfp::FrameOutput out;
    a.step(in, out);
    const uint64_t hash_a = a.state_hash(), hash_b = b.state_hash();
    const mfp::FrameOutput kept = out;

    boom = true;
    try {
        a.step(in, out);
        fail_msg("the raycaster's exception did not come out of step");
    } catch (const std::logic_error &e) {
        assert_string_equal(e.what(), "boom");
    }
    assert_true(a.state_hash() == hash_a);
    assert_memory_equal(&out, &kept, sizeof out);

    mfp::Batch batch;
    batch.add(a), batch.add(b);
    const int before = calls;
    try {
        context.step_many(batch);
        fail_msg("the raycaster's exception did not come out of step_many");
    } catch (const std::logic_error &e) {
        assert_string_equal(e.what(), "boom");
    }
    assert_int_equal(calls, before + 1);  // one batched call
    assert_true(a.state_hash() == hash_a && b.state_hash() == hash_b);

    boom = false;
    a.step(in, out);
    context.step_many(batch);
    assert_int_equal(calls, before + 3);
}

// A batch gives exactly what stepping each character gives, with one raycast call a frame.
void batch_equals_single_steps(void **) {
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0.1, 1, 0));
    int calls = 0;
    auto cast = [&](mfp::RaySpan rays, mfp::HitSpan hits) { ++calls, ground.raycast(rays.data(), hits.data(), int32_t(rays.size())); };
    mfp::Context batched(cast), single(cast);
    std::vector<mfp::Character> crowd, alone;
    mfp::Batch batch;
    for (int i = 0; i < 3; ++i) {
        crowd.emplace_back(batched, std::vector<mfp::LimbDef>{mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
        alone.emplace_back(single, std::vector<mfp::LimbDef>{mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
    }
    for (const mfp::Character &c : crowd) batch.add(c);
    for (int frame = 0; frame < 40; ++frame) {
        for (size_t i = 0; i < 3; ++i) {
            mfp::FrameInput &in = batch.input(i);
            in.limbs[0].foot_position = mfp::Vec3::from_double(0.5 * double(i), 0.05 + 0.01 * frame, 0.02 * frame);
            in.limbs[0].hip_position = mfp::Vec3::from_double(0.5 * double(i), 0.9, 0.02 * frame);
        }
        const int before = calls;
        batched.step_many(batch);
        assert_int_equal(calls, before + 1);
        for (size_t i = 0; i < 3; ++i) {
            const mfp::FrameOutput out = alone[i].step(batch.input(i));
            assert_memory_equal(&out, &batch.output(i), sizeof out);
        }
    }
}

// ------------------------------------------------------------------------- two-phase stepping

// Stepping in two phases on a context without a raycaster, the reference ground casting the rays
// between them, gives exactly what the callback path gives (outputs and state hashes), batched or
// alone; the rays are the ones the callback is handed, and their vector is reused.
void two_phase_steps_equal_callback_steps(void **) {
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0.1, 1, 0));
    std::vector<mfp::Ray> seen;
    mfp::Context callback([&](mfp::RaySpan rays, mfp::HitSpan hits) {
        seen.assign(rays.begin(), rays.end());
        ground.raycast(rays.data(), hits.data(), int32_t(rays.size()));
    });
    mfp::Context engine(mfp::two_phase_only);
    mfp::Character a(callback, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}), b(engine, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
    mfp::Character c(callback, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}), d(engine, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
    mfp::Batch batch;
    batch.add(d);
    std::vector<mfp::Ray> rays;
    std::vector<mfp::Hit> hits;
    mfp::FrameInput in = standing_pose();
    for (int frame = 0; frame < 30; ++frame) {
        in.limbs[MFP_LIMB_LEFT_FOOT].foot_position.z = mfp::Fixed::from_double(0.02 * frame).raw();
        const mfp::FrameOutput want = a.step(in);
        mfp::FrameOutput got;
        mfp::OpenStep open = b.step_begin(in, rays, got);
        assert_true(open.is_open());
        assert_int_equal(rays.size(), seen.size());
        assert_memory_equal(rays.data(), seen.data(), sizeof(mfp::Ray) * rays.size());
        hits.resize(rays.size());
        ground.raycast(rays.data(), hits.data(), int32_t(rays.size()));
        open.end(hits);
        assert_false(open.is_open());
        assert_memory_equal(&got, &want, sizeof got);
        assert_true(a.state_hash() == b.state_hash());

        const mfp::FrameOutput want_batched = c.step(in);
        batch.input(0) = in;
        mfp::OpenStep batched = engine.step_begin(batch, rays);
        ground.raycast(rays.data(), hits.data(), int32_t(rays.size()));
        batched.end(hits);
        assert_memory_equal(&batch.output(0), &want_batched, sizeof want_batched);
        assert_true(c.state_hash() == d.state_hash());
    }
    expect_error([&] { b.step(in); }, MFP_ERR_NULL);  // no raycaster to step with
    expect_error([&] { engine.step_many(batch); }, MFP_ERR_NULL);
}

// ------------------------------------------------------------------------- parallel stepping

// The parallel steps through the binding, on a parallel-for over two std::threads, give exactly
// the serial step's outputs and state hashes, by callback and in two phases; a parallel-for that
// returns false having run nothing, or throws halfway, costs only time (mfp runs what it left on
// this thread), and what it threw comes out once the step is done.
void parallel_steps_equal_serial_steps(void **) {
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0.1, 1, 0));
    mfp::Context serial(ground), parallel(ground), phased(mfp::two_phase_only);
    std::vector<mfp::Character> characters;
    mfp::Batch by_serial, by_parallel, by_phases;
    for (int i = 0; i < 5; ++i) {
        for (mfp::Context *context : {&serial, &parallel, &phased})
            characters.emplace_back(*context, std::vector<mfp::LimbDef>{mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
        by_serial.add(characters[characters.size() - 3]);
        by_parallel.add(characters[characters.size() - 2]);
        by_phases.add(characters.back());
    }
    const auto two_threads = [](int32_t count, mfp::Job job) {
        std::thread other([&] { job(count / 2, count - count / 2); });
        job(0, count / 2);
        other.join();
    };
    const auto refuses = [](int32_t, mfp::Job) { return false; };
    const auto throws_halfway = [](int32_t count, mfp::Job job) {
        job(0, count / 2);
        throw std::runtime_error("the job system is gone");
    };
    std::vector<mfp::Ray> rays;
    std::vector<mfp::Hit> hits;
    int thrown = 0, grounded = 0;
    for (int frame = 0; frame < 30; ++frame) {
        for (size_t i = 0; i < 5; ++i) {
            mfp::FrameInput in = standing_pose();
            in.limbs[MFP_LIMB_LEFT_FOOT].foot_position =
                mfp::Vec3::from_double(0.5 * double(i), 0.1 + 0.04 * std::sin(0.3 * frame + double(i)), 0.02 * frame);
            by_serial.input(i) = by_parallel.input(i) = by_phases.input(i) = in;
        }
        serial.step_many(by_serial);
        if (frame % 3 == 0) parallel.step_many(by_parallel, two_threads);
        if (frame % 3 == 1) parallel.step_many(by_parallel, refuses);
        if (frame % 3 == 2) {
            try {
                parallel.step_many(by_parallel, throws_halfway);
            } catch (const std::runtime_error &) {
                ++thrown;
            }
        }
        mfp::OpenStep open = phased.step_begin(by_phases, rays, two_threads);
        hits.resize(rays.size());
        ground.raycast(rays.data(), hits.data(), int32_t(rays.size()));
        open.end(hits, two_threads);
        for (size_t i = 0; i < 5; ++i) {
            assert_memory_equal(&by_parallel.output(i), &by_serial.output(i), sizeof(mfp::FrameOutput));
            assert_memory_equal(&by_phases.output(i), &by_serial.output(i), sizeof(mfp::FrameOutput));
            const uint64_t want = characters[3 * i].state_hash();
            assert_true(characters[3 * i + 1].state_hash() == want && characters[3 * i + 2].state_hash() == want);
            grounded += (by_serial.output(i).limbs[MFP_LIMB_LEFT_FOOT].flags & MFP_FLAG_GROUNDED) != 0;
        }
    }
    assert_int_equal(thrown, 10);
    assert_true(grounded > 0);  // it placed feet
}

// While a step is open, the context and its stepped character refuse with MFP_ERR_IN_STEP (and
// change nothing); a wrong hit count leaves the step open; an OpenStep destroyed unended cancels
// it, after which everything is as if it had never begun.
void open_steps_refuse_and_cancel_changes_nothing(void **) {
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0));
    mfp::Context context(mfp::two_phase_only), twin_context(ground);
    mfp::Character hero(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}), twin(twin_context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
    const mfp::FrameInput in = standing_pose();
    std::vector<mfp::Ray> rays;
    std::vector<mfp::Hit> hits;
    mfp::FrameOutput out;
    for (int frame = 0; frame < 5; ++frame) {  // the same state as the twin, stepped by callback
        mfp::OpenStep open = hero.step_begin(in, rays, out);
        hits.resize(rays.size());
        ground.raycast(rays.data(), hits.data(), int32_t(rays.size()));
        open.end(hits);
        twin.step(in);
    }
    const uint64_t before = hero.state_hash();
    assert_true(before == twin.state_hash());
    const mfp::FrameOutput kept = out;
    {
        mfp::OpenStep open = hero.step_begin(in, rays, out);
        expect_error([&] { hero.step(in); }, MFP_ERR_IN_STEP);
        expect_error([&] { mfp::OpenStep second = hero.step_begin(in, rays, out); }, MFP_ERR_IN_STEP);
        expect_error([&] { hero.set_limb_active(MFP_LIMB_LEFT_FOOT, false); }, MFP_ERR_IN_STEP);
        expect_error([&] { hero.save_state(); }, MFP_ERR_IN_STEP);
        expect_error([&] { mfp::Character(context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}); }, MFP_ERR_IN_STEP);
        expect_error([&] { context.reserve(4); }, MFP_ERR_IN_STEP);
        assert_true(hero.state_hash() == before);  // getters answer from the state before the step
        hits.assign(rays.size() + 1, mfp::Hit{});
        expect_error([&] { open.end(hits); }, MFP_ERR_INVALID_ARG);
        assert_true(open.is_open());
        expect_error([&] { hero.step(in); }, MFP_ERR_IN_STEP);
    }  // destroyed unended: cancelled
    assert_true(hero.state_hash() == before);
    assert_memory_equal(&out, &kept, sizeof out);

    mfp::OpenStep moved = hero.step_begin(in, rays, out);
    mfp::OpenStep taken = std::move(moved);
    assert_false(moved.is_open());
    taken.cancel();
    assert_false(taken.is_open());
    assert_true(hero.state_hash() == before);

    mfp::OpenStep open = hero.step_begin(in, rays, out);  // after the cancels, the next step is the twin's
    hits.resize(rays.size());
    ground.raycast(rays.data(), hits.data(), int32_t(rays.size()));
    open.end(hits);
    const mfp::FrameOutput want = twin.step(in);
    assert_memory_equal(&out, &want, sizeof out);
    assert_true(hero.state_hash() == twin.state_hash());
    assert_true(hero.state_hash() != before);  // the step did move the state on
}

// Every allocation is freed, whatever order the objects die in (a character outliving its Context
// object keeps the context alive), and moves transfer ownership.
struct Counter {
    long live = 0, total = 0;
};
void *count_alloc(size_t size, size_t align, void *user) {
    Counter *c = static_cast<Counter *>(user);
    ++c->live, ++c->total;
    return aligned_alloc(align, (size + align - 1) / align * align);
}
void count_free(void *p, size_t, void *user) {
    --static_cast<Counter *>(user)->live;
    free(p);
}

void handles_are_released_in_any_order(void **) {
    Counter counter;
    const mfp_allocator allocator{count_alloc, count_free, &counter};
    {
        mfp::Ground ground(&allocator);
        ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0));
        std::optional<mfp::Character> survivor;
        {
            mfp::Context context(ground, &allocator);
            survivor.emplace(context, std::vector<mfp::LimbDef>{mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
            mfp::Character dies_first(context, {mfp::LimbDef(MFP_LIMB_RIGHT_FOOT)});
            mfp::Context moved = std::move(context);
            assert_null(context.get());
        }  // both Context objects gone: the survivor still steps
        const mfp::FrameOutput out = settle(*survivor, mfp::Vec3::from_double(0, 0.09, 0));
        assert_int_equal(out.limbs[MFP_LIMB_LEFT_FOOT].ik_position.y, survivor->limb_def(MFP_LIMB_LEFT_FOOT).foot_height);
        mfp::Character second = std::move(*survivor);
        survivor.reset();
        second = mfp::Character(mfp::Context(ground, &allocator), {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
        assert_true(counter.live > 0);
    }
    assert_true(counter.total > 3);
    assert_int_equal(counter.live, 0);
}

// A Context shares the Ground it casts into: one built on a temporary Ground, or kept past its
// Ground object's scope, places the foot exactly as one whose Ground is alive (and ASan sees no
// freed ground read).
void a_context_keeps_its_ground_alive(void **) {
    mfp::Ground kept;
    kept.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0));
    mfp::Context reference_context(kept);
    mfp::Character reference(reference_context, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
    mfp::Context from_temporary(mfp::Ground().add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0)));
    std::optional<mfp::Context> outliving;
    {
        mfp::Ground scoped;
        scoped.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0));
        outliving.emplace(scoped);
    }
    mfp::Character a(from_temporary, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)}), b(*outliving, {mfp::LimbDef(MFP_LIMB_LEFT_FOOT)});
    outliving.reset();  // the character alone keeps context and ground
    const mfp::Vec3 ankle = mfp::Vec3::from_double(0, 0.09, 0);
    const mfp::FrameOutput want = settle(reference, ankle), got_a = settle(a, ankle), got_b = settle(b, ankle);
    assert_true(want.limbs[MFP_LIMB_LEFT_FOOT].flags & MFP_FLAG_GROUNDED);
    assert_memory_equal(&got_a, &want, sizeof want);
    assert_memory_equal(&got_b, &want, sizeof want);
}

void debug_rays_come_back_per_limb(void **) {
    mfp::Ground ground;
    ground.add_plane(mfp::Vec3(), mfp::Vec3::from_double(0, 1, 0));
    mfp::Context context(ground);
    mfp::LimbDef def(MFP_LIMB_LEFT_FOOT);
    def.debug_rays = 1;
    mfp::Character hero(context, {def, mfp::LimbDef(MFP_LIMB_RIGHT_FOOT)});
    settle(hero, mfp::Vec3::from_double(0, 0.09, 0));
    const std::vector<mfp_debug_ray> rays = hero.debug_rays();
    assert_true(rays.size() >= 3);  // foot, toe, side (and three more from the plant)
    for (const mfp_debug_ray &r : rays) {
        assert_int_equal(r.limb, MFP_LIMB_LEFT_FOOT);
        assert_int_equal(r.hit, 1);
        assert_int_equal(r.hit_point.y, 0);  // on the plane
    }
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(fixed_arithmetic_is_exact_rounded_and_saturating),
        cmocka_unit_test(fixed_multiply_matches_fix16_mul),
        cmocka_unit_test(fixed_divide_is_the_exact_quotient),
        cmocka_unit_test(fixed_conversions_round_to_nearest),
        cmocka_unit_test(glm_conversions_keep_values_and_quaternion_order),
        cmocka_unit_test(flat_ground_rests_the_ankle_foot_height_above_it),
        cmocka_unit_test(slope_pitches_the_foot_by_the_slope_angle),
        cmocka_unit_test(failing_calls_throw_their_status_and_change_nothing),
        cmocka_unit_test(raycaster_exceptions_are_rethrown_after_the_step),
        cmocka_unit_test(batch_equals_single_steps),
        cmocka_unit_test(two_phase_steps_equal_callback_steps),
        cmocka_unit_test(parallel_steps_equal_serial_steps),
        cmocka_unit_test(open_steps_refuse_and_cancel_changes_nothing),
        cmocka_unit_test(handles_are_released_in_any_order),
        cmocka_unit_test(a_context_keeps_its_ground_alive),
        cmocka_unit_test(debug_rays_come_back_per_limb),
    };
    return cmocka_run_group_tests_name("cpp_binding", tests, nullptr, nullptr);
}

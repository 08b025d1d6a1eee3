// The library's accuracy against the double oracle (tests/oracle/): every
// golden trace (tests/golden/traces/*.mfpt) is replayed through the C ABI,
// as tools/trace/replay.c does (every rays, output and state hash checked),
// and in lockstep through oracle::Character<double> and <float>. The oracle
// gets the hits the library's own rays got, matched by (character, limb,
// kind, from_plant); a ray the library did not cast is a miss for it.
//
// Per frame and limb, with the discrete state compared first (the flags:
// grounded, planted, toe and side hits, reached), the worst error of each
// output against the double oracle must stay within the bounds:
// placed foot 0.25 mm, foot rotation 0.05 degrees, knee hint and pelvis
// 0.5 mm, solved knee and ankle 0.5 mm; the reported contact point and normal
// are held to the placed foot's 0.25 mm and 0.05 degrees; the body rotation
// (align_body) within 0.01 degrees beyond its turn's lag (see kTurnLagPerStep).
// The float oracle is measured the same way against double and printed only,
// to show where plain float code stands. The feet trace runs every 2.0 limb
// setting (spheres, soles on slopes, smoothing, the speed release, moving
// ground, smoothstep fades); the body trace 2.0's pelvis settings (body
// alignment on a hill, a cross slope and a leaning wall, the offset cap, the
// damping time).
//
// The hostile trace is not replayed: its hits are corrupt on purpose and
// some of its steps fail by design, so it tests rejection and error paths,
// not accuracy (mfp-replay checks its hashes in make test).
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
// Before cmocka.h, whose fail() macro breaks <filesystem>.
#include <algorithm>
#include <filesystem>
#include <system_error>

// This cmocka.h (1.1.x) has no extern "C" guard of its own.
extern "C" {
#include <cmocka.h>
}

#include <stdio.h>
#include <string.h>

#include <string>
#include <vector>

#include "oracle/lockstep.h"
#include "oracle/oracle.h"

namespace {

// ------------------------------------------------------------ statistics

// The worst value of one error and where it happened.
struct Worst {
  double value = 0;
  std::string trace;
  int frame = -1, limb = -1;
  void add(double v, const std::string &t, int f, int l) {
    if (v <= value) return;
    value = v, trace = t, frame = f, limb = l;
  }
};

// Every measured error of one oracle against the double oracle's reference.
struct Errors {
  Worst ik_position, ik_rotation, hint, pelvis, knee, ankle, ik_weight, plant_weight, contact, contact_normal;
  Worst body_rotation;      // degrees from the reference's
  Worst body_beyond_lag;    // the same less the turn's allowed lag (kTurnLagPerStep)
  long limb_frames = 0;     // compared
  long disagreements = 0;   // limb-frames whose flags differ (not measured)
  long skip_thresholds = 0; // limb-frames where only one skipped the leg solve (see measure): not
                            // measured for the solved joints and the reached flag
  Worst first_disagreement; // value 1 at the first one
};

// Whether a step skipped the limb's leg solve: the leg is exactly FK (and
// reached) at IK weight 0 with no hip offset (hands' shoulders never move) and
// the body unturned.
template <class T>
bool solve_skipped(const oracle::LimbOutput<T> &o, const oracle::Vec3<T> &pelvis_offset,
                   const oracle::Quat<T> &body_rotation, int limb) {
  return o.ik_weight == T(0) && (limb >= 2 || pelvis_offset == oracle::Vec3<T>(0)) &&
         oracle::angle_degrees(body_rotation, oracle::identity_rotation<T>()) == 0;
}

// Adds one limb's errors of `got` against `want`; pose is the FK pose both
// stepped from; got_skipped and want_skipped say whether each skipped the leg
// solve.
template <class T>
void measure(const oracle::LimbOutput<T> &got, const oracle::LimbOutput<double> &want, bool got_skipped,
             bool want_skipped, const oracle::LimbPose<double> &pose, const std::string &trace, int frame, int limb,
             Errors *e) {
  e->limb_frames++;
  // The skip is a threshold: IK weight 0 and a pelvis offset of exactly 0.
  // The library's damped pelvis approach moves in whole ulps (2^-16 m) and
  // lands on 0 a step before the oracle's (then a few um away), so one
  // skips the solve while the other solves the FK leg onto the FK ankle. With
  // leg_soften, that solve is not the FK leg (the soft reach is shorter than
  // an FK leg in the soft zone: the library itself jumps by as much between
  // its last solved step and its first skipped one), so neither the reached
  // flag nor the solved joints are comparable in that limb-frame. It is
  // counted and printed; everything else in it is still measured.
  const bool skip_differs = got_skipped != want_skipped;
  const int mask = skip_differs ? ~oracle::kFlagReached : ~0;
  if (skip_differs) e->skip_thresholds++;
  if ((got.flags & mask) != (want.flags & mask)) {
    if (e->disagreements++ == 0) e->first_disagreement.add(1, trace, frame, limb);
    return;
  }
  const oracle::LimbOutput<double> g = {glm::dvec3(got.ik_position),    glm::dquat(got.ik_rotation),
                                        glm::dvec3(got.hint_position),  double(got.ik_weight),
                                        double(got.plant_weight),       got.flags,
                                        glm::dvec3(got.contact_point),  glm::dvec3(got.contact_normal),
                                        glm::dquat(got.thigh_rotation), glm::dquat(got.calf_rotation),
                                        glm::dvec3(got.knee_solved)};
  e->ik_position.add(oracle::distance(g.ik_position, want.ik_position), trace, frame, limb);
  e->ik_rotation.add(oracle::angle_degrees(g.ik_rotation, want.ik_rotation), trace, frame, limb);
  e->hint.add(oracle::distance(g.hint_position, want.hint_position), trace, frame, limb);
  e->ik_weight.add(std::abs(g.ik_weight - want.ik_weight), trace, frame, limb);
  e->plant_weight.add(std::abs(g.plant_weight - want.plant_weight), trace, frame, limb);
  e->contact.add(oracle::distance(g.contact_point, want.contact_point), trace, frame, limb);
  e->contact_normal.add(oracle::angle_between_degrees(g.contact_normal, want.contact_normal), trace, frame, limb);
  if (!skip_differs) {
    e->knee.add(oracle::distance(g.knee_solved, want.knee_solved), trace, frame, limb);
    e->ankle.add(oracle::distance(oracle::solved_ankle(g, pose), oracle::solved_ankle(want, pose)), trace, frame,
                 limb);
  }
}

// Both oracles' errors: the library's against the double oracle, and the float oracle's.
struct Measured {
  Errors library, float_oracle;
  Worst body_turn;  // the double oracle's body rotation, degrees from the identity: what the traces turn
  int turn_steps_before[oracle::kMaxTraceCharacters] = {};  // each character's body_turn_steps() a step ago
  int traces = 0;
  long frames = 0;
  std::string failure;  // the first replay failure
};

// The library never lets rounding turn the body faster than align_speed (mfp.h, "Body
// alignment"), so a step that align_speed holds short of the target may come out shorter than the
// exact turn: by up to two roundings of a Q16.16 rotation, 2^-15 rad each. Over a run of such
// steps (the double oracle's body_turn_steps()) those shortfalls add up, and the library, behind,
// may reach the target one step after the oracle: the allowance is this much per step of the
// oracle's run, held one step past its end.
constexpr double kTurnLagPerStep = 2 * 180 / 3.14159265358979323846 / 32768;  // degrees

// Measures one character's step: the library and the float oracle against the double oracle.
void measure_step(const oracle::LockstepStep &s, Measured *m) {
  const std::string &name = s.replay->name;
  const int frame = s.replay->frame;
  const oracle::Output<double> &want = *s.dbl;
  const oracle::Output<float> &flt = *s.flt;
  const oracle::Input<double> in = oracle::to_input<double>(*s.input);
  const glm::dvec3 pelvis = oracle::to_vec<double>(s.library->pelvis_offset);
  m->library.pelvis.add(oracle::distance(pelvis, want.pelvis_offset), name, frame, -1);
  m->float_oracle.pelvis.add(oracle::distance(glm::dvec3(flt.pelvis_offset), want.pelvis_offset), name, frame, -1);
  const glm::dquat body = oracle::to_quat<double>(s.library->body_rotation);
  const double body_error = oracle::angle_degrees(body, want.body_rotation);
  const int turn_steps = s.character->dbl.body_turn_steps();
  const int lag_steps = std::max(turn_steps, m->turn_steps_before[s.index]);
  m->turn_steps_before[s.index] = turn_steps;
  m->library.body_rotation.add(body_error, name, frame, -1);
  m->library.body_beyond_lag.add(body_error - lag_steps * kTurnLagPerStep, name, frame, -1);
  m->float_oracle.body_rotation.add(oracle::angle_degrees(glm::dquat(flt.body_rotation), want.body_rotation), name,
                                    frame, -1);
  m->body_turn.add(oracle::angle_degrees(want.body_rotation, oracle::identity_rotation<double>()), name, frame, -1);
  for (int id = 0; id < MFP_LIMB_COUNT; ++id) {
    if (!(s.character->limbs >> id & 1)) continue;
    const oracle::LimbPose<double> &pose = in.limbs[id];
    const oracle::LimbOutput<double> lib = oracle::from_c<double>(s.library->limbs[id]);
    const bool want_skipped = solve_skipped(want.limbs[id], want.pelvis_offset, want.body_rotation, id);
    measure(lib, want.limbs[id], solve_skipped(lib, pelvis, body, id), want_skipped, pose, name, frame, id,
            &m->library);
    measure(flt.limbs[id], want.limbs[id], solve_skipped(flt.limbs[id], flt.pelvis_offset, flt.body_rotation, id),
            want_skipped, pose, name, frame, id, &m->float_oracle);
  }
}

// Every golden trace but hostile, replayed once for all the tests below.
int replay_all(void **state) {
  static Measured measured;  // lives as long as the group
  // Sorted, as glob() gave them, on every platform (mingw-w64 has no glob()).
  std::vector<std::string> paths;
  std::error_code error;
  for (const auto &entry : std::filesystem::directory_iterator("tests/golden/traces", error))
    if (entry.path().extension() == ".mfpt") paths.push_back(entry.path().generic_string());
  if (error || paths.empty()) return -1;
  std::sort(paths.begin(), paths.end());
  for (const std::string &path : paths) {
    const std::string name = path.substr(path.rfind('/') + 1, path.size() - path.rfind('/') - 6);
    if (name == "hostile") continue;  // corrupt hits: see the top of this file
    std::fill(std::begin(measured.turn_steps_before), std::end(measured.turn_steps_before), 0);
    std::vector<uint8_t> data = oracle::read_trace_file(path.c_str());
    oracle::LockstepReplay *r = new oracle::LockstepReplay();  // large: not on the stack
    r->name = name;
    r->in.data = data.data(), r->in.size = data.size();
    long frames = 0;
    if (data.empty()) r->report("cannot read", -1);
    else if (oracle::replay_lockstep(*r, [](const oracle::LockstepStep &s) { measure_step(s, &measured); }, &frames))
      measured.traces++, measured.frames += frames;
    if (!r->failure.empty() && measured.failure.empty()) measured.failure = r->failure;
    delete r;
  }
  *state = &measured;
  return 0;
}

const Measured &measured(void **state) { return *static_cast<const Measured *>(*state); }

void print_worst(const char *who, const char *what, const Worst &w, double scale, const char *unit) {
  if (w.frame < 0) {
    print_message("%s: %s max 0%s\n", who, what, unit);
  } else if (w.limb < 0) {
    print_message("%s: %s max %.4g%s (%s frame %d)\n", who, what, w.value * scale, unit, w.trace.c_str(), w.frame);
  } else {
    print_message("%s: %s max %.4g%s (%s frame %d limb %d)\n", who, what, w.value * scale, unit, w.trace.c_str(),
                  w.frame, w.limb);
  }
}

void print_errors(const char *who, const Errors &e) {
  print_worst(who, "ik_position", e.ik_position, 1e3, " mm");
  print_worst(who, "ik_rotation", e.ik_rotation, 1, " degrees");
  print_worst(who, "hint_position", e.hint, 1e3, " mm");
  print_worst(who, "pelvis_offset", e.pelvis, 1e3, " mm");
  print_worst(who, "knee_solved", e.knee, 1e3, " mm");
  print_worst(who, "solved ankle", e.ankle, 1e3, " mm");
  print_worst(who, "ik_weight", e.ik_weight, 1, "");
  print_worst(who, "plant_weight", e.plant_weight, 1, "");
  print_worst(who, "contact_point", e.contact, 1e3, " mm");
  print_worst(who, "contact_normal", e.contact_normal, 1, " degrees");
  print_worst(who, "body_rotation", e.body_rotation, 1, " degrees");
  if (e.body_beyond_lag.frame >= 0)
    print_worst(who, "body_rotation beyond its turn's lag", e.body_beyond_lag, 1, " degrees");
  print_message("%s: %ld limb-frames whose leg solve only one side skipped (solved joints and reached flag not compared)\n", who,
                e.skip_thresholds);
  print_message("%s: %ld limb-frames compared, %ld with different flags%s%s\n", who, e.limb_frames, e.disagreements,
                e.disagreements ? ", first in " : "",
                e.disagreements ? (e.first_disagreement.trace + " frame " + std::to_string(e.first_disagreement.frame) +
                                   " limb " + std::to_string(e.first_disagreement.limb))
                                      .c_str()
                                : "");
}

// ------------------------------------------------------------ the tests

void every_trace_replays_exactly(void **state) {
  const Measured &m = measured(state);
  print_message("accuracy: %d golden traces (%ld frames) replayed in lockstep; hostile skipped\n", m.traces,
                m.frames);
  print_errors("accuracy", m.library);
  print_errors("float oracle", m.float_oracle);
  if (!m.failure.empty()) print_message("replay failed: %s\n", m.failure.c_str());
  assert_true(m.failure.empty());
  assert_int_equal(m.traces, 10);  // the eleven of tools/trace/TRACE_FORMAT.md but hostile
}

void discrete_state_agrees(void **state) {
  const Errors &e = measured(state).library;
  assert_true(e.limb_frames > 0);
  assert_int_equal(e.disagreements, 0);
}

void placed_foot_within_a_quarter_millimetre(void **state) {
  assert_true(measured(state).library.ik_position.value <= 0.25e-3);
}

void foot_rotation_within_five_hundredths_of_a_degree(void **state) {
  assert_true(measured(state).library.ik_rotation.value <= 0.05);
}

// The contact is the foot hit as reported (a sphere's too, not its resting point), held while
// the ray misses: held to the placed foot's bounds.
void contact_within_the_placed_foot_bounds(void **state) {
  assert_true(measured(state).library.contact.value <= 0.25e-3);
  assert_true(measured(state).library.contact_normal.value <= 0.05);
}

void hint_and_pelvis_within_half_a_millimetre(void **state) {
  assert_true(measured(state).library.hint.value <= 0.5e-3);
  assert_true(measured(state).library.pelvis.value <= 0.5e-3);
}

void solved_leg_within_half_a_millimetre(void **state) {
  assert_true(measured(state).library.knee.value <= 0.5e-3);
  assert_true(measured(state).library.ankle.value <= 0.5e-3);
}

// The body trace turns the body by 15 degrees (its hill) and more: the bound measures real turns.
void body_rotation_within_a_hundredth_of_a_degree(void **state) {
  const Measured &m = measured(state);
  print_worst("accuracy", "double oracle's body turn", m.body_turn, 1, " degrees");
  assert_true(m.body_turn.value >= 10);
  assert_true(m.library.body_beyond_lag.value <= 0.01);
}

// The error measures themselves, on rotations and points of known distance.
void error_measures_are_right(void **state) {
  (void)state;
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 2, -3));
  const glm::dquat q = glm::angleAxis(glm::radians(0.02), axis), turn = glm::angleAxis(glm::radians(170.0), axis);
  const glm::dquat identity(1, 0, 0, 0);
  assert_true(std::abs(oracle::angle_degrees(identity, q) - 0.02) < 1e-9);
  assert_true(std::abs(oracle::angle_degrees(-q, identity) - 0.02) < 1e-9);  // either sign
  assert_true(std::abs(oracle::angle_degrees(turn, identity) - 170.0) < 1e-9);
  assert_true(std::abs(oracle::distance(glm::dvec3(1, 2, 3), glm::dvec3(4, 6, 3)) - 5.0) < 1e-12);
  oracle::LimbOutput<double> o = {};
  o.knee_solved = glm::dvec3(0, 1, 0);
  o.calf_rotation = glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 0, 1));
  const oracle::LimbPose<double> pose = {glm::dvec3(0, 0, 0), glm::dvec3(0, 0.5, 0), glm::dvec3(0, 1, 0), identity};
  // The FK calf (0, -0.5, 0) turned 90 degrees about z is (0.5, 0, 0).
  assert_true(oracle::distance(oracle::solved_ankle(o, pose), glm::dvec3(0.5, 1, 0)) < 1e-12);
}

// The two-bone solve on its own, over random chains the traces do not reach:
// mfp_solve_two_bone against the double oracle's, from the same fixed-point
// input. Three kinds of chain are measured apart:
// - ill-conditioned: near full fold, or with the target next to the hip, the
//   knee's offset from the hip-target line has a near-infinite slope in the
//   reach, and a hint close to that line gives the bend direction from a
//   short vector: there rounding to Q16.16 moves the exact solve itself (the
//   knee by more than 0.05 mm, or a bone by more than 0.02 degrees, for
//   2 ulps of target or hint along any axis);
// - softened: the target is in the soft zone (leg_soften), where the knee's
//   offset grows as the root of the reach's shortfall from full extension
//   (the library carries that shortfall in Q32.32, so it is not quantised);
// - the rest, which must meet the leg-solve bounds (0.5 mm, and 0.05 degrees
//   for the bone rotations); ill-conditioned and softened chains must meet
//   them beyond their own 2-ulp sensitivity. The ankle is bounded everywhere,
//   and the reached flags must agree but within the ankle's error of the
//   tolerance.
void two_bone_solve_within_half_a_millimetre(void **state) {
  (void)state;
  uint64_t seed = 12345;
  auto uniform = [&seed](double lo, double hi) {  // splitmix64
    uint64_t z = (seed += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return lo + (hi - lo) * (double)((z ^ (z >> 31)) >> 11) / 9007199254740992.0;
  };
  auto direction = [&uniform]() {
    glm::dvec3 v;
    do {
      v.x = uniform(-1, 1);
      v.y = uniform(-1, 1);
      v.z = uniform(-1, 1);
    } while (glm::length(v) < 0.1 || glm::length(v) > 1);
    return glm::normalize(v);
  };
  auto fixed = [](const glm::dvec3 &v) {
    return mfp_vec3{mfp_fixed_from_double(v.x), mfp_fixed_from_double(v.y), mfp_fixed_from_double(v.z)};
  };
  enum { kWell, kIllConditioned, kSoftened, kKinds };
  static const char *const kind_names[kKinds] = {"two-bone", "two-bone ill-conditioned", "two-bone softened"};
  Worst knee[kKinds], rotation[kKinds], ankle, excess_knee, excess_rotation, formulation;
  int counts[kKinds] = {}, flag_thresholds = 0, flag_disagreements = 0;
  const int kChains = 100000;
  for (int i = 0; i < kChains; ++i) {
    // One draw per statement: the order of function arguments is unspecified.
    glm::dvec3 hip;
    hip.x = uniform(-50, 50);
    hip.y = uniform(-5, 5);
    hip.z = uniform(-50, 50);
    const double thigh = uniform(0.1, 0.6);
    const double calf = uniform(0.1, 0.6);
    const glm::dvec3 knee_fk = hip + direction() * thigh;
    const glm::dvec3 ankle_fk = knee_fk + direction() * calf;
    const glm::dvec3 target_direction = direction();
    const glm::dvec3 target = hip + target_direction * (uniform(0, 1.2) * (thigh + calf));
    const glm::dvec3 hint_direction = direction();
    const glm::dvec3 hint = knee_fk + hint_direction * uniform(0.05, 0.5);
    const double soften = i % 4 == 0 ? 0 : uniform(0, 1);
    const mfp_two_bone_input in = {fixed(hip),    fixed(knee_fk), fixed(ankle_fk),
                                   fixed(target), fixed(hint),    mfp_fixed_from_double(soften)};
    mfp_two_bone_output got;
    assert_int_equal(mfp_solve_two_bone(&in, &got), MFP_OK);
    const oracle::TwoBoneInput<double> oin = {oracle::to_vec<double>(in.hip),    oracle::to_vec<double>(in.knee),
                                              oracle::to_vec<double>(in.ankle),  oracle::to_vec<double>(in.target),
                                              oracle::to_vec<double>(in.hint),   oracle::to_scalar<double>(in.soften)};
    oracle::TwoBoneOutput<double> want, by_turns;
    assert_true(oracle::solve_two_bone(oin, &want));
    // The library's formulation of the deltas (a base rotation and a turn about the bend normal)
    // is the same rotation as frame to frame, in exact arithmetic.
    assert_true((oracle::solve_two_bone<double, true>(oin, &by_turns)));
    formulation.add(std::max(oracle::angle_degrees(by_turns.upper_rotation, want.upper_rotation),
                             oracle::angle_degrees(by_turns.lower_rotation, want.lower_rotation)),
                    "chain", i, -1);

    const double d = glm::distance(oin.hip, oin.target);
    const double t = glm::distance(oin.hip, oin.knee), c = glm::distance(oin.knee, oin.ankle);
    // How far the exact solve moves when the target or the hint moves by
    // 2 ulps along any axis (the library rounds every intermediate to Q16.16).
    double knee_sensitivity = 0, rotation_sensitivity = 0;
    for (int axis = 0; axis < 6; ++axis) {
      for (double sign : {-2.0 / 65536, 2.0 / 65536}) {
        oracle::TwoBoneInput<double> moved = oin;
        (axis < 3 ? moved.target : moved.hint)[axis % 3] += sign;
        oracle::TwoBoneOutput<double> other;
        oracle::solve_two_bone(moved, &other);
        knee_sensitivity = std::max(knee_sensitivity, glm::distance(other.knee, want.knee));
        rotation_sensitivity = std::max({rotation_sensitivity,
                                         oracle::angle_degrees(other.upper_rotation, want.upper_rotation),
                                         oracle::angle_degrees(other.lower_rotation, want.lower_rotation)});
      }
    }
    const bool softened = oracle::solve_reach(d, t, c, oin.soften) < std::min(d, t + c);
    const int kind = softened                                                          ? kSoftened
                     : knee_sensitivity > 0.05e-3 || rotation_sensitivity > 0.02 ? kIllConditioned
                                                                                 : kWell;
    counts[kind]++;
    const double knee_error = oracle::distance(oracle::to_vec<double>(got.knee), want.knee);
    const double rotation_error =
        std::max(oracle::angle_degrees(oracle::to_quat<double>(got.upper_rotation), want.upper_rotation),
                 oracle::angle_degrees(oracle::to_quat<double>(got.lower_rotation), want.lower_rotation));
    knee[kind].add(knee_error, "chain", i, -1);
    rotation[kind].add(rotation_error, "chain", i, -1);
    // The error beyond what 2 ulps of input explain must be within the bounds.
    excess_knee.add(knee_error - knee_sensitivity, "chain", i, -1);
    excess_rotation.add(rotation_error - rotation_sensitivity, "chain", i, -1);
    ankle.add(oracle::distance(oracle::to_vec<double>(got.ankle), want.ankle), "chain", i, -1);
    // The flag compares a distance the library has within 0.05 mm (the ankle bound above, 0.03 mm measured).
    if (std::abs(glm::distance(want.ankle, oin.target) - 1.0 / 1024) < 0.05e-3) flag_thresholds++;
    else if ((got.reached != 0) != want.reached) flag_disagreements++;
  }
  for (int k = 0; k < kKinds; ++k) {
    print_message("%s: %d chains\n", kind_names[k], counts[k]);
    print_worst(kind_names[k], "knee", knee[k], 1e3, " mm");
    print_worst(kind_names[k], "bone rotation", rotation[k], 1, " degrees");
  }
  print_worst("two-bone", "ankle (all chains)", ankle, 1e3, " mm");
  print_worst("two-bone", "knee beyond its 2-ulp sensitivity", excess_knee, 1e3, " mm");
  print_worst("two-bone", "rotation beyond its 2-ulp sensitivity", excess_rotation, 1, " degrees");
  print_message("two-bone: %d reached flags at the tolerance, %d disagreeing\n", flag_thresholds, flag_disagreements);
  print_worst("two-bone", "double oracle, deltas by turns against frame to frame", formulation, 1, " degrees");
  assert_true(formulation.value <= 1e-6);
  assert_int_equal(flag_disagreements, 0);
  assert_true(counts[kWell] > kChains * 45 / 100);  // about half are well conditioned (49.7% of these)
  assert_true(knee[kWell].value <= 0.5e-3 && ankle.value <= 0.5e-3);
  // The knee within 0.1 mm of the double oracle's wherever the input's own rounding allows it.
  assert_true(knee[kWell].value <= 0.1e-3 && excess_knee.value <= 0.1e-3);
  assert_true(rotation[kWell].value <= 0.05);
  assert_true(excess_knee.value <= 0.5e-3 && excess_rotation.value <= 0.05);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(every_trace_replays_exactly),
      cmocka_unit_test(discrete_state_agrees),
      cmocka_unit_test(placed_foot_within_a_quarter_millimetre),
      cmocka_unit_test(foot_rotation_within_five_hundredths_of_a_degree),
      cmocka_unit_test(contact_within_the_placed_foot_bounds),
      cmocka_unit_test(hint_and_pelvis_within_half_a_millimetre),
      cmocka_unit_test(solved_leg_within_half_a_millimetre),
      cmocka_unit_test(body_rotation_within_a_hundredth_of_a_degree),
      cmocka_unit_test(error_measures_are_right),
      cmocka_unit_test(two_bone_solve_within_half_a_millimetre),
  };
  return cmocka_run_group_tests(tests, replay_all, nullptr);
}

// mfp-sim's measures of what a player would see (tools/mfp-sim/measures.h, body_tilt.h) and
// --check's bounds: taken on hand-placed feet over planes, and on hand-made records, whose answers
// come from geometry; and once through real runs, on a 20° slope, a moving platform, a 12° ramp
// under a quadruped and a wall leaning 6° over a climber.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>

#include "temporary_folder.hpp"

// This cmocka.h (1.1.x) has no extern "C" guard of its own.
extern "C" {
#include <cmocka.h>
}

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <string>
#include <vector>

// The writers are part of the mfp-sim program, not of the library: this test
// links the program's objects but main.o (the Makefile's SIM_LIB_OBJ).
#include "../tools/mfp-sim/body_tilt.h"
#include "../tools/mfp-sim/csv.h"
#include "../tools/mfp-sim/measures.h"
#include "../tools/mfp-sim/run.h"
#include "../tools/mfp-sim/scenario.h"
#include "../tools/mfp-sim/summary.h"
#include "../tools/mfp-sim/svg/svg.h"
#include "sim_test_helpers.hpp"

namespace {

// ------------------------------------------------------------- measures

constexpr double kPi = 3.14159265358979323846;

// A limb-frame placed by hand: the ankle at (x, y, z), the FK foot at rest
// facing +z, the placed foot turned by placed.
sim::LimbFrame placed_foot(mfp_vec3 ankle, mfp_quat placed) {
  sim::LimbFrame l;
  l.fk = ankle;
  l.ik = ankle;
  l.ik_rotation = placed;
  l.ik_weight = MFP_FIXED_ONE;
  l.flags = MFP_FLAG_ACTIVE | MFP_FLAG_GROUNDED;
  return l;
}

// A rotation of degrees about +x (positive turns +z toward -y).
mfp_quat about_x(double degrees) {
  const double h = degrees * kPi / 360;
  return {fx(sin(h)), 0, 0, fx(cos(h))};
}
mfp_quat about_y(double degrees) {
  const double h = degrees * kPi / 360;
  return {0, fx(sin(h)), 0, fx(cos(h))};
}

mfp_quat about_z(double degrees) {
  const double h = degrees * kPi / 360;
  return {0, 0, fx(sin(h)), fx(cos(h))};
}

mfp_ground *plane_ground(double nx, double ny, double nz) {
  mfp_ground *g = nullptr;
  assert_int_equal(mfp_ground_create(nullptr, &g), MFP_OK);
  assert_int_equal(mfp_ground_add_plane(g, v3(0, 0, 0), v3(nx, ny, nz), 0), MFP_OK);
  return g;
}

mfp_limb_def mec_foot() {
  mfp_limb_def def;
  mfp_limb_def_default(&def, MFP_LIMB_LEFT_FOOT);  // foot 0.1 high, 0.22 long, 0.05 half wide
  return def;
}

const mfp_quat kIdentity = {0, 0, 0, MFP_FIXED_ONE};

// On y = 0: a flat foot 3 mm low sinks 3 mm, 5 mm high floats 5 mm, at any yaw.
void test_sole_on_flat_ground(void **) {
  mfp_ground *g = plane_ground(0, 1, 0);
  const mfp_limb_def def = mec_foot();
  sim::SoleMeasure m = sim::measure_sole(g, placed_foot(v3(0.3, 0.1 - 0.003, 2), kIdentity), def, kIdentity);
  assert_true(m.measured);
  assert_true(fabs(m.sink - 0.003) < 2e-5);
  assert_true(m.gap == 0);
  m = sim::measure_sole(g, placed_foot(v3(0.3, 0.105, 2), kIdentity), def, kIdentity);
  assert_true(fabs(m.gap - 0.005) < 2e-5);
  assert_true(m.sink == 0);
  // Yawed 30° by the animation, placed flat (placed = FK): the same sole.
  sim::LimbFrame yawed = placed_foot(v3(-1, 0.097, 0), about_y(30));
  yawed.fk_rotation = about_y(30);
  m = sim::measure_sole(g, yawed, def, kIdentity);
  assert_true(fabs(m.sink - 0.003) < 2e-5 && m.gap == 0);
  // Nothing under the foot: not measured.
  mfp_ground *empty = nullptr;
  assert_int_equal(mfp_ground_create(nullptr, &empty), MFP_OK);
  assert_false(sim::measure_sole(empty, yawed, def, kIdentity).measured);
  mfp_ground_destroy(empty);
  mfp_ground_destroy(g);
}

// On a ramp rising 20° along +z (normal n = (0, cos 20°, -sin 20°)), a foot
// pitched 20° up to lie along it, with the contact C = 0 under the ankle:
// - Mec's ankle C + up * h puts the sole h (1 - cos 20°) under the plane;
// - the ankle C + n * h puts it on the plane;
// - a foot left flat at C + up * h has its heel on the plane and its toe
//   corners L sin 20° under it.
void test_sole_on_a_ramp(void **) {
  const double a = 20 * kPi / 180, h = 0.1, length = 0.22;
  mfp_ground *g = plane_ground(0, cos(a), -sin(a));
  const mfp_limb_def def = mec_foot();
  sim::SoleMeasure m = sim::measure_sole(g, placed_foot(v3(0, h, 0), about_x(-20)), def, kIdentity);
  assert_true(fabs(m.sink - h * (1 - cos(a))) < 5e-5);  // 6.03 mm
  assert_true(m.gap == 0);
  m = sim::measure_sole(g, placed_foot(v3(0, h * cos(a), -h * sin(a)), about_x(-20)), def, kIdentity);
  assert_true(m.sink < 5e-5 && m.gap < 5e-5);
  m = sim::measure_sole(g, placed_foot(v3(0, h, 0), kIdentity), def, kIdentity);
  assert_true(fabs(m.sink - length * sin(a)) < 5e-5);  // 75.2 mm
  assert_true(m.gap == 0);
  mfp_ground_destroy(g);
  // Falling 20° along +z, the same flat foot 1 cm high: its heel is the
  // lowest corner, 1 cm cos 20° from the plane; its toe is higher.
  g = plane_ground(0, cos(a), sin(a));
  m = sim::measure_sole(g, placed_foot(v3(0, h + 0.01, 0), kIdentity), def, kIdentity);
  assert_true(fabs(m.gap - 0.01 * cos(a)) < 5e-5);
  assert_true(m.sink == 0);
  mfp_ground_destroy(g);
}

// A one-limb scenario of n frames and its record, every frame the FK foot
// at the origin, active, grounded, at full IK weight.
sim::Scenario one_foot(int frames) {
  sim::Scenario s;
  s.name = "one foot";
  s.frames = frames;
  sim::CharacterSpec c;
  c.name = "foot";
  c.limbs.push_back(mec_foot());
  s.characters.push_back(c);
  s.segments.push_back({"all", 0, 0, frames, false, {}});
  return s;
}

sim::RunRecord still_foot(int frames) {
  sim::RunRecord r;
  r.frames.assign((size_t)frames, std::vector<sim::CharacterFrame>(1));
  for (auto &frame : r.frames) frame[0].limbs[0] = placed_foot(v3(0, 0.1, 0), kIdentity);
  r.rays_per_step.assign((size_t)frames, 0);
  r.rays_per_character.assign((size_t)frames, std::vector<int32_t>(1, 0));
  r.step_seconds.assign((size_t)frames, 0);
  r.final_state_hash = {0};
  return r;
}

sim::SegmentSummary summarize_one(const sim::Scenario &s, sim::RunRecord *r) {
  sim::measure_motion(s, r);
  const std::vector<sim::SegmentSummary> rows = sim::summarize(s, *r);
  assert_int_equal((int)rows.size(), 1);
  return rows[0];
}

// The placed ankle drops 0.15 m in one frame of 1/60 s (Q16 dt 1092) while
// the FK ankle stays: 0.15 / dt = 9.0 m/s. The FK ankle dropping with it is
// no pop.
void test_pop_is_the_ankle_speed_beyond_the_animation(void **) {
  const sim::Scenario s = one_foot(4);
  const double dt = 1092 / 65536.0;
  sim::RunRecord r = still_foot(4);
  r.frames[2][0].limbs[0].ik.y = fx(0.1 - 0.15);
  r.frames[3][0].limbs[0].ik.y = fx(0.1 - 0.15);
  const double expected = (mfp_fixed_to_double(fx(0.1)) - mfp_fixed_to_double(fx(0.1 - 0.15))) / dt;
  assert_true(fabs(expected - 9.0) < 0.01);
  assert_true(fabs(summarize_one(s, &r).pop - expected) < 1e-9);
  assert_true(r.frames[3][0].limbs[0].pop == 0);
  r.frames[2][0].limbs[0].fk.y = r.frames[3][0].limbs[0].fk.y = fx(0.1 - 0.15);
  assert_true(summarize_one(s, &r).pop == 0);
}

// A plant on a platform moving 1 m/s along +z for 60 frames: the surface
// under it moves by 1092/65536 m a frame; the placed ankle moves with it
// and slides 4 mm more along +x by the last frame: skate 4 mm.
void test_skate_is_drift_over_the_moving_surface(void **) {
  const int n = 61;
  const sim::Scenario s = one_foot(n);
  sim::RunRecord r = still_foot(n);
  for (int f = 0; f < n; ++f) {
    sim::LimbFrame &l = r.frames[(size_t)f][0].limbs[0];
    l.surface_shift = {0, 0, 1092 * f};
    l.ik = {fx(0.004 * f / (n - 1)), fx(0.1 + 0.02 * f / n), fx(0.5) + 1092 * f};  // up and down is not skating
    l.plant_weight = MFP_FIXED_ONE;
    l.flags |= f > 0 ? MFP_FLAG_PLANTED : 0;
  }
  const double slid = mfp_fixed_to_double(fx(0.004)) - mfp_fixed_to_double(fx(0.004 / (n - 1)));  // from frame 1
  assert_true(fabs(summarize_one(s, &r).skate - slid) < 1e-9);
  assert_true(fabs(slid - 0.004) < 1e-4);
  // The same motion on static ground is a skate of the whole 1 m/s.
  for (auto &frame : r.frames) frame[0].limbs[0].surface_shift = {};
  assert_true(summarize_one(s, &r).skate > 0.9);
}

// Stretched: solve_leg on, IK weight above 0, no MFP_FLAG_REACHED.
void test_stretch_counts_unreached_solved_legs(void **) {
  const sim::Scenario s = one_foot(6);
  sim::RunRecord r = still_foot(6);
  for (int f = 0; f < 6; ++f) r.frames[(size_t)f][0].limbs[0].solve_leg = true;
  r.frames[1][0].limbs[0].flags |= MFP_FLAG_REACHED;
  r.frames[2][0].limbs[0].ik_weight = 0;
  r.frames[3][0].limbs[0].solve_leg = false;
  assert_int_equal(summarize_one(s, &r).stretch_frames, 3);  // frames 0, 4, 5
}

// --check: each measure against its segment's bound; unbounded is unchecked.
void test_check_holds_each_bound(void **) {
  sim::SegmentSummary row;
  row.name = "stairs";
  row.character = "walker";
  row.pop = 9;
  row.sole_sink = 0.006;
  FILE *out = tmpfile();
  assert_non_null(out);
  assert_true(sim::check_bounds(out, {row}));  // default: sole and pop unbounded
  row.bounds.pop = fx(8.5);
  assert_false(sim::check_bounds(out, {row}));
  row.bounds.pop = fx(9.5);
  row.bounds.sole = fx(0.001);
  assert_false(sim::check_bounds(out, {row}));
  row.bounds.sole = fx(0.0065);
  row.skate = 0.0011;  // over the default 1 mm
  assert_false(sim::check_bounds(out, {row}));
  row.skate = 0.0009;
  row.stretch_frames = 1;  // over the default 0
  assert_false(sim::check_bounds(out, {row}));
  row.stretch_frames = 0;
  assert_true(sim::check_bounds(out, {row}));
  fclose(out);
}

// ------------------------------------------------------------- the body

// Four limbs at their defaults (up +y, forward +z).
sim::CharacterSpec four_limbs() { return character("four", sim::GaitKind::kQuadrupedWalk, 4); }

// A frame with the four placed ankles 0.1 m over the plane through the
// origin whose height is y = z tan(pitch) + x tan(roll): feet at z = 0, hands
// 0.6 m ahead along `ahead` (the root turned by yaw), 0.12 m to either side.
sim::CharacterFrame on_plane(double pitch, double roll, double yaw) {
  sim::CharacterFrame cf{};
  cf.root_rotation = about_y(yaw);
  const double a = yaw * kPi / 180;
  const double fx_ = sin(a), fz = cos(a);  // forward
  for (int l = 0; l < 4; ++l) {
    const double side = l % 2 ? 0.12 : -0.12, ahead = l >= 2 ? 0.6 : 0;
    // right = (cos yaw, 0, -sin yaw): up x forward's side, as the gait has it.
    const double x = ahead * fx_ + side * fz, z = ahead * fz - side * fx_;
    const double y = z * tan(pitch * kPi / 180) + x * tan(roll * kPi / 180);
    cf.limbs[l] = placed_foot(v3(x, y + 0.1, z), kIdentity);
  }
  return cf;
}

mfp_ground *tilted_plane(double pitch, double roll) {  // y = z tan(pitch) + x tan(roll)
  return plane_ground(-tan(roll * kPi / 180), 1, -tan(pitch * kPi / 180));
}

// How far the body's pitch and roll are from the ground's: the larger, degrees.
double off_ground(const sim::BodyTilt &t) {
  return fmax(fabs(t.body_pitch - t.ground_pitch), fabs(t.body_roll - t.ground_roll));
}

// On a plane rising 12° along the spine: the ground's pitch is 12° and its
// roll 0, whatever the body; a body left as animated is 12° off it, one
// turned by the rotation taking up onto the plane's normal (12° about +x,
// turning +y toward -z) is on it. The same across: 7° about -z, along +x.
void test_body_tilt_against_a_plane(void **) {
  mfp_ground *g = tilted_plane(12, 0);
  sim::CharacterFrame cf = on_plane(12, 0, 0);
  sim::BodyTilt t = sim::measure_body_tilt(g, cf, four_limbs());
  assert_true(t.measured);
  assert_true(fabs(t.ground_pitch - 12) < 0.01 && fabs(t.ground_roll) < 0.01);
  assert_true(t.body_pitch == 0 && t.body_roll == 0);
  assert_true(fabs(off_ground(t) - 12) < 0.01);
  cf.body_rotation = about_x(-12);  // y -> (0, cos 12°, -sin 12°), the plane's normal
  t = sim::measure_body_tilt(g, cf, four_limbs());
  assert_true(fabs(t.body_pitch - 12) < 0.01 && fabs(t.body_roll) < 0.01);
  assert_true(off_ground(t) < 0.01);
  cf.body_rotation = about_x(12);  // the wrong way: 24° off
  assert_true(fabs(off_ground(sim::measure_body_tilt(g, cf, four_limbs())) - 24) < 0.01);
  mfp_ground_destroy(g);

  // Rising 7° to the right (+x, the side axis up x forward): roll 7°, taken
  // up by 7° about +z (y -> (-sin 7°, cos 7°, 0)).
  g = tilted_plane(0, 7);
  cf = on_plane(0, 7, 0);
  t = sim::measure_body_tilt(g, cf, four_limbs());
  assert_true(fabs(t.ground_roll - 7) < 0.01 && fabs(t.ground_pitch) < 0.01);
  cf.body_rotation = about_z(7);
  t = sim::measure_body_tilt(g, cf, four_limbs());
  assert_true(fabs(t.body_roll - 7) < 0.01 && off_ground(t) < 0.01);
  mfp_ground_destroy(g);

  // Facing +x (yawed 90°) on the plane rising 10° along +x: the pitch is the spine's.
  g = tilted_plane(0, 10);
  t = sim::measure_body_tilt(g, on_plane(0, 10, 90), four_limbs());
  assert_true(fabs(t.ground_pitch - 10) < 0.01 && fabs(t.ground_roll) < 0.01);
  mfp_ground_destroy(g);
}

// Three limbs are enough; two, three in a line, or no ground under them are not.
void test_body_tilt_needs_three_limbs_on_ground(void **) {
  mfp_ground *g = tilted_plane(12, 0);
  sim::CharacterFrame cf = on_plane(12, 0, 0);
  cf.limbs[3].flags = 0;  // the right hand inactive
  sim::BodyTilt t = sim::measure_body_tilt(g, cf, four_limbs());
  assert_true(t.measured && fabs(t.ground_pitch - 12) < 0.01);
  cf.limbs[2].flags = 0;
  assert_false(sim::measure_body_tilt(g, cf, four_limbs()).measured);
  cf = on_plane(12, 0, 0);
  for (int l = 0; l < 4; ++l) cf.limbs[l].ik.x = 0;  // all on the spine's line
  assert_false(sim::measure_body_tilt(g, cf, four_limbs()).measured);
  mfp_ground *empty = nullptr;
  assert_int_equal(mfp_ground_create(nullptr, &empty), MFP_OK);
  assert_false(sim::measure_body_tilt(empty, on_plane(12, 0, 0), four_limbs()).measured);
  mfp_ground_destroy(empty);
  mfp_ground_destroy(g);
}

// --check on the body: over its bound fails, within passes, and a bounded
// body that was never measured (fewer than three limbs) fails too.
void test_check_holds_the_body(void **) {
  sim::SegmentSummary row;
  row.name = "hill";
  row.character = "quadruped";
  row.body_measured = true;
  row.body_off = 2.0;
  FILE *out = tmpfile();
  assert_non_null(out);
  assert_true(sim::check_bounds(out, {row}));  // unbounded by default
  row.bounds.body = fx(1);
  assert_false(sim::check_bounds(out, {row}));
  row.bounds.body = fx(2.5);
  assert_true(sim::check_bounds(out, {row}));
  row.body_measured = false;
  row.body_off = 0;
  assert_false(sim::check_bounds(out, {row}));
  fclose(out);
}

// A real run: a quadruped walking up a 12° plane. With align_body its body
// settles onto the plane (its pitch within 0.1° of 12° once turned, 12° at
// 90°/s in well under the first second); as animated it stays 12° off.
void test_a_quadruped_aligns_its_body_on_a_ramp(void **) {
  const double pitch = 12;
  sim::Scenario s = one_plane("ramp", 180, v3(0, 1, -tan(pitch * kPi / 180)));
  for (int aligned = 0; aligned < 2; ++aligned) {
    sim::CharacterSpec q = four_limbs();
    q.name = aligned ? "aligned" : "animated";
    q.gait.speed = fx(0.6);
    q.pelvis.align_body = aligned;
    for (mfp_limb_def &d : q.limbs) d.auto_extra_ray_distance = 1, d.extra_ray_distance_max = fx(0.4);
    s.characters.push_back(q);
    s.segments.push_back({q.name, aligned, 60, s.frames, false, {}});
  }
  sim::RunOptions options;
  sim::RunRecord r;
  std::string error;
  assert_true(sim::run_scenario(s, options, &r, &error));
  const std::vector<sim::SegmentSummary> rows = sim::summarize(s, r);
  print_message("on a %.0f deg ramp: ground %.3f/%.3f deg; body off it %.3f deg as animated, %.3f deg aligned\n",
                pitch, rows[1].ground_pitch, rows[1].ground_roll, rows[0].body_off, rows[1].body_off);
  for (const sim::SegmentSummary &row : rows) {
    assert_true(row.body_measured);
    assert_true(fabs(row.ground_pitch - pitch) < 0.05 && row.ground_roll < 0.05);
  }
  assert_true(fabs(rows[0].body_off - pitch) < 0.05);
  assert_true(rows[1].body_off < 0.1);
}

// A real run: a climber (up +x, forward +y: the vertical wall's frame, never
// changed) on a wall that leans out toward it by 6°, the plane x = y tan 6°.
// The gait keeps the root on the wall (within 2 mm: its 0.1 m sphere
// touches the leaning face 1.1 mm above its centre's height, tan 6° sin 6°
// 0.1 m out); the plane fitted under the limbs has the wall's pitch, 6°;
// and once settled the aligned body tilts with the wall, to within 0.02° of
// 6°, while the animated one stays upright.
void test_a_climber_tilts_with_a_leaning_wall(void **) {
  const double lean = 6, tan_lean = tan(lean * kPi / 180);
  sim::Scenario s = one_plane("leaning wall", 180, v3(1, -tan_lean, 0));
  for (int aligned = 0; aligned < 2; ++aligned) {
    sim::CharacterSpec c = character(aligned ? "aligned" : "animated", sim::GaitKind::kClimb, 4);
    for (mfp_limb_def &d : c.limbs) d.up = v3(1, 0, 0), d.forward = v3(0, 1, 0), d.extra_ray_distance = fx(0.05);
    c.gait.start = v3(0, 0.6, 0);
    c.gait.speed = fx(0.25), c.gait.period = fx(1.6), c.gait.lift = fx(0.2);
    c.rig.hip_height = fx(0.5), c.rig.body_length = fx(0.8);
    c.pelvis.align_body = aligned;
    s.characters.push_back(c);
  }
  sim::RunOptions options;
  sim::RunRecord r;
  std::string error;
  assert_true(sim::run_scenario(s, options, &r, &error));
  double worst_root = 0, worst_ground = 0, worst_body[2] = {0, 0};
  for (int f = 0; f < s.frames; ++f)
    for (int c = 0; c < 2; ++c) {
      const sim::CharacterFrame &cf = r.frames[(size_t)f][(size_t)c];
      const double y = mfp_fixed_to_double(cf.root.y);
      worst_root = fmax(worst_root, fabs(mfp_fixed_to_double(cf.root.x) - y * tan_lean));
      if (f < 60) continue;
      assert_true(cf.body.measured);
      worst_ground = fmax(worst_ground, fmax(fabs(cf.body.ground_pitch - lean), fabs(cf.body.ground_roll)));
      const double body_lean = c ? lean : 0;
      worst_body[c] = fmax(worst_body[c], fmax(fabs(cf.body.body_pitch - body_lean), fabs(cf.body.body_roll)));
    }
  print_message("on a wall leaning %.0f deg: root off the wall %.2f mm; ground off %.0f deg by %.4f deg; "
                "body off upright (animated) %.4f deg, off %.0f deg (aligned) %.4f deg\n",
                lean, 1000 * worst_root, lean, worst_ground, worst_body[0], lean, worst_body[1]);
  assert_true(worst_root < 0.002);
  assert_true(worst_ground < 0.01);
  assert_true(worst_body[0] < 0.001);
  assert_true(worst_body[1] < 0.02);
}

// A real run with Mec's defaults walking up a 20° plane: the heel sinks
// foot_height (1 - cos 20°) = 6.03 mm, and no more.
void test_mec_sinks_the_heel_on_a_20_degree_slope(void **) {
  const double a = 20 * kPi / 180;
  sim::Scenario s = one_plane("20 deg", 240, v3(0, cos(a), -sin(a)));
  s.characters.push_back(biped("walker", sim::GaitKind::kWalk));
  sim::RunOptions options;
  sim::RunRecord r;
  std::string error;
  assert_true(sim::run_scenario(s, options, &r, &error));
  const std::vector<sim::SegmentSummary> rows = sim::summarize(s, r);
  print_message("Mec on 20 deg: sole sink %.3f mm, gap %.3f mm\n", 1000 * rows[0].sole_sink, 1000 * rows[0].sole_gap);
  assert_true(fabs(rows[0].sole_sink - 0.1 * (1 - cos(a))) < 0.0002);
  assert_true(rows[0].sole_gap < 0.0002);
}

// A box moving 1 m/s along +x with an idler carried on it: the run moves the
// box by 1092/65536 m a frame and its hits report the velocity, so the
// surface under each foot has moved f * 1092 (Q16) by frame f.
void test_a_platform_moves_under_its_rider(void **) {
  sim::Scenario s;
  s.name = "platform";
  s.frames = 60;
  sim::Shape box;
  box.kind = sim::ShapeKind::kBox;
  box.point = v3(0, -0.5, 0);
  box.vector = v3(0.3, 0.5, 1);  // narrow: a rider on an unmoved box walks off it in 11 frames
  box.velocity = v3(1, 0, 0);
  s.ground.push_back(box);
  sim::CharacterSpec rider = biped("rider", sim::GaitKind::kIdle);
  rider.gait.carry = v3(1, 0, 0);
  s.characters.push_back(rider);
  sim::RunOptions options;
  sim::RunRecord r;
  std::string error;
  assert_true(sim::run_scenario(s, options, &r, &error));
  for (int f = 0; f < 60; ++f)
    for (int l = 0; l < 2; ++l) {
      const sim::LimbFrame &lf = r.frames[(size_t)f][0].limbs[l];
      assert_int_equal(lf.surface_shift.x, 1092 * f);
      assert_int_equal(lf.surface_shift.z, 0);
      assert_int_equal(lf.fk.x - r.frames[0][0].limbs[l].fk.x, 1092 * f);  // carried with it
    }
  print_message("rider on a 1 m/s platform: skate %.3f mm\n", 1000 * sim::summarize(s, r)[0].skate);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_sole_on_flat_ground),
      cmocka_unit_test(test_sole_on_a_ramp),
      cmocka_unit_test(test_pop_is_the_ankle_speed_beyond_the_animation),
      cmocka_unit_test(test_skate_is_drift_over_the_moving_surface),
      cmocka_unit_test(test_stretch_counts_unreached_solved_legs),
      cmocka_unit_test(test_check_holds_each_bound),
      cmocka_unit_test(test_mec_sinks_the_heel_on_a_20_degree_slope),
      cmocka_unit_test(test_a_platform_moves_under_its_rider),
      cmocka_unit_test(test_body_tilt_against_a_plane),
      cmocka_unit_test(test_body_tilt_needs_three_limbs_on_ground),
      cmocka_unit_test(test_check_holds_the_body),
      cmocka_unit_test(test_a_quadruped_aligns_its_body_on_a_ramp),
      cmocka_unit_test(test_a_climber_tilts_with_a_leaning_wall),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

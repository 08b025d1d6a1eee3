// mfp-sim's scenario files (tools/mfp-sim/SCENARIO_FORMAT.md): a full file
// loads into exactly the sim::Scenario its numbers say, omitted values keep
// their defaults, every kind of bad file is refused with a message naming
// its JSON path, mangled files never crash, and every examples/*.json loads.
//
// The loader is one translation unit of tools/mfp-sim, included here so that
// the test needs nothing but the static library.
// The loader and the C++ headers first: cmocka.h defines a fail() macro that
// would break <ios> (basic_ios::fail) and the loader.
#include "../tools/mfp-sim/scenario_json.cpp"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "temporary_folder.hpp"

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
// This cmocka.h (1.1.x) has no extern "C" guard of its own.
extern "C" {
#include <cmocka.h>
}

using sim::Scenario;

namespace {

// Fixed point of a JSON number, as the loader must compute it.
mfp_fixed fx(double v) { return mfp_fixed_from_double(v); }

bool vec_eq(mfp_vec3 a, mfp_vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

void assert_vec(mfp_vec3 a, double x, double y, double z) {
  if (!vec_eq(a, {fx(x), fx(y), fx(z)})) {
    print_error("got (%d, %d, %d), want (%d, %d, %d)\n", a.x, a.y, a.z, fx(x), fx(y), fx(z));
    fail();
  }
}

void assert_limb(const mfp_limb_def &got, const mfp_limb_def &want) {
  if (memcmp(&got, &want, sizeof got) != 0) {
    const int32_t *g = (const int32_t *)&got, *w = (const int32_t *)&want;
    for (size_t i = 0; i < sizeof got / 4; ++i)
      if (g[i] != w[i]) print_error("limb def word %zu: got %d, want %d\n", i, g[i], w[i]);
    fail();
  }
}

// Loading text must fail with a message that starts with "path: " and
// contains `words`.
void expect_error_at(const std::string &text, const std::string &path, const char *words, int line) {
  Scenario s;
  s.name = "untouched";
  std::string error;
  const bool ok = sim::load_scenario_json(text, &s, &error);
  const bool path_ok = error.compare(0, path.size() + 2, path + ": ") == 0;
  const bool words_ok = error.find(words) != std::string::npos;
  if (ok || !path_ok || !words_ok) {
    print_error("line %d: want \"%s: ...%s...\", got %s \"%s\"\n", line, path.c_str(), words, ok ? "success" : "error",
                error.c_str());
    fail();
  }
  assert_string_equal(s.name.c_str(), "untouched");  // nothing half-changed
}
#define EXPECT_ERROR(text, path, words) expect_error_at(text, path, words, __LINE__)

Scenario load_ok(const std::string &text) {
  Scenario s;
  std::string error;
  if (!sim::load_scenario_json(text, &s, &error)) {
    print_error("unexpected error: %s\n", error.c_str());
    fail();
  }
  return s;
}

// A minimal valid scenario with `extra` inserted into its one character and
// `top` at the top level.
std::string with(const std::string &character, const std::string &top = "") {
  return "{\"frames\": 100" + (top.empty() ? std::string() : ", " + top) + ", \"characters\": [{" + character + "}]}";
}

// What the loader accepts, mfp accepts: every shape goes into a reference
// ground and every character is created, through the C API.
int32_t no_rays(const mfp_ray *, mfp_hit *, int32_t, void *) { return 0; }

void assert_accepted_by_mfp(const Scenario &s) {
  mfp_ground *g = nullptr;
  assert_int_equal(mfp_ground_create(nullptr, &g), MFP_OK);
  for (size_t i = 0; i < s.ground.size(); ++i) {
    const sim::Shape &sh = s.ground[i];
    mfp_status st = MFP_OK;
    switch (sh.kind) {
      case sim::ShapeKind::kPlane: st = mfp_ground_add_plane(g, sh.point, sh.vector, sh.layer); break;
      case sim::ShapeKind::kBox: st = mfp_ground_add_box(g, sh.point, sh.vector, sh.rotation, sh.layer); break;
      case sim::ShapeKind::kHeightfield:
        st = mfp_ground_add_heightfield(g, sh.point, sh.cell, sh.columns, sh.rows, sh.heights.data(), sh.layer);
        break;
      case sim::ShapeKind::kMesh:
        st = mfp_ground_add_triangles(g, sh.vertices.data(), (int32_t)sh.vertices.size(), sh.indices.data(),
                                      (int32_t)sh.indices.size(), sh.layer);
        break;
    }
    if (st != MFP_OK) print_error("ground[%zu]: %s\n", i, mfp_status_name(st));
    assert_int_equal(st, MFP_OK);
  }
  mfp_ground_destroy(g);
  mfp_context_def cd;
  mfp_context_def_default(&cd);
  cd.raycast = no_rays;
  mfp_context *ctx = nullptr;
  assert_int_equal(mfp_context_create(&cd, &ctx), MFP_OK);
  for (size_t i = 0; i < s.characters.size(); ++i) {
    const sim::CharacterSpec &c = s.characters[i];
    mfp_character_def def;
    mfp_character_def_default(&def);
    def.layer_mask = c.layer_mask;
    def.pelvis = &c.pelvis;
    def.limb_count = (int32_t)c.limbs.size();
    def.limbs = c.limbs.data();
    mfp_character *ch = nullptr;
    const mfp_status st = mfp_character_create(ctx, &def, &ch);
    if (st != MFP_OK) print_error("characters[%zu]: %s\n", i, mfp_status_name(st));
    assert_int_equal(st, MFP_OK);
    for (const sim::Event &e : c.events) {
      if (e.kind != sim::EventKind::kSetUp) continue;
      for (const mfp_limb_def &l : c.limbs) {
        mfp_limb_def d = l;
        d.up = e.up;
        assert_int_equal(mfp_set_limb_def(ch, &d), MFP_OK);
      }
    }
  }
  mfp_context_destroy(ctx);
}

const char kFull[] = R"({
  "name": "full",
  "description": "every feature of the format",
  "dt": 0.02,
  "duration": 2,
  "ground": [
    {"plane": {"point": [0, -0.5, 0], "normal": [0, 2, 0]}, "layer": 3},
    {"box": {"center": [1, 2, 3], "half_extents": [0.5, 0.25, 1.5], "rotation": {"axis": [0, 2, 0], "degrees": 90}}},
    {"box": {"center": [-1, 0, 0], "half_extents": [1, 1, 1], "rotation": {"quaternion": [0, 0, 0.6, 0.8]}}, "layer": 31},
    {"heightfield": {"origin": [-2, 0.1, -3], "cell_size": 0.5, "columns": 3, "rows": 2,
                     "heights": [[0, 0.1, 0.2], [0.3, 0.4, 0.5]]}},
    {"heightfield": {"origin": [0, 0, 0], "cell_size": 1, "columns": 2, "rows": 2, "heights": [1, 2, 3, 4]}},
    {"mesh": {"vertices": [[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]], "indices": [0, 1, 2, 0, 2, 3]}},
    {"mesh": {"vertices": [[0, 1, 0], [1, 1, 0], [1, 1, 1]], "indices": [[0, 1, 2]]}, "layer": 2}
  ],
  "characters": [
    {
      "name": "hero",
      "rig": {"hip_height": 0.8, "knee_height": 0.4, "hip_width": 0.1, "body_length": 0.5, "ankle_drop": 0.01},
      "gait": {"kind": "run", "start": [1.5, 0, -2], "heading": 30, "speed": 2.5, "period": 0.7, "lift": 0.2,
               "slide": 0.1, "turn_rate": -15},
      "layer_mask": [0, 3],
      "pelvis": {"adjust_vertically": true, "damp": 1, "max_leg_length": 0.85, "min_leg_length": 0.3,
                 "adjust_speed": 0.5},
      "limb_defaults": {"foot_height": 0.08, "auto_extra_ray_distance": true, "extra_ray_distance_max": 0.4},
      "limbs": [
        {"limb": "right_foot", "foot_length": 0.25, "plant_foot": false, "up": [0, 0, 2], "forward": [1, 0, 0],
         "ik_hint_offset": [0, 0, 0.3], "disable_plant_distance": 0.4, "disable_plant_angle": 45,
         "foot_offset_distance": 0.6, "foot_half_width": 0.06, "foot_rotation_limit": 30, "transition_time": 0.1,
         "extra_ray_distance": 0.05, "foot_ground_threshold": 0.2, "extra_ray_distance_min": 0.1, "debug_rays": 1,
         "solve_leg": true, "leg_soften": 0.5},
        {"limb": "left_foot"}
      ],
      "events": [
        {"time": 1.5, "kind": "set_up", "up": [1, 1, 0]},
        {"frame": 10, "kind": "disable_plant", "limb": "left_foot", "speed": 2},
        {"time": 0.5, "kind": "pelvis_off"},
        {"frame": 10, "kind": "set_active", "limb": "right_foot", "active": false},
        {"time": 0.51, "kind": "enable_plant"},
        {"frame": 99, "kind": "pelvis_on"}
      ]
    },
    {"name": "quad", "gait": {"kind": "quadruped_walk"}, "layer_mask": 5},
    {"name": "row", "gait": {"kind": "idle", "start": [0, 0, 1]}, "repeat": {"count": 3, "offset": [0.5, 0, -0.25]}}
  ],
  "segments": [
    {"name": "first", "character": "hero", "from": 0.1, "to": 1.0},
    {"character": 4, "from": 0.5, "expect_fk": true},
    {"character": "row 2", "to": 0.2}
  ]
}
)";

// ------------------------------------------------------------- valid files

void test_full_round_trip(void **state) {
  (void)state;
  const Scenario s = load_ok(kFull);
  assert_string_equal(s.name.c_str(), "full");
  assert_int_equal(s.dt, 1311);  // 0.02 * 65536 = 1310.72
  // 2 s = 131072 in Q16; / 1311 = 99.98 -> 100 frames.
  assert_int_equal(s.frames, 100);

  assert_int_equal(s.ground.size(), 7);
  const sim::Shape &plane = s.ground[0];
  assert_true(plane.kind == sim::ShapeKind::kPlane);
  assert_int_equal(plane.layer, 3);
  assert_vec(plane.point, 0, -0.5, 0);
  assert_vec(plane.vector, 0, 2, 0);

  const sim::Shape &box = s.ground[1];
  assert_true(box.kind == sim::ShapeKind::kBox);
  assert_int_equal(box.layer, 0);
  assert_vec(box.point, 1, 2, 3);
  assert_vec(box.vector, 0.5, 0.25, 1.5);
  // 90 degrees about +y: (0, sin 45, 0, cos 45), 0.7071068 * 65536 = 46340.95.
  assert_int_equal(box.rotation.x, 0);
  assert_int_equal(box.rotation.y, 46341);
  assert_int_equal(box.rotation.z, 0);
  assert_int_equal(box.rotation.w, 46341);
  const sim::Shape &box2 = s.ground[2];
  assert_int_equal(box2.layer, 31);
  assert_int_equal(box2.rotation.x, 0);
  assert_int_equal(box2.rotation.y, 0);
  assert_int_equal(box2.rotation.z, fx(0.6));
  assert_int_equal(box2.rotation.w, fx(0.8));

  const sim::Shape &hf = s.ground[3];
  assert_true(hf.kind == sim::ShapeKind::kHeightfield);
  assert_vec(hf.point, -2, 0.1, -3);
  assert_int_equal(hf.cell, fx(0.5));
  assert_int_equal(hf.columns, 3);
  assert_int_equal(hf.rows, 2);
  const double heights[6] = {0, 0.1, 0.2, 0.3, 0.4, 0.5};
  assert_int_equal(hf.heights.size(), 6);
  for (int i = 0; i < 6; ++i) assert_int_equal(hf.heights[i], fx(heights[i]));
  const sim::Shape &flat = s.ground[4];
  assert_int_equal(flat.heights.size(), 4);
  for (int i = 0; i < 4; ++i) assert_int_equal(flat.heights[i], (i + 1) * MFP_FIXED_ONE);

  const sim::Shape &mesh = s.ground[5];
  assert_true(mesh.kind == sim::ShapeKind::kMesh);
  assert_int_equal(mesh.vertices.size(), 4);
  assert_vec(mesh.vertices[2], 1, 0, 1);
  const int32_t indices[6] = {0, 1, 2, 0, 2, 3};
  assert_int_equal(mesh.indices.size(), 6);
  for (int i = 0; i < 6; ++i) assert_int_equal(mesh.indices[i], indices[i]);
  const sim::Shape &mesh2 = s.ground[6];
  assert_int_equal(mesh2.layer, 2);
  assert_int_equal(mesh2.indices.size(), 3);
  assert_int_equal(mesh2.indices[2], 2);

  // hero, quad, then "row" three times.
  assert_int_equal(s.characters.size(), 5);
  const sim::CharacterSpec &hero = s.characters[0];
  assert_string_equal(hero.name.c_str(), "hero");
  assert_int_equal(hero.rig.hip_height, fx(0.8));
  assert_int_equal(hero.rig.knee_height, fx(0.4));
  assert_int_equal(hero.rig.hip_width, fx(0.1));
  assert_int_equal(hero.rig.body_length, fx(0.5));
  assert_int_equal(hero.rig.ankle_drop, 655);  // 0.01 * 65536 = 655.36
  assert_true(hero.gait.kind == sim::GaitKind::kRun);
  assert_vec(hero.gait.start, 1.5, 0, -2);
  assert_int_equal(hero.gait.heading, 30 * MFP_FIXED_ONE);
  assert_int_equal(hero.gait.speed, fx(2.5));
  assert_int_equal(hero.gait.period, 45875);  // 0.7 * 65536 = 45875.2
  assert_int_equal(hero.gait.lift, fx(0.2));
  assert_int_equal(hero.gait.slide, fx(0.1));
  assert_int_equal(hero.gait.turn_rate, -15 * MFP_FIXED_ONE);
  assert_int_equal(hero.layer_mask, 9u);  // layers 0 and 3
  assert_int_equal(hero.pelvis.struct_size, sizeof(mfp_pelvis_def));
  assert_int_equal(hero.pelvis.adjust_vertically, 1);
  assert_int_equal(hero.pelvis.damp, 1);
  assert_int_equal(hero.pelvis.max_leg_length, 55706);  // 55705.6
  assert_int_equal(hero.pelvis.min_leg_length, fx(0.3));
  assert_int_equal(hero.pelvis.adjust_speed, fx(0.5));

  // limb_defaults apply to both, then each entry's own fields; order kept.
  assert_int_equal(hero.limbs.size(), 2);
  mfp_limb_def right;
  mfp_limb_def_default(&right, MFP_LIMB_RIGHT_FOOT);
  right.foot_height = fx(0.08);
  right.auto_extra_ray_distance = 1;
  right.extra_ray_distance_max = fx(0.4);
  right.foot_length = fx(0.25);
  right.plant_foot = 0;
  right.up = {0, 0, 2 * MFP_FIXED_ONE};
  right.forward = {MFP_FIXED_ONE, 0, 0};
  right.ik_hint_offset = {0, 0, fx(0.3)};
  right.disable_plant_distance = fx(0.4);
  right.disable_plant_angle = 45 * MFP_FIXED_ONE;
  right.foot_offset_distance = fx(0.6);
  right.foot_half_width = fx(0.06);
  right.foot_rotation_limit = 30 * MFP_FIXED_ONE;
  right.transition_time = fx(0.1);
  right.extra_ray_distance = fx(0.05);
  right.foot_ground_threshold = fx(0.2);
  right.extra_ray_distance_min = fx(0.1);
  right.debug_rays = 1;
  right.solve_leg = 1;
  right.leg_soften = MFP_FIXED_ONE / 2;
  assert_limb(hero.limbs[0], right);
  mfp_limb_def left;
  mfp_limb_def_default(&left, MFP_LIMB_LEFT_FOOT);
  left.foot_height = fx(0.08);
  left.auto_extra_ray_distance = 1;
  left.extra_ray_distance_max = fx(0.4);
  assert_limb(hero.limbs[1], left);

  // Events sorted by frame (stably). Times: Q16 seconds / dt, rounded:
  // 0.5 s = 32768 -> 24.99 -> 25; 0.51 s = 33423 -> 25.49 -> 25; 1.5 s -> 75.
  assert_int_equal(hero.events.size(), 6);
  const sim::Event *e = hero.events.data();
  assert_true(e[0].kind == sim::EventKind::kDisablePlant);
  assert_int_equal(e[0].frame, 10);
  assert_int_equal(e[0].limb, MFP_LIMB_LEFT_FOOT);
  assert_int_equal(e[0].speed, 2 * MFP_FIXED_ONE);
  assert_true(e[1].kind == sim::EventKind::kSetActive);
  assert_int_equal(e[1].frame, 10);
  assert_int_equal(e[1].limb, MFP_LIMB_RIGHT_FOOT);
  assert_int_equal(e[1].active, 0);
  assert_true(e[2].kind == sim::EventKind::kPelvisOff);
  assert_int_equal(e[2].frame, 25);
  assert_true(e[3].kind == sim::EventKind::kEnablePlant);
  assert_int_equal(e[3].frame, 25);
  assert_int_equal(e[3].limb, -1);
  assert_int_equal(e[3].speed, MFP_FIXED_ONE);
  assert_true(e[4].kind == sim::EventKind::kSetUp);
  assert_int_equal(e[4].frame, 75);
  assert_int_equal(e[4].limb, -1);
  assert_vec(e[4].up, 1, 1, 0);
  assert_true(e[5].kind == sim::EventKind::kPelvisOn);
  assert_int_equal(e[5].frame, 99);

  const sim::CharacterSpec &quad = s.characters[1];
  assert_true(quad.gait.kind == sim::GaitKind::kQuadrupedWalk);
  assert_int_equal(quad.layer_mask, 5u);
  assert_int_equal(quad.limbs.size(), 4);
  for (int l = 0; l < 4; ++l) assert_int_equal(quad.limbs[l].limb, l);

  for (int k = 0; k < 3; ++k) {
    const sim::CharacterSpec &row = s.characters[2 + k];
    assert_string_equal(row.name.c_str(), ("row " + std::to_string(k)).c_str());
    assert_true(row.gait.kind == sim::GaitKind::kIdle);
    assert_vec(row.gait.start, 0.5 * k, 0, 1 - 0.25 * k);
  }

  assert_int_equal(s.segments.size(), 3);
  assert_string_equal(s.segments[0].name.c_str(), "first");
  assert_int_equal(s.segments[0].character, 0);
  assert_int_equal(s.segments[0].first_frame, 5);  // 0.1 s = 6554 -> 4.999
  assert_int_equal(s.segments[0].end_frame, 50);
  assert_false(s.segments[0].expect_fk);
  assert_string_equal(s.segments[1].name.c_str(), "row 2");  // the character's name
  assert_int_equal(s.segments[1].character, 4);
  assert_int_equal(s.segments[1].first_frame, 25);
  assert_int_equal(s.segments[1].end_frame, 100);  // to: the end of the run
  assert_true(s.segments[1].expect_fk);
  assert_int_equal(s.segments[2].character, 4);
  assert_int_equal(s.segments[2].first_frame, 0);
  assert_int_equal(s.segments[2].end_frame, 10);  // 0.2 s = 13107 -> 9.998
  assert_accepted_by_mfp(s);
}

void test_defaults(void **state) {
  (void)state;
  const Scenario s = load_ok(R"({"frames": 10, "characters": [{}]})");
  const Scenario d;
  assert_string_equal(s.name.c_str(), "");
  assert_int_equal(s.dt, d.dt);
  assert_int_equal(s.frames, 10);
  assert_true(s.ground.empty());
  assert_true(s.segments.empty());
  assert_int_equal(s.characters.size(), 1);
  const sim::CharacterSpec &c = s.characters[0];
  assert_string_equal(c.name.c_str(), "character 0");
  const sim::Rig rig;
  assert_int_equal(c.rig.hip_height, rig.hip_height);
  assert_int_equal(c.rig.knee_height, rig.knee_height);
  assert_int_equal(c.rig.hip_width, rig.hip_width);
  assert_int_equal(c.rig.body_length, rig.body_length);
  assert_int_equal(c.rig.ankle_drop, rig.ankle_drop);
  const sim::Gait gait;
  assert_true(c.gait.kind == gait.kind);
  assert_true(vec_eq(c.gait.start, gait.start));
  assert_int_equal(c.gait.heading, gait.heading);
  assert_int_equal(c.gait.speed, gait.speed);
  assert_int_equal(c.gait.period, gait.period);
  assert_int_equal(c.gait.lift, gait.lift);
  assert_int_equal(c.gait.slide, gait.slide);
  assert_int_equal(c.gait.turn_rate, gait.turn_rate);
  assert_int_equal(c.layer_mask, 0xFFFFFFFFu);
  mfp_pelvis_def pelvis;
  mfp_pelvis_def_default(&pelvis);
  assert_memory_equal(&c.pelvis, &pelvis, sizeof pelvis);
  assert_int_equal(c.limbs.size(), 2);
  for (int l = 0; l < 2; ++l) {
    mfp_limb_def want;
    mfp_limb_def_default(&want, l);
    assert_limb(c.limbs[l], want);
  }
  assert_true(c.events.empty());

  // Four limbs for the four-legged gaits, two for the rest.
  const char *kinds[] = {"walk", "run", "idle", "turn", "quadruped_walk", "climb"};
  for (const char *k : kinds) {
    const Scenario q = load_ok(with(std::string("\"gait\": {\"kind\": \"") + k + "\"}"));
    const bool four = strcmp(k, "quadruped_walk") == 0 || strcmp(k, "climb") == 0;
    assert_int_equal(q.characters[0].limbs.size(), four ? 4 : 2);
  }
  // limb_defaults reach the default limbs too; names count expanded copies.
  const Scenario u = load_ok(R"({"frames": 10, "characters": [
      {"repeat": {"count": 2}},
      {"gait": {"kind": "climb"}, "limb_defaults": {"up": [-1, 0, 0]}}]})");
  assert_int_equal(u.characters.size(), 3);
  assert_string_equal(u.characters[1].name.c_str(), "character 1");
  assert_string_equal(u.characters[2].name.c_str(), "character 2");
  for (const mfp_limb_def &l : u.characters[2].limbs) assert_vec(l.up, -1, 0, 0);
  // duration instead of frames; dt's default is 1/60 s (1092 in Q16):
  // 10 s = 655360 / 1092 = 600.15 -> 600. Comments are allowed.
  const Scenario t = load_ok("// a comment\n{\"duration\": 10, /* here too */ \"characters\": [{}]}");
  assert_int_equal(t.frames, 600);
  // Integral floats count as integers, 0/1 as flags.
  const Scenario f = load_ok(with(R"("limbs": [{"limb": "left_hand", "plant_foot": 0}])", R"("dt": 1)"));
  assert_int_equal(f.dt, MFP_FIXED_ONE);
  assert_int_equal(f.characters[0].limbs[0].limb, MFP_LIMB_LEFT_HAND);
  assert_int_equal(f.characters[0].limbs[0].plant_foot, 0);
  assert_int_equal(load_ok(R"({"frames": 5.0, "characters": [{"layer_mask": 4294967295}]})").frames, 5);
}

// ------------------------------------------------------------- bad files

void test_bad_json(void **state) {
  (void)state;
  // The offending byte's line and column.
  EXPECT_ERROR("{\n  \"frames\": 10,\n  \"characters\": [}\n}", "invalid JSON at line 3, column 18", "syntax error");
  EXPECT_ERROR("{\"frames\": 10", "invalid JSON at line 1, column 14", "end of input");
  EXPECT_ERROR("", "invalid JSON at line 1, column 1", "end of input");
  EXPECT_ERROR("{\"frames\": 10, \"characters\": [{}]}\n\nx", "invalid JSON at line 3, column 1", "end of input");
  EXPECT_ERROR("{\"frames\": tru}", "invalid JSON at line 1, column 15", "invalid literal");
  EXPECT_ERROR("{\"frames\": 10 \"characters\": []}", "invalid JSON at line 1, column 26",
               "unexpected string literal; expected '}'");  // nlohmann reports the end of the token
  EXPECT_ERROR("{\n\"name\": \"\xff\"}", "invalid JSON at line 2, column 10", "ill-formed UTF-8");
  EXPECT_ERROR("{\"frames\": 1e999}", "invalid JSON at line 1, column 16", "number overflow parsing '1e999'");
  // Not a scenario object at all.
  EXPECT_ERROR("[1, 2]", "$", "must be an object");
  EXPECT_ERROR("42", "$", "must be an object");
  // A duplicate key would silently win in nlohmann's DOM: refused, with its path.
  EXPECT_ERROR(R"({"frames": 10, "characters": [{"name": "a", "name": "b"}]})", "$.characters[0].name",
               "duplicate key");
  EXPECT_ERROR(R"({"frames": 10, "frames": 11, "characters": [{}]})", "$.frames", "duplicate key");
  // Absurd nesting stops early.
  std::string deep = "{\"ground\": ";
  for (int i = 0; i < 100; ++i) deep += "[";
  std::string deep_path = "$.ground";  // the object and 63 arrays in it are allowed: the 64th is not
  for (int i = 0; i < 63; ++i) deep_path += "[0]";
  EXPECT_ERROR(deep, deep_path, "nested deeper than 64 levels");
}

void test_unknown_keys(void **state) {
  (void)state;
  EXPECT_ERROR(R"({"framez": 10, "characters": [{}]})", "$.framez", "unknown key");
  EXPECT_ERROR(with(R"("gait": {"sped": 1})"), "$.characters[0].gait.sped", "unknown key");
  EXPECT_ERROR(with(R"("rig": {"hip": 1})"), "$.characters[0].rig.hip", "unknown key");
  EXPECT_ERROR(with(R"("pelvis": {"adjust": true})"), "$.characters[0].pelvis.adjust", "unknown key");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot"}, {"limb": "right_foot", "foot_lenght": 0.2}])"),
               "$.characters[0].limbs[1].foot_lenght", "unknown key");
  EXPECT_ERROR(with(R"("limb_defaults": {"limb": "left_foot"})"), "$.characters[0].limb_defaults.limb",
               "unknown key");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "struct_size": 4}])"),
               "$.characters[0].limbs[0].struct_size", "unknown key");
  EXPECT_ERROR(with(R"("events": [{"frame": 1, "kind": "pelvis_on", "when": 2}])"),
               "$.characters[0].events[0].when", "unknown key");
  EXPECT_ERROR(with(R"("repeat": {"count": 2, "step": [1, 0, 0]})"), "$.characters[0].repeat.step", "unknown key");
  EXPECT_ERROR(with("", R"("ground": [{"box": {"centre": [0, 0, 0], "half_extents": [1, 1, 1]}}])"),
               "$.ground[0].box.centre", "unknown key");
  EXPECT_ERROR(with("", R"("ground": [{"plane": {"point": [0, 0, 0], "normal": [0, 1, 0]}, "layers": 1}])"),
               "$.ground[0].layers", "unknown key");
  EXPECT_ERROR(with("", R"("ground": [{"box": {"center": [0, 0, 0], "half_extents": [1, 1, 1],
                                        "rotation": {"axis": [0, 1, 0], "angle": 3}}}])"),
               "$.ground[0].box.rotation.angle", "unknown key");
  EXPECT_ERROR(with("", R"("segments": [{"character": 0, "until": 1}])"), "$.segments[0].until", "unknown key");
  // Keys that are not identifiers are quoted in the path.
  EXPECT_ERROR(with(R"("odd key": 1)"), "$.characters[0][\"odd key\"]", "unknown key");
  // An event key that its kind does not use.
  EXPECT_ERROR(with(R"("events": [{"frame": 1, "kind": "pelvis_on", "limb": "left_foot"}])"),
               "$.characters[0].events[0].limb", "not used by pelvis_on");
  EXPECT_ERROR(with(R"("events": [{"frame": 1, "kind": "set_active", "limb": "left_foot", "active": 1, "speed": 1}])"),
               "$.characters[0].events[0].speed", "not used by set_active");
}

void test_wrong_types(void **state) {
  (void)state;
  EXPECT_ERROR(R"({"dt": "fast", "frames": 10, "characters": [{}]})", "$.dt", "must be a number");
  EXPECT_ERROR(R"({"frames": 2.5, "characters": [{}]})", "$.frames", "must be an integer");
  EXPECT_ERROR(R"({"frames": "10", "characters": [{}]})", "$.frames", "must be an integer");
  EXPECT_ERROR(R"({"frames": 10, "characters": {}})", "$.characters", "must be an array");
  EXPECT_ERROR(R"({"frames": 10, "name": 3, "characters": [{}]})", "$.name", "must be a string");
  EXPECT_ERROR(R"({"frames": 10, "characters": [3]})", "$.characters[0]", "must be an object");
  EXPECT_ERROR(with(R"("gait": {"kind": 3})"), "$.characters[0].gait.kind", "must be a string");
  EXPECT_ERROR(with(R"("gait": {"kind": "hop"})"), "$.characters[0].gait.kind", "unknown value \"hop\"");
  EXPECT_ERROR(with(R"("gait": {"start": [1, 2]})"), "$.characters[0].gait.start", "array of 3 numbers");
  EXPECT_ERROR(with(R"("gait": {"start": [1, "2", 3]})"), "$.characters[0].gait.start[1]", "must be a number");
  EXPECT_ERROR(with(R"("gait": {"speed": null})"), "$.characters[0].gait.speed", "must be a number");
  EXPECT_ERROR(with(R"("gait": [])"), "$.characters[0].gait", "must be an object");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "plant_foot": "yes"}])"),
               "$.characters[0].limbs[0].plant_foot", "true or false");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "debug_rays": 2}])"), "$.characters[0].limbs[0].debug_rays",
               "true or false");
  EXPECT_ERROR(with(R"("limbs": [{"limb": 0}])"), "$.characters[0].limbs[0].limb", "must be a string");
  EXPECT_ERROR(with(R"("limbs": [["left_foot"]])"), "$.characters[0].limbs[0]", "must be an object");
  EXPECT_ERROR(with(R"("limbs": {"limb": "left_foot"})"), "$.characters[0].limbs", "must be an array");
  EXPECT_ERROR(with(R"("layer_mask": "all")"), "$.characters[0].layer_mask", "must be an integer");
  EXPECT_ERROR(with(R"("events": [{"frame": 1, "kind": "set_active", "active": "no"}])"),
               "$.characters[0].events[0].active", "true or false");
  EXPECT_ERROR(with(R"("events": [{"frame": 1, "kind": "wave"}])"), "$.characters[0].events[0].kind",
               "unknown value \"wave\"");
  EXPECT_ERROR(with("", R"("ground": [{"mesh": {"vertices": [[0, 0, 0]], "indices": [0, 0, "0"]}}])"),
               "$.ground[0].mesh.indices[2]", "must be an integer");
  EXPECT_ERROR(with("", R"("segments": [{"character": true}])"), "$.segments[0].character",
               "must be a character index or name");
  EXPECT_ERROR(with("", R"("segments": [{"expect_fk": "yes"}])"), "$.segments[0].expect_fk", "true or false");
}

void test_missing_values(void **state) {
  (void)state;
  EXPECT_ERROR(R"({"characters": [{}]})", "$.duration", "required value missing");
  EXPECT_ERROR(R"({"frames": 10})", "$.characters", "required value missing");
  EXPECT_ERROR(R"({"frames": 10, "duration": 1, "characters": [{}]})", "$", "either \"duration\" or \"frames\"");
  EXPECT_ERROR(with("", R"("ground": [{"plane": {"point": [0, 0, 0]}}])"), "$.ground[0].plane.normal",
               "required value missing");
  EXPECT_ERROR(with("", R"("ground": [{"box": {"center": [0, 0, 0]}}])"), "$.ground[0].box.half_extents",
               "required value missing");
  EXPECT_ERROR(with("", R"("ground": [{"box": {"center": [0, 0, 0], "half_extents": [1, 1, 1], "rotation": {"axis": [0, 1, 0]}}}])"),
               "$.ground[0].box.rotation.degrees", "required value missing");
  EXPECT_ERROR(with("", R"("ground": [{"heightfield": {"origin": [0, 0, 0], "cell_size": 1, "columns": 2, "rows": 2}}])"),
               "$.ground[0].heightfield.heights", "required value missing");
  EXPECT_ERROR(with("", R"("ground": [{"mesh": {"vertices": [[0, 0, 0]]}}])"), "$.ground[0].mesh.indices",
               "required value missing");
  EXPECT_ERROR(with("", R"("ground": [{"layer": 1}])"), "$.ground[0]", "exactly one of");
  EXPECT_ERROR(with("", R"("ground": [{"plane": {"point": [0, 0, 0], "normal": [0, 1, 0]}, "box": {}}])"),
               "$.ground[0]", "exactly one of");
  EXPECT_ERROR(with(R"("limbs": [{"foot_length": 0.2}])"), "$.characters[0].limbs[0].limb", "required value missing");
  EXPECT_ERROR(with(R"("events": [{"frame": 1}])"), "$.characters[0].events[0].kind", "required value missing");
  EXPECT_ERROR(with(R"("events": [{"kind": "pelvis_on"}])"), "$.characters[0].events[0].time",
               "required value missing");
  EXPECT_ERROR(with(R"("events": [{"kind": "pelvis_on", "time": 1, "frame": 1}])"), "$.characters[0].events[0]",
               "not both");
  EXPECT_ERROR(with(R"("events": [{"frame": 1, "kind": "set_up"}])"), "$.characters[0].events[0].up",
               "required value missing");
  EXPECT_ERROR(with(R"("events": [{"frame": 1, "kind": "set_active", "limb": "left_foot"}])"),
               "$.characters[0].events[0].active", "required value missing");
  EXPECT_ERROR(with(R"("repeat": {"offset": [1, 0, 0]})"), "$.characters[0].repeat.count", "required value missing");
}

void test_out_of_range(void **state) {
  (void)state;
  EXPECT_ERROR(R"({"duration": -1, "characters": [{}]})", "$.duration", "must be > 0");
  EXPECT_ERROR(R"({"duration": 0, "characters": [{}]})", "$.duration", "must be > 0");
  EXPECT_ERROR(R"({"duration": 0.001, "characters": [{}]})", "$.duration", "shorter than one step");
  EXPECT_ERROR(R"({"duration": 100000, "characters": [{}]})", "$.duration", "more than 1000000");
  EXPECT_ERROR(R"({"dt": 0, "frames": 10, "characters": [{}]})", "$.dt", "must be > 0");
  EXPECT_ERROR(R"({"dt": 0.000001, "frames": 10, "characters": [{}]})", "$.dt", "must be > 0");
  EXPECT_ERROR(R"({"dt": 1.5, "frames": 10, "characters": [{}]})", "$.dt", "must be <= 1");
  EXPECT_ERROR(R"({"dt": -0.01, "frames": 10, "characters": [{}]})", "$.dt", "must be > 0");
  EXPECT_ERROR(R"({"frames": 1000001, "characters": [{}]})", "$.frames", "must be <= 1000000");
  EXPECT_ERROR(R"({"frames": 0, "characters": [{}]})", "$.frames", "must be >= 1");
  EXPECT_ERROR(R"({"frames": 10, "characters": []})", "$.characters", "must not be empty");
  EXPECT_ERROR(with("", R"("ground": [{"plane": {"point": [0, 0, 0], "normal": [0, 1, 0]}, "layer": 32}])"),
               "$.ground[0].layer", "must be <= 31");
  EXPECT_ERROR(with("", R"("ground": [{"plane": {"point": [0, 0, 0], "normal": [0, 1, 0]}, "layer": -1}])"),
               "$.ground[0].layer", "must be >= 0");
  EXPECT_ERROR(with("", R"("ground": [{"plane": {"point": [0, 0, 0], "normal": [0, 0, 0]}}])"),
               "$.ground[0].plane.normal", "zero vector");
  EXPECT_ERROR(with("", R"("ground": [{"plane": {"point": [0, 20000, 0], "normal": [0, 1, 0]}}])"),
               "$.ground[0].plane.point[1]", "must be <= 16384");
  EXPECT_ERROR(with("", R"("ground": [{"plane": {"point": [0, 0, 0], "normal": [0, 1e6, 0]}}])"),
               "$.ground[0].plane.normal[1]", "out of the fixed-point range");
  EXPECT_ERROR(with("", R"("ground": [{"box": {"center": [0, 0, 0], "half_extents": [1, 0, 1]}}])"),
               "$.ground[0].box.half_extents[1]", "must be > 0");
  EXPECT_ERROR(with("", R"("ground": [{"box": {"center": [0, 0, 0], "half_extents": [1, 1, 1], "rotation": {"quaternion": [0, 0, 0, 2]}}}])"),
               "$.ground[0].box.rotation.quaternion", "unit quaternion");
  EXPECT_ERROR(with("", R"("ground": [{"box": {"center": [0, 0, 0], "half_extents": [1, 1, 1], "rotation": {"axis": [0, 0, 0], "degrees": 5}}}])"),
               "$.ground[0].box.rotation.axis", "zero vector");
  // Limb fields, with the ranges mfp documents.
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot"}, {"limb": "right_foot", "foot_length": -0.1}])"),
               "$.characters[0].limbs[1].foot_length", "must be > 0 (got -0.1)");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot"}, {"limb": "right_foot", "foot_height": -0.1}])"),
               "$.characters[0].limbs[1].foot_height", "must be >= 0");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "foot_offset_distance": 65}])"),
               "$.characters[0].limbs[0].foot_offset_distance", "must be <= 64");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "disable_plant_angle": 200}])"),
               "$.characters[0].limbs[0].disable_plant_angle", "must be <= 180");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "foot_rotation_limit": 90}])"),
               "$.characters[0].limbs[0].foot_rotation_limit", "must be <= 89");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "leg_soften": 2}])"), "$.characters[0].limbs[0].leg_soften",
               "must be <= 1");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "up": [0, 0, 0]}])"), "$.characters[0].limbs[0].up",
               "zero vector");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "ik_hint_offset": [0, 0, 100]}])"),
               "$.characters[0].limbs[0].ik_hint_offset[2]", "must be <= 64");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "extra_ray_distance_min": 3}])"), "$.characters[0].limbs[0]",
               "extra_ray_distance_min (3) must be <= extra_ray_distance_max (2)");
  EXPECT_ERROR(with(R"("limb_defaults": {"extra_ray_distance_max": 0.1, "extra_ray_distance_min": 0.2})"),
               "$.characters[0].limb_defaults", "extra_ray_distance_min");
  EXPECT_ERROR(with(R"("limb_defaults": {"transition_time": -1})"), "$.characters[0].limb_defaults.transition_time",
               "must be >= 0");
  // Pelvis, rig, gait.
  EXPECT_ERROR(with(R"("pelvis": {"max_leg_length": 0})"), "$.characters[0].pelvis.max_leg_length", "must be > 0");
  EXPECT_ERROR(with(R"("pelvis": {"min_leg_length": 1.5})"), "$.characters[0].pelvis.min_leg_length",
               "must be <= max_leg_length");
  EXPECT_ERROR(with(R"("pelvis": {"adjust_speed": -1})"), "$.characters[0].pelvis.adjust_speed", "must be >= 0");
  EXPECT_ERROR(with(R"("rig": {"knee_height": 1})"), "$.characters[0].rig.knee_height", "must be below hip_height");
  EXPECT_ERROR(with(R"("rig": {"hip_height": 0})"), "$.characters[0].rig.hip_height", "must be > 0");
  EXPECT_ERROR(with(R"("rig": {"hip_width": -0.1})"), "$.characters[0].rig.hip_width", "must be >= 0");
  EXPECT_ERROR(with(R"("gait": {"period": 0})"), "$.characters[0].gait.period", "must be > 0");
  EXPECT_ERROR(with(R"("gait": {"speed": -1})"), "$.characters[0].gait.speed", "must be >= 0");
  EXPECT_ERROR(with(R"("gait": {"slide": 1.5})"), "$.characters[0].gait.slide", "must be <= 1");
  EXPECT_ERROR(with(R"("gait": {"start": [0, 0, -17000]})"), "$.characters[0].gait.start[2]", "must be >= -16384");
  EXPECT_ERROR(with(R"("gait": {"heading": 40000})"), "$.characters[0].gait.heading", "fixed-point range");
  EXPECT_ERROR(with(R"("layer_mask": 4294967296)"), "$.characters[0].layer_mask", "must be <= 4294967295");
  EXPECT_ERROR(with(R"("layer_mask": -1)"), "$.characters[0].layer_mask", "must be >= 0");
  EXPECT_ERROR(with(R"("layer_mask": [0, 40])"), "$.characters[0].layer_mask[1]", "must be <= 31");
  EXPECT_ERROR(with(R"("repeat": {"count": 0})"), "$.characters[0].repeat.count", "must be >= 1");
  EXPECT_ERROR(with(R"("repeat": {"count": 10001})"), "$.characters[0].repeat.count", "must be <= 10000");
  EXPECT_ERROR(with(R"("gait": {"start": [16000, 0, 0]}, "repeat": {"count": 100, "offset": [50, 0, 0]})"),
               "$.characters[0].repeat", "beyond +-16384 m");
  // Events: times and frames within the run, limbs the character has.
  EXPECT_ERROR(with(R"("events": [{"frame": 100, "kind": "pelvis_on"}])"), "$.characters[0].events[0]",
               "after the end of the run (100 frames)");
  EXPECT_ERROR(with(R"("events": [{"frame": -1, "kind": "pelvis_on"}])"), "$.characters[0].events[0].frame",
               "must be >= 0");
  EXPECT_ERROR(with(R"("events": [{"time": -0.5, "kind": "pelvis_on"}])"), "$.characters[0].events[0].time",
               "must be >= 0");
  EXPECT_ERROR(with(R"("events": [{"time": 1e300, "kind": "pelvis_on"}])"), "$.characters[0].events[0].time",
               "must be <= 10000000");
  EXPECT_ERROR(with(R"("events": [{"frame": 0, "kind": "enable_plant", "speed": -1}])"),
               "$.characters[0].events[0].speed", "must be >= 0");
  EXPECT_ERROR(with(R"("events": [{"frame": 0, "kind": "set_up", "up": [0, 0, 0]}])"), "$.characters[0].events[0].up",
               "zero vector");
  EXPECT_ERROR(with(R"("events": [{"frame": 0, "kind": "enable_plant", "limb": "left_hand"}])"),
               "$.characters[0].events[0].limb", "the character has no left_hand");
  EXPECT_ERROR(with(R"("events": [{"frame": 0, "kind": "enable_plant", "limb": "tail"}])"),
               "$.characters[0].events[0].limb", "unknown value \"tail\"");
}

void test_heightfield(void **state) {
  (void)state;
  auto hf = [](const char *fields) {
    return with("", std::string("\"ground\": [{\"heightfield\": {\"origin\": [0, 0, 0], \"cell_size\": 0.5, ") +
                        fields + "}}]");
  };
  EXPECT_ERROR(hf(R"("columns": 3, "rows": 2, "heights": [0, 0, 0, 0, 0])"), "$.ground[0].heightfield.heights",
               "has 5 values, but columns * rows = 3 * 2 = 6");
  EXPECT_ERROR(hf(R"("columns": 2, "rows": 3, "heights": [[0, 0], [0, 0]])"), "$.ground[0].heightfield.heights",
               "has 2 rows, but rows = 3");
  EXPECT_ERROR(hf(R"("columns": 2, "rows": 2, "heights": [[0, 0], [0, 0, 0]])"),
               "$.ground[0].heightfield.heights[1]", "has 3 values, but columns = 2");
  EXPECT_ERROR(hf(R"("columns": 2, "rows": 2, "heights": [[0, 0], 1])"), "$.ground[0].heightfield.heights[1]",
               "must be an array");
  EXPECT_ERROR(hf(R"("columns": 2, "rows": 2, "heights": [0, 0, "x", 0])"), "$.ground[0].heightfield.heights[2]",
               "must be a number");
  EXPECT_ERROR(hf(R"("columns": 2, "rows": 2, "heights": [[0, 0], [0, "x"]])"),
               "$.ground[0].heightfield.heights[1][1]", "must be a number");
  EXPECT_ERROR(hf(R"("columns": 2, "rows": 2, "heights": 0)"), "$.ground[0].heightfield.heights", "must be an array");
  EXPECT_ERROR(hf(R"("columns": 1, "rows": 2, "heights": [0, 0])"), "$.ground[0].heightfield.columns", "must be >= 2");
  EXPECT_ERROR(hf(R"("columns": 2, "rows": 5000, "heights": [])"), "$.ground[0].heightfield.rows", "must be <= 4096");
  EXPECT_ERROR(hf(R"("columns": 4096, "rows": 4096, "heights": [])"), "$.ground[0].heightfield", "columns * rows");
  EXPECT_ERROR(with("", R"("ground": [{"heightfield": {"origin": [16000, 0, 0], "cell_size": 500, "columns": 3, "rows": 2, "heights": [0, 0, 0, 0, 0, 0]}}])"),
               "$.ground[0].heightfield", "far corner");
  EXPECT_ERROR(hf(R"("cell_size": 1, "columns": 2, "rows": 2, "heights": [0, 0, 0, 0])"),
               "$.ground[0].heightfield.cell_size", "duplicate key");
  EXPECT_ERROR(with("", R"("ground": [{"heightfield": {"origin": [0, 0, 0], "cell_size": 0, "columns": 2, "rows": 2, "heights": [0, 0, 0, 0]}}])"),
               "$.ground[0].heightfield.cell_size", "must be > 0");
}

void test_mesh(void **state) {
  (void)state;
  const std::string quad = R"("vertices": [[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]])";
  auto mesh = [&](const char *indices) {
    return with("", "\"ground\": [{\"mesh\": {" + quad + ", \"indices\": " + indices + "}}]");
  };
  EXPECT_ERROR(mesh("[0, 1, 2, 0, 2, 4]"), "$.ground[0].mesh.indices[5]",
               "vertex index 4 out of range (4 vertices: 0..3)");
  EXPECT_ERROR(mesh("[0, 1, 2, -1, 2, 3]"), "$.ground[0].mesh.indices[3]", "vertex index -1 out of range");
  EXPECT_ERROR(mesh("[[0, 1, 2], [0, 9, 3]]"), "$.ground[0].mesh.indices[1][1]", "vertex index 9 out of range");
  EXPECT_ERROR(mesh("[[0, 1, 2], [0, 3]]"), "$.ground[0].mesh.indices[1]", "must be a triangle");
  EXPECT_ERROR(mesh("[0, 1, 2, 0]"), "$.ground[0].mesh.indices", "not a multiple of 3");
  EXPECT_ERROR(mesh("[]"), "$.ground[0].mesh.indices", "non-empty array");
  EXPECT_ERROR(mesh("[0, 1, 2.5]"), "$.ground[0].mesh.indices[2]", "must be an integer");
  EXPECT_ERROR(with("", R"("ground": [{"mesh": {"vertices": [], "indices": [0, 0, 0]}}])"), "$.ground[0].mesh.vertices",
               "must not be empty");
  EXPECT_ERROR(with("", R"("ground": [{"mesh": {"vertices": [[0, 0]], "indices": [0, 0, 0]}}])"),
               "$.ground[0].mesh.vertices[0]", "array of 3 numbers");
}

void test_limbs(void **state) {
  (void)state;
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot"}, {"limb": "left_paw"}])"), "$.characters[0].limbs[1].limb",
               "unknown value \"left_paw\" (expected left_foot, right_foot, left_hand or right_hand)");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot"}, {"limb": "right_foot"}, {"limb": "left_foot"}])"),
               "$.characters[0].limbs[2].limb", "duplicate limb \"left_foot\" (also $.characters[0].limbs[0])");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot"}, {"limb": "right_foot"}, {"limb": "left_hand"},
                                 {"limb": "right_hand"}, {"limb": "left_foot"}])"),
               "$.characters[0].limbs", "must have 1 to 4 limbs (has 5)");
  EXPECT_ERROR(with(R"("limbs": [])"), "$.characters[0].limbs", "must have 1 to 4 limbs (has 0)");
  // The second character's errors carry its index.
  EXPECT_ERROR(R"({"frames": 10, "characters": [{}, {"limbs": [{"limb": "hand"}]}]})",
               "$.characters[1].limbs[0].limb", "unknown value");
}

void test_segments(void **state) {
  (void)state;
  EXPECT_ERROR(with("", R"("segments": [{"character": 5}])"), "$.segments[0].character",
               "character 5 out of range (1 characters: 0..0)");
  EXPECT_ERROR(with("", R"("segments": [{"character": -1}])"), "$.segments[0].character", "out of range");
  EXPECT_ERROR(with("", R"("segments": [{"character": "nobody"}])"), "$.segments[0].character",
               "no character is named \"nobody\"");
  EXPECT_ERROR(with("", R"("segments": [{"from": 1, "to": 0.5}])"), "$.segments[0]", "\"from\" is after \"to\"");
  EXPECT_ERROR(with("", R"("segments": [{"from": 0.5, "to": 0.5}])"), "$.segments[0]", "empty");
  EXPECT_ERROR(with("", R"("segments": [{"from": -1}])"), "$.segments[0].from", "must be >= 0");
  // The run is 100 frames of 1/60 s: 2 s is frame 120.
  EXPECT_ERROR(with("", R"("segments": [{"to": 2}])"), "$.segments[0].to", "after the end of the run");
  EXPECT_ERROR(with("", R"("segments": {})"), "$.segments", "must be an array");
  EXPECT_ERROR(with("", R"("segments": [{"name": 1}])"), "$.segments[0].name", "must be a string");
}

// A file cut short anywhere, or with bytes replaced, never crashes the loader
// and a failure always says why.
void test_mangled(void **state) {
  (void)state;
  const std::string full = kFull;
  const size_t last_brace = full.rfind('}');
  int failures = 0;
  for (size_t n = 0; n < full.size(); n += 7) {
    Scenario s;
    std::string error;
    const bool ok = sim::load_scenario_json(full.substr(0, n), &s, &error);
    if (n <= last_brace) {
      if (ok || error.compare(0, 20, "invalid JSON at line") != 0) {
        print_error("truncated at %zu: %s\n", n, ok ? "loaded" : error.c_str());
        ++failures;
      }
    }
  }
  const char replacements[] = {'"', '}', ']', '[', '{', ',', ':', '0', '-', 'x', '\0', '\n', '\\', (char)0xff};
  for (size_t at = 0; at < full.size(); at += 5) {
    for (char c : replacements) {
      std::string text = full;
      text[at] = c;
      Scenario s;
      std::string error;
      if (!sim::load_scenario_json(text, &s, &error) && error.empty()) {
        print_error("replaced byte %zu: no message\n", at);
        ++failures;
      }
    }
  }
  assert_int_equal(failures, 0);
}

void test_arguments_and_files(void **state) {
  (void)state;
  std::string error;
  assert_false(sim::load_scenario_json("{}", nullptr, &error));
  assert_false(error.empty());
  Scenario s;
  assert_false(sim::load_scenario_json("{", &s, nullptr));  // no error string: still fine
  assert_false(sim::load_scenario_file(nullptr, &s, &error));
  assert_false(sim::load_scenario_file("examples/no-such-file.json", &s, &error));
  assert_true(error.find("cannot open: ") == 0);

  // A file's errors are the text's; a nameless scenario is named after the file.
  const std::string folder = make_temporary_folder("mfp-scenario-");
  assert_false(folder.empty());
  const char *dir = folder.c_str();
  const std::string good = folder + "/hill walk.json", bad = folder + "/bad.json";
  FILE *f = fopen(good.c_str(), "w");
  assert_non_null(f);
  fputs("{\"frames\": 10, \"characters\": [{}]}", f);
  fclose(f);
  f = fopen(bad.c_str(), "w");
  assert_non_null(f);
  fputs("{\"frames\": 10, \"characters\": [{\"gait\": {\"speed\": -2}}]}", f);
  fclose(f);
  assert_true(sim::load_scenario_file(good.c_str(), &s, &error));
  assert_string_equal(s.name.c_str(), "hill walk");
  assert_false(sim::load_scenario_file(bad.c_str(), &s, &error));
  assert_string_equal(error.c_str(), "$.characters[0].gait.speed: must be >= 0 (got -2)");
  assert_false(sim::load_scenario_file(dir, &s, &error));  // a directory: a read error, not a crash
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
}

// Every examples/*.json loads (tests run from the repository root).
void test_examples(void **state) {
  (void)state;
  DIR *d = opendir("examples");
  assert_non_null(d);
  std::vector<std::string> names;
  while (struct dirent *e = readdir(d)) {
    const std::string n = e->d_name;
    if (n.size() > 5 && n.compare(n.size() - 5, 5, ".json") == 0) names.push_back(n);
  }
  closedir(d);
  std::sort(names.begin(), names.end());
  for (const char *required : {"climb.json", "crowd.json", "quadruped.json", "slope.json", "stairs.json"})
    assert_true(std::find(names.begin(), names.end(), required) != names.end());
  for (const std::string &n : names) {
    Scenario s;
    std::string error;
    const std::string path = "examples/" + n;
    if (!sim::load_scenario_file(path.c_str(), &s, &error)) {
      print_error("%s\n", error.c_str());
      fail();
    }
    assert_true(s.frames > 0);
    assert_false(s.ground.empty());
    assert_false(s.characters.empty());
    assert_accepted_by_mfp(s);
    if (n == "crowd.json") {
      assert_int_equal(s.characters.size(), 100);
      assert_string_equal(s.characters[99].name.c_str(), "walker 99");
      // Side by side: 0.6 m apart along x, the same z.
      assert_int_equal(s.characters[1].gait.start.x - s.characters[0].gait.start.x, fx(0.6));
      assert_int_equal(s.characters[99].gait.start.z, s.characters[0].gait.start.z);
    } else if (n == "quadruped.json") {
      assert_true(s.characters[0].gait.kind == sim::GaitKind::kQuadrupedWalk);
      assert_int_equal(s.characters[0].limbs.size(), 4);
      assert_true(s.ground[0].kind == sim::ShapeKind::kHeightfield);
    } else if (n == "climb.json") {
      assert_true(s.characters[0].gait.kind == sim::GaitKind::kClimb);
      assert_int_equal(s.characters[0].limbs.size(), 4);
      for (const mfp_limb_def &l : s.characters[0].limbs) assert_vec(l.up, -1, 0, 0);
    }
  }
}

}  // namespace

void test_outputs(void **) {
  Scenario s = load_ok(with("", "\"outputs\": {\"svg\": \"a.svg\", \"csv\": \"b.csv\", \"record\": \"c.mfpt\"}"));
  assert_string_equal(s.outputs.svg.c_str(), "a.svg");
  assert_string_equal(s.outputs.csv.c_str(), "b.csv");
  assert_string_equal(s.outputs.record.c_str(), "c.mfpt");
  s = load_ok(with(""));
  assert_true(s.outputs.svg.empty() && s.outputs.csv.empty() && s.outputs.record.empty());
  EXPECT_ERROR(with("", "\"outputs\": {\"png\": \"a.png\"}"), "$.outputs.png", "unknown key");
  EXPECT_ERROR(with("", "\"outputs\": {\"svg\": 3}"), "$.outputs.svg", "");
  EXPECT_ERROR(with("", "\"outputs\": []"), "$.outputs", "");
}

// The 2.0 limb settings, moving shapes, a carried gait and --check's bounds.
void test_moving_ground_new_settings_and_bounds(void **) {
  Scenario s = load_ok(with(R"("limb_defaults": {"foot_radius": 0.03, "height_smoothing_time": 0.1,
                                                  "rotation_smoothing_time": 0.12, "sole_on_slope": true,
                                                  "disable_plant_speed": 2.5, "transition_curve": "smoothstep"},
                               "limbs": [{"limb": "left_foot"}, {"limb": "right_foot", "transition_curve": 0,
                                          "sole_on_slope": 0}],
                               "gait": {"carry": [0, 0, 1]})",
                            R"("ground": [{"box": {"center": [0, -0.5, 0], "half_extents": [1, 0.5, 1]},
                                           "velocity": [0, 0, 1]}, {"plane": {"point": [0, 0, 0], "normal": [0, 1, 0]}}],
                               "bounds": {"sole": 0.001, "pop": 2},
                               "segments": [{"from": 0, "to": 1}, {"from": 0, "to": 1, "bounds": {"pop": 9, "stretch": 3,
                                                                                           "skate": 0.002}}])"));
  const mfp_limb_def &left = s.characters[0].limbs[0], &right = s.characters[0].limbs[1];
  assert_int_equal(left.foot_radius, fx(0.03));
  assert_int_equal(left.height_smoothing_time, fx(0.1));
  assert_int_equal(left.rotation_smoothing_time, fx(0.12));
  assert_int_equal(left.sole_on_slope, 1);
  assert_int_equal(left.disable_plant_speed, fx(2.5));
  assert_int_equal(left.transition_curve, 1);
  assert_int_equal(right.transition_curve, 0);
  assert_int_equal(right.sole_on_slope, 0);
  assert_int_equal(right.foot_radius, fx(0.03));
  assert_vec(s.characters[0].gait.carry, 0, 0, 1);
  assert_vec(s.ground[0].velocity, 0, 0, 1);
  assert_vec(s.ground[1].velocity, 0, 0, 0);
  assert_int_equal(s.bounds.sole, fx(0.001));
  assert_int_equal(s.bounds.pop, fx(2));
  assert_int_equal(s.bounds.skate, sim::Bounds().skate);  // default 1 mm
  // A segment starts from the scenario's bounds, then its own.
  assert_int_equal(s.segments[0].bounds.pop, fx(2));
  assert_int_equal(s.segments[1].bounds.sole, fx(0.001));
  assert_int_equal(s.segments[1].bounds.pop, fx(9));
  assert_int_equal(s.segments[1].bounds.stretch, 3);
  assert_int_equal(s.segments[1].bounds.skate, fx(0.002));
  assert_accepted_by_mfp(s);
  // Left out: unbounded sole and pop, no stretch, 1 mm of skate, nothing moving.
  s = load_ok(with(""));
  assert_int_equal(s.bounds.sole, sim::kUnbounded);
  assert_int_equal(s.bounds.pop, sim::kUnbounded);
  assert_int_equal(s.bounds.stretch, 0);
  assert_int_equal(s.bounds.skate, fx(0.001));
  assert_int_equal(s.characters[0].limbs[0].transition_curve, 0);
  assert_int_equal(s.characters[0].limbs[0].foot_radius, 0);

  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "transition_curve": "ease"}])"),
               "$.characters[0].limbs[0].transition_curve", "unknown curve \"ease\" (expected linear or smoothstep)");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "transition_curve": 2}])"),
               "$.characters[0].limbs[0].transition_curve", "");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "foot_radius": 0.2}])"), "$.characters[0].limbs[0]",
               "foot_radius (0.1999969482) must be <= foot_height (0.1000061035)");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "height_smoothing_time": -1}])"),
               "$.characters[0].limbs[0].height_smoothing_time", "must be >= 0");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "sole_on_slope": 2}])"),
               "$.characters[0].limbs[0].sole_on_slope", "");
  EXPECT_ERROR(with(R"("limbs": [{"limb": "left_foot", "sole": 1}])"), "$.characters[0].limbs[0].sole",
               "transition_curve");  // the unknown key's list names every field
  EXPECT_ERROR(with("", R"("ground": [{"plane": {"point": [0, 0, 0], "normal": [0, 1, 0]}, "velocity": [0, 65, 0]}])"),
               "$.ground[0].velocity[1]", "");
  EXPECT_ERROR(with(R"("gait": {"carry": [0, 0]})"), "$.characters[0].gait.carry", "");
  EXPECT_ERROR(with("", R"("bounds": {"sole": -0.001})"), "$.bounds.sole", "must be >= 0");
  EXPECT_ERROR(with("", R"("bounds": {"drift": 1})"), "$.bounds.drift", "unknown key (expected one of: sole, pop");
  EXPECT_ERROR(with("", R"("bounds": {"stretch": 1.5})"), "$.bounds.stretch", "");
  EXPECT_ERROR(with("", R"("segments": [{"bounds": {"pop": "fast"}}])"), "$.segments[0].bounds.pop", "number");
}

// The 2.0 pelvis fields and the body bound: read by their C names, the
// documented defaults when left out, each range's ends accepted by the
// loader and by mfp, and a step past either end refused with its path.
void test_pelvis_2_0_fields_and_body_bound(void **) {
  Scenario s = load_ok(with(R"("gait": {"kind": "quadruped_walk"},
                               "pelvis": {"max_offset": 0.25, "damp_time": 0.3, "align_body": true,
                                          "align_speed": 120, "align_limit": 20})",
                            R"("bounds": {"body": 2.5}, "segments": [{"bounds": {"body": 0.5}}, {}])"));
  const mfp_pelvis_def &p = s.characters[0].pelvis;
  assert_int_equal(p.max_offset, fx(0.25));
  assert_int_equal(p.damp_time, 19661);  // 0.3 * 65536 = 19660.8
  assert_int_equal(p.align_body, 1);
  assert_int_equal(p.align_speed, 120 * MFP_FIXED_ONE);
  assert_int_equal(p.align_limit, 20 * MFP_FIXED_ONE);
  assert_int_equal(s.bounds.body, fx(2.5));
  assert_int_equal(s.segments[0].bounds.body, fx(0.5));
  assert_int_equal(s.segments[1].bounds.body, fx(2.5));  // from the scenario's
  assert_accepted_by_mfp(s);

  // Left out: mfp.h's defaults (no cap, 0.15 s, off, 90 deg/s, 30 deg), the body unbounded.
  s = load_ok(with(""));
  const mfp_pelvis_def &q = s.characters[0].pelvis;
  assert_int_equal(q.max_offset, 0);
  assert_int_equal(q.damp_time, 9830);  // 0.15 * 65536 = 9830.4
  assert_int_equal(q.align_body, 0);
  assert_int_equal(q.align_speed, 90 * MFP_FIXED_ONE);
  assert_int_equal(q.align_limit, 30 * MFP_FIXED_ONE);
  assert_int_equal(s.bounds.body, sim::kUnbounded);

  // Each range's ends: 0..64 m, 0..64 s, 0..3600 deg/s, 0..90 deg.
  assert_accepted_by_mfp(load_ok(with(R"("pelvis": {"max_offset": 64, "damp_time": 0, "align_body": 1,
                                                    "align_speed": 3600, "align_limit": 90})")));
  assert_accepted_by_mfp(load_ok(with(R"("pelvis": {"max_offset": 0, "damp_time": 64, "align_body": false,
                                                    "align_speed": 0, "align_limit": 0})")));
  EXPECT_ERROR(with(R"("pelvis": {"max_offset": -0.01})"), "$.characters[0].pelvis.max_offset", "must be >= 0");
  EXPECT_ERROR(with(R"("pelvis": {"max_offset": 64.01})"), "$.characters[0].pelvis.max_offset", "must be <= 64");
  EXPECT_ERROR(with(R"("pelvis": {"damp_time": -1})"), "$.characters[0].pelvis.damp_time", "must be >= 0");
  EXPECT_ERROR(with(R"("pelvis": {"damp_time": 65})"), "$.characters[0].pelvis.damp_time", "must be <= 64");
  EXPECT_ERROR(with(R"("pelvis": {"align_body": 2})"), "$.characters[0].pelvis.align_body", "must be true or false");
  EXPECT_ERROR(with(R"("pelvis": {"align_body": "yes"})"), "$.characters[0].pelvis.align_body", "must be true or false");
  EXPECT_ERROR(with(R"("pelvis": {"align_speed": 3600.5})"), "$.characters[0].pelvis.align_speed", "must be <= 3600");
  EXPECT_ERROR(with(R"("pelvis": {"align_speed": -1})"), "$.characters[0].pelvis.align_speed", "must be >= 0");
  EXPECT_ERROR(with(R"("pelvis": {"align_limit": 90.5})"), "$.characters[0].pelvis.align_limit", "must be <= 90");
  EXPECT_ERROR(with(R"("pelvis": {"align_limit": -5})"), "$.characters[0].pelvis.align_limit", "must be >= 0");
  EXPECT_ERROR(with(R"("pelvis": {"align_limit": "30"})"), "$.characters[0].pelvis.align_limit", "must be a number");
  EXPECT_ERROR(with(R"("pelvis": {"align": true})"), "$.characters[0].pelvis.align",
               "unknown key (expected one of: adjust_vertically, damp, max_leg_length, min_leg_length, adjust_speed, "
               "max_offset, damp_time, align_body, align_speed, align_limit)");
  EXPECT_ERROR(with("", R"("bounds": {"body": -1})"), "$.bounds.body", "must be >= 0");
  EXPECT_ERROR(with("", R"("segments": [{"bounds": {"body": true}}])"), "$.segments[0].bounds.body", "number");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_full_round_trip),
      cmocka_unit_test(test_outputs),
      cmocka_unit_test(test_defaults),
      cmocka_unit_test(test_bad_json),
      cmocka_unit_test(test_unknown_keys),
      cmocka_unit_test(test_wrong_types),
      cmocka_unit_test(test_missing_values),
      cmocka_unit_test(test_out_of_range),
      cmocka_unit_test(test_heightfield),
      cmocka_unit_test(test_mesh),
      cmocka_unit_test(test_limbs),
      cmocka_unit_test(test_segments),
      cmocka_unit_test(test_mangled),
      cmocka_unit_test(test_arguments_and_files),
      cmocka_unit_test(test_examples),
      cmocka_unit_test(test_moving_ground_new_settings_and_bounds),
      cmocka_unit_test(test_pelvis_2_0_fields_and_body_bound),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

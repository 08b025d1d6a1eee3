// mfp-sim's outputs: the picture (--svg), the per-frame trace (--csv), and
// the measures of what a player would see (measures.h) with --check's bounds.
//
// A synthetic scenario (a plane and a box step; a walking biped and an idle
// character with three limbs) and a run record made by hand, so that every
// expected value is known without running mfp: the SVG must be well-formed
// XML (xmllint, from libxml2-utils) and hold every layer and the title; the
// CSV must have its header, one row per frame per character per limb of the
// character's definition, and read back the values put in. Writing to a
// path that cannot be opened fails with a message. The measures themselves are
// tests/test_sim_measures.cpp's.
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
#include "../tools/mfp-sim/csv.h"
#include "../tools/mfp-sim/measures.h"
#include "../tools/mfp-sim/run.h"
#include "../tools/mfp-sim/scenario.h"
#include "../tools/mfp-sim/summary.h"
#include "../tools/mfp-sim/svg/style.h"
#include "../tools/mfp-sim/svg/svg.h"
#include "sim_test_helpers.hpp"

namespace {

constexpr int kFrames = 200;
constexpr double kPi = 3.14159265358979323846;
constexpr double kBoxZ0 = 1.5, kBoxZ1 = 2.5, kBoxTop = 0.2;


std::string g_dir;  // the test's temp folder

std::string temp_path(const char *name) { return g_dir + "/" + name; }

std::string read_all(const std::string &path) {
  std::string out;
  FILE *f = fopen(path.c_str(), "rb");
  if (!f) return out;
  char buf[65536];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  fclose(f);
  return out;
}

std::vector<std::string> split(const std::string &s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t end = s.find(sep, start);
    parts.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return parts;
}

// The synthetic ground: y = 0, and a box step 0.2 m high across z 1.5..2.5.
double ground_y(double x, double z) { return fabs(x) <= 1 && z >= kBoxZ0 && z <= kBoxZ1 ? kBoxTop : 0; }

// A character with two feet at Mec's defaults.

sim::Scenario make_scenario() {
  sim::Scenario s;
  s.name = "synthetic step";
  s.dt = 1092;
  s.frames = kFrames;
  sim::Shape plane;
  plane.kind = sim::ShapeKind::kPlane;
  plane.point = v3(0, 0, 0);
  plane.vector = v3(0, 1, 0);
  s.ground.push_back(plane);
  sim::Shape box;
  box.kind = sim::ShapeKind::kBox;
  box.point = v3(0, kBoxTop / 2, (kBoxZ0 + kBoxZ1) / 2);
  box.vector = v3(1, kBoxTop / 2, (kBoxZ1 - kBoxZ0) / 2);
  s.ground.push_back(box);

  sim::CharacterSpec walker = biped("walker", sim::GaitKind::kWalk);
  walker.gait.speed = fx(1.2);
  s.characters.push_back(walker);

  sim::CharacterSpec idler;
  idler.name = "idler";
  idler.gait.kind = sim::GaitKind::kIdle;
  idler.gait.start = v3(3, 0, 1);
  mfp_pelvis_def_default(&idler.pelvis);
  idler.pelvis.adjust_vertically = 1;
  // Listed out of order: the trace goes by limb id.
  const int ids[3] = {MFP_LIMB_LEFT_HAND, MFP_LIMB_RIGHT_FOOT, MFP_LIMB_LEFT_FOOT};
  for (int id : ids) {
    mfp_limb_def def;
    mfp_limb_def_default(&def, id);
    idler.limbs.push_back(def);
  }
  s.characters.push_back(idler);

  s.segments.push_back({"flat", 0, 0, 75, false, {}});
  s.segments.push_back({"box step", 0, 75, 150, false, {}});
  s.segments.push_back({"beyond", 0, 150, kFrames, false, {}});
  s.segments.push_back({"idle", 1, 0, kFrames, false, {}});
  return s;
}

// A walk over the box: each foot spends half of a 1 s cycle in stance, still
// in the world (planted after its first frame down), half swinging 12 cm up.
sim::RunRecord make_record(const sim::Scenario &s) {
  sim::RunRecord r;
  const double dt = mfp_fixed_to_double(s.dt), speed = 1.2, period = 1.0, stride = speed * period / 2;
  for (int f = 0; f < kFrames; ++f) {
    const double t = f * dt;
    std::vector<sim::CharacterFrame> frame(2);  // value-initialised: zeros
    sim::CharacterFrame &w = frame[0];
    const double root_z = speed * t;
    w.root = v3(0, ground_y(0, root_z), root_z);
    for (int side = 0; side < 2; ++side) {
      double p = fmod(t + side * period / 2, period) / period;
      double z, lift;
      const bool stance = p < 0.5;
      if (stance) {
        z = stride / 2 - stride * (p * 2);
        lift = 0;
      } else {
        const double q = (p - 0.5) * 2;
        z = -stride / 2 + stride * q;
        lift = 4 * 0.12 * q * (1 - q);
      }
      const double x = side == 0 ? -0.12 : 0.12;
      const double fz = root_z + z;
      sim::LimbFrame &l = w.limbs[side];
      l.fk = v3(x, ground_y(0, root_z) + 0.08 + lift, fz);
      const double gy = ground_y(x, fz);
      l.ik = v3(x, std::max(gy + 0.1, mfp_fixed_to_double(l.fk.y)), fz);
      l.contact = v3(x, gy, fz);
      l.ik_weight = stance ? MFP_FIXED_ONE : fx(0.5);
      const double prev_p = fmod(t - dt + side * period / 2 + period, period) / period;
      const bool planted = stance && f > 0 && prev_p < 0.5;
      l.plant_weight = planted ? MFP_FIXED_ONE : 0;
      l.flags = MFP_FLAG_ACTIVE | (stance ? MFP_FLAG_GROUNDED : 0) | (planted ? MFP_FLAG_PLANTED : 0);
      l.sole_measured = stance;
      l.sole_sink = stance ? 0.0001 * (f % 7) : 0;
      l.sole_gap = stance ? 0.00005 * (1 + f % 3) : 0;
      l.pop = 0.25 * (f % 5);
      l.skate = planted ? 0.00001 * (f % 11) : 0;
      l.stretched = f % 2 == 1;
    }
    sim::CharacterFrame &i = frame[1];
    i.root = v3(3, 0, 1);
    i.pelvis_offset = v3(0, -0.03 * std::min(1.0, t / 2), 0);
    for (int l = 0; l < 3; ++l) {
      sim::LimbFrame &lf = i.limbs[l];
      const double x = l == 0 ? 2.88 : l == 1 ? 3.12 : 2.8;
      const double z = l == 2 ? 1.5 : 1 + 0.05 * l;
      lf.fk = v3(x, l == 2 ? 1.1 : 0.08, z);
      lf.ik = v3(x, l == 2 ? 1.1 : 0.1, z);
      lf.contact = v3(x, 0, z);
      lf.ik_weight = MFP_FIXED_ONE;
      lf.flags = MFP_FLAG_ACTIVE | (l < 2 ? MFP_FLAG_GROUNDED | (f > 0 ? MFP_FLAG_PLANTED : 0) : 0);
      lf.plant_weight = (lf.flags & MFP_FLAG_PLANTED) ? MFP_FIXED_ONE : 0;
    }
    r.frames.push_back(frame);
  }
  r.final_state_hash = {1, 2};
  return r;
}

// xmllint is a POSIX shell's command: Windows (wine) and WebAssembly (node) programs cannot run
// it, so there the SVG's content is checked and its well-formedness is not (the native build
// checks the same writer's output with xmllint).
#if defined(_WIN32) || defined(__EMSCRIPTEN__)
constexpr bool kCanRunXmllint = false;
#else
constexpr bool kCanRunXmllint = true;
#endif

void require_xmllint() {
  if (kCanRunXmllint && system("command -v xmllint > /dev/null 2>&1") != 0)
    fail_msg("xmllint is not installed (Debian: apt-get install libxml2-utils)");
}

// xmllint finds the file well-formed (where it can run).
void assert_well_formed_xml(const std::string &path) {
  if (!kCanRunXmllint) {
    print_message("xmllint cannot run on this platform: %s not checked for well-formedness\n", path.c_str());
    return;
  }
  const std::string cmd = "xmllint --noout '" + path + "'";
  assert_int_equal(system(cmd.c_str()), 0);
}

// ------------------------------------------------------------------- tests

void test_svg_is_well_formed_with_every_layer(void **) {
  require_xmllint();
  const sim::Scenario s = make_scenario();
  const sim::RunRecord r = make_record(s);
  const std::string path = temp_path("run.svg");
  std::string error;
  assert_true(sim::write_svg(s, r, path.c_str(), &error));
  assert_true(error.empty());
  assert_well_formed_xml(path);

  const std::string svg = read_all(path);
  const char *const layers[] = {"terrain", "fk-paths", "ik-paths", "contacts", "plants",
                                "pelvis",  "footprints", "legend",  "segments", "axes"};
  for (const char *id : layers) {
    const std::string attr = std::string("<g id=\"") + id + "\"";
    if (svg.find(attr) == std::string::npos) fail_msg("no layer %s in the SVG", id);
    // Each layer once: ids are unique.
    assert_true(svg.find(attr, svg.find(attr) + 1) == std::string::npos);
  }
  assert_true(svg.find("<title>mfp-sim: synthetic step</title>") != std::string::npos);
  assert_true(svg.find(">mfp-sim: synthetic step</text>") != std::string::npos);
  // Segment names, both characters, per-limb colours, the time-axis idle panel.
  for (const char *text : {">flat<", ">box step<", ">beyond<", ">idle<", "Character 0: walker", "Character 1: idler",
                           "placed left hand", "time (s)", "distance along the walk (m)", "height (m)"})
    if (svg.find(text) == std::string::npos) fail_msg("the SVG lacks \"%s\"", text);
  // Something drawn in each data layer: the walker's contacts and plants.
  assert_true(svg.find("<circle") != std::string::npos);
  assert_true(svg.find("l-4.5 -8h9z") != std::string::npos);
  assert_true(svg.find("<polygon") != std::string::npos);  // terrain
  // Reasonable size for 200 frames.
  assert_true(svg.size() < 400000);
}

void test_csv_rows_and_values(void **) {
  const sim::Scenario s = make_scenario();
  const sim::RunRecord r = make_record(s);
  const std::string path = temp_path("run.csv");
  std::string error;
  assert_true(sim::write_csv(s, r, path.c_str(), &error));

  const std::string csv = read_all(path);
  assert_true(!csv.empty() && csv.back() == '\n');
  std::vector<std::string> lines = split(csv.substr(0, csv.size() - 1), '\n');
  assert_string_equal(lines[0].c_str(),
                      "frame,time,character,limb,fk_x,fk_y,fk_z,ik_x,ik_y,ik_z,contact_x,contact_y,contact_z,"
                      "ik_weight,plant_weight,grounded,planted,pelvis_offset_y,sole_sink,sole_gap,pop,stretched,skate,flags");
  // Two limbs for the walker, three for the idler, every frame.
  assert_int_equal((int)lines.size(), 1 + kFrames * (2 + 3));
  for (size_t i = 1; i < lines.size(); ++i) assert_int_equal((int)split(lines[i], ',').size(), 24);

  // Frame 57: the walker's right foot, then the idler's feet and hand by id.
  const int f = 57;
  const size_t base = 1 + (size_t)f * 5;
  const char *const expected_limb[5] = {"left_foot", "right_foot", "left_foot", "right_foot", "left_hand"};
  const char *const expected_char[5] = {"0", "0", "1", "1", "1"};
  for (int k = 0; k < 5; ++k) {
    const std::vector<std::string> cells = split(lines[base + (size_t)k], ',');
    assert_string_equal(cells[0].c_str(), "57");
    assert_string_equal(cells[2].c_str(), expected_char[k]);
    assert_string_equal(cells[3].c_str(), expected_limb[k]);
  }
  const std::vector<std::string> cells = split(lines[base + 1], ',');
  const sim::LimbFrame &l = r.frames[f][0].limbs[MFP_LIMB_RIGHT_FOOT];
  auto fixed_at = [&](int k) { return mfp_fixed_from_double(strtod(cells[(size_t)k].c_str(), nullptr)); };
  assert_true(fabs(strtod(cells[1].c_str(), nullptr) - f * 1092 / 65536.0) < 1e-6);
  const mfp_fixed want[] = {l.fk.x,      l.fk.y,      l.fk.z,          l.ik.x,         l.ik.y,
                            l.ik.z,      l.contact.x, l.contact.y,     l.contact.z,    l.ik_weight,
                            l.plant_weight};
  for (int k = 0; k < 11; ++k) assert_int_equal(fixed_at(4 + k), want[k]);
  assert_int_equal(atoi(cells[15].c_str()), (l.flags & MFP_FLAG_GROUNDED) ? 1 : 0);
  assert_int_equal(atoi(cells[16].c_str()), (l.flags & MFP_FLAG_PLANTED) ? 1 : 0);
  assert_int_equal(fixed_at(17), r.frames[f][0].pelvis_offset.y);
  auto number_at = [&](int k) { return strtod(cells[(size_t)k].c_str(), nullptr); };
  const double measures[] = {l.sole_sink, l.sole_gap, l.pop, l.stretched ? 1.0 : 0.0, l.skate};
  for (int k = 0; k < 5; ++k) assert_true(fabs(number_at(18 + k) - measures[k]) <= 0.5e-6);
  assert_int_equal(atoi(cells[23].c_str()), l.flags);
  // This frame was chosen to be a planted stance frame with every measure non-zero.
  assert_int_equal(l.flags, MFP_FLAG_ACTIVE | MFP_FLAG_GROUNDED | MFP_FLAG_PLANTED);
  for (double m : measures) assert_true(m != 0);
  // A swing frame's sole is not measured: empty cells.
  const std::vector<std::string> swing = split(lines[1 + (size_t)40 * 5], ',');
  assert_false(r.frames[40][0].limbs[0].sole_measured);
  assert_true(swing[18].empty() && swing[19].empty());
  // And the idler's pelvis offset, on its rows.
  assert_int_equal(mfp_fixed_from_double(strtod(split(lines[base + 2], ',')[17].c_str(), nullptr)),
                   r.frames[f][1].pelvis_offset.y);
}

void test_unwritable_paths_fail_with_a_message(void **) {
  const sim::Scenario s = make_scenario();
  const sim::RunRecord r = make_record(s);
  // A file where a folder should be: fails even for root.
  const std::string file = temp_path("plain-file");
  FILE *f = fopen(file.c_str(), "wb");
  assert_non_null(f);
  fclose(f);
  const std::string bad = file + "/out";
  std::string error;
  assert_false(sim::write_svg(s, r, (bad + ".svg").c_str(), &error));
  assert_true(error.find("cannot write") != std::string::npos);
  assert_true(error.find("plain-file/out.svg") != std::string::npos);
  error.clear();
  assert_false(sim::write_csv(s, r, (bad + ".csv").c_str(), &error));
  assert_true(error.find("plain-file/out.csv") != std::string::npos);
  error.clear();
  assert_false(sim::write_svg(s, r, "/nonexistent-mfp-folder/x.svg", &error));
  assert_false(error.empty());
  // No path, no error string: still no crash.
  assert_false(sim::write_svg(s, r, nullptr, nullptr));
  assert_false(sim::write_csv(s, r, nullptr, nullptr));
  assert_false(sim::write_csv(s, r, bad.c_str(), nullptr));
}

void test_record_must_match_the_scenario(void **) {
  const sim::Scenario s = make_scenario();
  sim::RunRecord r = make_record(s);
  r.frames[10].pop_back();
  std::string error;
  assert_false(sim::write_svg(s, r, temp_path("mismatch.svg").c_str(), &error));
  assert_true(error.find("frame 10") != std::string::npos);
  error.clear();
  assert_false(sim::write_csv(s, r, temp_path("mismatch.csv").c_str(), &error));
  assert_true(error.find("frame 10") != std::string::npos);
}

// Names are escaped (markup, control characters, broken UTF-8), a crowd
// shows its first few, and an empty run is still a picture.
void test_crowd_names_and_empty_runs(void **) {
  require_xmllint();
  sim::Scenario s = make_scenario();
  sim::RunRecord r = make_record(s);
  s.name = "crowd <of> \"eleven\" & 'more' \x01 \xff\xfe caf\xc3\xa9";
  const sim::CharacterSpec walker = s.characters[0];
  for (int c = 2; c < 11; ++c) {
    sim::CharacterSpec ch = walker;
    ch.name = "w<" + std::to_string(c) + ">";
    s.characters.push_back(ch);
  }
  for (auto &frame : r.frames) {
    const sim::CharacterFrame first = frame[0];
    for (int c = 2; c < 11; ++c) {
      sim::CharacterFrame cf = first;
      cf.root.x += fx(0.5 * c);
      for (auto &l : cf.limbs) l.ik.x += fx(0.5 * c), l.fk.x += fx(0.5 * c), l.contact.x += fx(0.5 * c);
      frame.push_back(cf);
    }
  }
  const std::string path = temp_path("crowd.svg");
  std::string error;
  assert_true(sim::write_svg(s, r, path.c_str(), &error));
  assert_well_formed_xml(path);
  const std::string svg = read_all(path);
  assert_true(svg.find("showing the first 10 of 11 characters") != std::string::npos);
  assert_true(svg.find("crowd &lt;of&gt; &quot;eleven&quot; &amp; &apos;more&apos; ? ?? caf\xc3\xa9") != std::string::npos);
  assert_true(svg.find("Character 9: w&lt;9&gt;") != std::string::npos);
  assert_true(svg.find("Character 10:") == std::string::npos);
  assert_true(sim::write_csv(s, r, temp_path("crowd.csv").c_str(), &error));
  const std::string csv = read_all(temp_path("crowd.csv"));
  assert_int_equal((int)split(csv, '\n').size() - 1, 1 + kFrames * (2 + 3 + 9 * 2));

  sim::RunRecord empty;
  const std::string epath = temp_path("empty.svg");
  assert_true(sim::write_svg(s, empty, epath.c_str(), &error));
  assert_well_formed_xml(epath);
  assert_true(read_all(epath).find("<g id=\"legend\"") != std::string::npos);
  assert_true(sim::write_csv(s, empty, temp_path("empty.csv").c_str(), &error));
  assert_int_equal((int)split(read_all(temp_path("empty.csv")), '\n').size(), 2);  // header, then ""
}

// The lines of the SVG group that opens with `opening` (up to its "</g>"),
// each as its angle from the vertical in degrees, positive leaning right as
// it goes up the page.
std::vector<double> line_leans(const std::string &svg, const std::string &opening) {
  std::vector<double> leans;
  const size_t start = svg.find(opening);
  if (start == std::string::npos) return leans;
  const size_t end = svg.find("</g>", start);
  for (size_t at = svg.find("<path d=\"M", start); at < end; at = svg.find("<path d=\"M", at + 1)) {
    double x0, y0, x1, y1;
    if (sscanf(svg.c_str() + at, "<path d=\"M%lf %lfL%lf %lf", &x0, &y0, &x1, &y1) == 4)
      leans.push_back(atan2(x1 - x0, y0 - y1) * 180 / kPi);
  }
  return leans;
}

// A climber with align_body, by hand: its root goes up the plane x = y tan
// 6° (a wall leaning out over it), its limbs' up stays +x and its body is
// turned 6° about -z (+x onto the wall's normal, +y up the wall). Over time
// the picture draws, beside each back, the wall under it: the face leans 6°
// to the right going up (drawn to scale, as the backs are), as does the turned
// back, while the animated back stays upright. No vertical-ray terrain: those
// rays would only find the wall's edge.
void test_a_climbers_backs_lean_with_its_wall(void **) {
  require_xmllint();
  const double lean = 6 * kPi / 180;
  sim::Scenario s = one_plane("leaning wall", 120, v3(cos(lean), -sin(lean), 0));
  sim::CharacterSpec climber = character("climber", sim::GaitKind::kClimb, 4);
  for (mfp_limb_def &d : climber.limbs) d.up = v3(1, 0, 0), d.forward = v3(0, 1, 0);
  climber.rig.hip_height = fx(0.5), climber.rig.body_length = fx(0.8);
  climber.pelvis.align_body = 1;
  s.characters.push_back(climber);
  sim::RunRecord r;
  for (int f = 0; f < s.frames; ++f) {
    sim::CharacterFrame cf{};
    const double y = 0.6 + 0.25 * f / 60;
    cf.root = v3(y * tan(lean), y, 0);
    cf.body_rotation = {0, 0, fx(-sin(lean / 2)), fx(cos(lean / 2))};
    for (int l = 0; l < 4; ++l) {
      sim::LimbFrame &lf = cf.limbs[l];
      const double ly = y + (l >= 2 ? 0.8 : 0), lz = l % 2 ? 0.12 : -0.12;
      lf.up = v3(1, 0, 0);
      lf.contact = v3(ly * tan(lean), ly, lz);
      lf.fk = lf.ik = v3(ly * tan(lean) + 0.1, ly, lz);
      lf.ik_weight = MFP_FIXED_ONE;
      lf.flags = MFP_FLAG_ACTIVE | MFP_FLAG_GROUNDED;
    }
    r.frames.push_back({cf});
  }
  r.final_state_hash = {1};
  const std::string path = temp_path("climber.svg");
  std::string error;
  assert_true(sim::write_svg(s, r, path.c_str(), &error));
  assert_well_formed_xml(path);
  const std::string svg = read_all(path);
  char opening[128];
  snprintf(opening, sizeof opening, "<g stroke=\"%s\" stroke-width=\"1.5\">\n", sim::svg_detail::kTerrainLine);
  const std::vector<double> faces = line_leans(svg, opening);
  snprintf(opening, sizeof opening, "<g stroke=\"%s\" fill=\"%s\"", sim::svg_detail::kBodyColour,
           sim::svg_detail::kBodyColour);
  const std::vector<double> turned = line_leans(svg, opening);
  snprintf(opening, sizeof opening, "<g stroke=\"%s\" stroke-width=\"1.4\"", sim::svg_detail::kFkColour);
  const std::vector<double> animated = line_leans(svg, opening);
  assert_true(svg.find("data-surface=\"under the back\"") != std::string::npos);
  assert_true(faces.size() >= 2 && faces.size() == turned.size() && turned.size() == animated.size());
  for (size_t i = 0; i < faces.size(); ++i) {
    assert_true(fabs(faces[i] - 6) < 0.3);  // 0.1 px rounding over a 48 px line: 0.12°
    assert_true(fabs(turned[i] - 6) < 0.3);
    assert_true(fabs(animated[i]) < 0.3);
  }
  const size_t terrain = svg.find("<g id=\"terrain\"");
  assert_true(terrain != std::string::npos);
  assert_true(svg.find("<polygon", terrain) > svg.find("<g id=\"segments\"", terrain));
}

// A ground the picture cannot rebuild is a note, not a failure.
void test_bad_ground_is_a_note(void **) {
  require_xmllint();
  sim::Scenario s = make_scenario();
  const sim::RunRecord r = make_record(s);
  sim::Shape hf;
  hf.kind = sim::ShapeKind::kHeightfield;
  hf.columns = 3;
  hf.rows = 3;
  hf.cell = MFP_FIXED_ONE;
  hf.heights = {0, 0, 0};  // too few
  s.ground.push_back(hf);
  const std::string path = temp_path("bad-ground.svg");
  std::string error;
  assert_true(sim::write_svg(s, r, path.c_str(), &error));
  assert_well_formed_xml(path);
  assert_true(read_all(path).find("terrain not drawn: ground shape 2") != std::string::npos);
}


int make_temp_dir(void **) {
  g_dir = make_temporary_folder("mfp-sim-output-");
  return g_dir.empty() ? -1 : 0;
}

// MFP_KEEP_OUTPUT=1 keeps the files (to look at the picture).
int remove_temp_dir(void **) {
  const char *keep = getenv("MFP_KEEP_OUTPUT");
  if (keep && *keep && strcmp(keep, "0") != 0) {
    printf("output kept in %s\n", g_dir.c_str());
    return 0;
  }
  const char *const names[] = {"run.svg", "run.csv", "plain-file", "crowd.svg", "crowd.csv",
                               "empty.svg", "empty.csv", "bad-ground.svg", "mismatch.svg", "mismatch.csv",
                               "climber.svg"};
  for (const char *n : names) unlink(temp_path(n).c_str());
  return rmdir(g_dir.c_str()) == 0 ? 0 : -1;
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_svg_is_well_formed_with_every_layer),
      cmocka_unit_test(test_csv_rows_and_values),
      cmocka_unit_test(test_unwritable_paths_fail_with_a_message),
      cmocka_unit_test(test_record_must_match_the_scenario),
      cmocka_unit_test(test_crowd_names_and_empty_runs),
      cmocka_unit_test(test_bad_ground_is_a_note),
      cmocka_unit_test(test_a_climbers_backs_lean_with_its_wall),
  };
  return cmocka_run_group_tests(tests, make_temp_dir, remove_temp_dir);
}

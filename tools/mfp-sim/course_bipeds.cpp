// The bipeds' lane of the built-in course (course_parts.h).
#include "course_parts.h"

namespace sim {
namespace course_detail {
namespace {

constexpr double kTan20 = 0.36397023426620234;
constexpr double kTan12 = 0.21255656167002213;

// The two bipeds walk the same lane: character 0 with Mec's defaults,
// character 1 with the 2.0 settings on. Each segment is reported for both;
// the 2.0 biped is held to v2 (where its settings must do better than Mec).
void biped_segment(Scenario *s, const char *name, double z0, double z1, bool gap = false, Bounds v2 = Bounds()) {
  s->segments.push_back(Segment{name, 0, frame_at(z0), frame_at(z1), gap, s->bounds});
  s->segments.push_back(Segment{name, 1, frame_at(z0), frame_at(z1), gap, v2});
}

// Soles within metres of the ground.
Bounds sole_within(double metres) {
  Bounds b;
  b.sole = m(metres);
  return b;
}

// Pops of at most metres_per_second.
Bounds pop_within(double metres_per_second) {
  Bounds b;
  b.pop = m(metres_per_second);
  return b;
}

// A grate across the lane from z0: bars 2 cm wide with 3 cm slots, over a pit 0.3 m deep.
void grate(std::vector<Shape> *g, double z0, int bars) {
  g->push_back(box(-1, 1, -1, -0.3, z0, z0 + 0.05 * bars));
  for (int k = 0; k < bars; ++k) g->push_back(box(-1, 1, -0.1, 0, z0 + 0.05 * k, z0 + 0.05 * k + 0.02));
}

// The settings the 2.0 biped turns on.
void new_settings(CharacterSpec *c) {
  for (mfp_limb_def &d : c->limbs) {
    d.sole_on_slope = 1;
    d.height_smoothing_time = m(0.1);
    d.rotation_smoothing_time = m(0.1);
    d.foot_radius = m(0.03);
  }
}

}  // namespace

void add_biped_lane(Scenario *s) {
  std::vector<Shape> &g = s->ground;
  const double hill = 3 * kTan20;
  g.push_back(box(-1, 1, -1, 0, -3, 3));
  g.push_back(quad(3, 6, 0, 0, hill, hill));  // 20° up
  g.push_back(box(-1, 1, hill - 1, hill, 6, 7));
  g.push_back(quad(7, 10, hill, hill, 0, 0));  // 20° down
  g.push_back(box(-1, 1, -1, 0, 10, 11));
  for (int i = 0; i < 4; ++i) g.push_back(box(-1, 1, -1, 0.15 * (i + 1), 11 + 0.35 * i, 11.35 + 0.35 * i));  // stairs up
  g.push_back(box(-1, 1, -1, 0.6, 12.4, 13.4));
  for (int i = 0; i < 4; ++i) g.push_back(box(-1, 1, -1, 0.6 - 0.15 * (i + 1), 13.4 + 0.35 * i, 13.75 + 0.35 * i));
  g.push_back(box(-1, 1, -1, 0, 14.8, 16));
  g.push_back(quad(16, 19, -kTan12, kTan12, -kTan12, kTan12));  // a 12° cross slope
  g.push_back(box(-1, 1, -1, 0, 19, 20));                          // then a gap to 20.8
  g.push_back(box(-1, 1, -1, 0, 20.8, 22));
  for (int i = 0; i < 4; ++i) g.push_back(box(-1, 1, -1, 0.1 * (i % 2 + 1) - 0.1, 22 + 0.6 * i, 22.6 + 0.6 * i));
  g.push_back(box(-1, 1, -1, 0, 24.4, 25));
  grate(&g, 25, 30);  // to z = 26.5
  g.push_back(box(-1, 1, -1, 0, 26.5, 29));


  biped_segment(s, "flat", kStartZ, 3);
  biped_segment(s, "20 deg up", 3, 6, false, sole_within(0.001));
  biped_segment(s, "20 deg down", 7, 10, false, sole_within(0.001));
  // Mec's ankle pops 8.5 m/s up the stairs and 9.1 m/s down them: smoothing must cut that 5 times.
  biped_segment(s, "stairs up", 11, 12.4, false, pop_within(1.7));
  biped_segment(s, "stairs down", 13.4, 14.8, false, pop_within(1.7));
  biped_segment(s, "cross slope", 16, 19, false, sole_within(0.001));
  biped_segment(s, "gap", 19.6, 21.2, true);
  biped_segment(s, "boxes", 22, 24.4);
  biped_segment(s, "grate", 24.8, 26.7, false, sole_within(0.001));

  CharacterSpec biped = character("biped", 2);
  biped.gait.start = v3(0, 0, kStartZ);
  biped.gait.speed = m(kSpeed);
  // Planting off over the stairs, where an unsmoothed ankle pops up and down each lip.
  Event plant_off, plant_on;
  plant_off.frame = frame_at(10.6), plant_off.kind = EventKind::kDisablePlant, plant_off.speed = m(10);
  plant_on.frame = frame_at(14.9), plant_on.kind = EventKind::kEnablePlant, plant_on.speed = m(10);
  biped.events = {plant_off, plant_on};
  s->characters.push_back(biped);
  biped.name = "biped 2.0";
  new_settings(&biped);
  s->characters.push_back(biped);
}

void add_stander(Scenario *s) {
  // Standing still across the first two stairs (facing +x, feet 0.12 m to
  // either side of their edge at z = 11.35) with the 2.0 settings: once
  // faded in, each foot must settle on its step.
  CharacterSpec stander = character("stander 2.0", 2);
  new_settings(&stander);
  stander.gait.kind = GaitKind::kIdle;
  stander.gait.start = v3(-0.1, 0, 11.35);
  stander.gait.heading = m(90);
  stander.gait.period = m(3);
  s->characters.push_back(stander);
  Segment settled{"settled", (int32_t)s->characters.size() - 1, 60, s->frames, false, sole_within(0.001)};
  s->segments.push_back(settled);
}

}  // namespace course_detail
}  // namespace sim

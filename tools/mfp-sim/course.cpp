#include "course.h"

namespace sim {
namespace {

// Metres (a compile-time double) to fixed point; the course is constant.
constexpr mfp_fixed m(double v) { return (mfp_fixed)(v * 65536.0 + (v >= 0 ? 0.5 : -0.5)); }
constexpr mfp_vec3 v3(double x, double y, double z) { return {m(x), m(y), m(z)}; }

constexpr double kTan20 = 0.36397023426620234;
constexpr double kTan12 = 0.21255656167002213;
constexpr double kSpeed = 1.0;  // the biped's, m/s
constexpr double kStartZ = -1.0;

Shape box(double x0, double x1, double y0, double y1, double z0, double z1, int layer = 0) {
  Shape s;
  s.kind = ShapeKind::kBox;
  s.layer = layer;
  s.point = v3((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2);
  s.vector = v3((x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2);
  return s;
}

// A quad from z0 to z1 across x in [-1, 1], heights given at its corners.
Shape quad(double z0, double z1, double y_left0, double y_right0, double y_left1, double y_right1) {
  Shape s;
  s.kind = ShapeKind::kMesh;
  s.vertices = {v3(-1, y_left0, z0), v3(1, y_right0, z0), v3(1, y_right1, z1), v3(-1, y_left1, z1)};
  s.indices = {0, 1, 2, 0, 2, 3};
  return s;
}

CharacterSpec character(const char *name, int limbs) {
  CharacterSpec c;
  c.name = name;
  mfp_pelvis_def_default(&c.pelvis);
  for (int l = 0; l < limbs; ++l) {
    mfp_limb_def d;
    mfp_limb_def_default(&d, l);
    d.auto_extra_ray_distance = 1;  // long rays on the ground, short in the air
    d.extra_ray_distance_max = m(0.4);
    c.limbs.push_back(d);
  }
  return c;
}

int32_t frame_at(double z) { return (int32_t)((z - kStartZ) / kSpeed * 60.0 + 0.5); }

void biped_segment(Scenario *s, const char *name, double z0, double z1, bool gap = false) {
  s->segments.push_back(Segment{name, 0, frame_at(z0), frame_at(z1), gap});
}

}  // namespace

Scenario builtin_course() {
  Scenario s;
  s.name = "built-in course";
  s.frames = frame_at(27.0);
  std::vector<Shape> &g = s.ground;

  // The biped's lane, x in [-1, 1], along +z.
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
  g.push_back(box(-1, 1, -1, 0, 24.4, 29));

  // The runner's lane, the quadruped's hill, the idler's uneven patch, the
  // turner's floor, and the climbing wall (facing +x at x = -5).
  g.push_back(box(2.5, 3.5, -1, 0, -3, 70));
  Shape hillfield;
  hillfield.kind = ShapeKind::kHeightfield;
  hillfield.point = v3(6, 0, -2);
  hillfield.cell = m(0.25);
  hillfield.columns = 17, hillfield.rows = 121;
  for (int r = 0; r < hillfield.rows; ++r) {
    for (int c = 0; c < hillfield.columns; ++c) {
      // 0.8 (1 - d^2)^2 inside the hill's 4 m radius around z = 12: no libm.
      // Offsets from the top in units of the radius: rows and columns are 1/16 of it.
      const int64_t dz = (int64_t)(r - 56) * 65536 / 16, dx = (int64_t)(c - 8) * 65536 / 16;
      const int64_t d2 = (dz * dz + dx * dx) >> 16;
      const int64_t k = d2 < 65536 ? 65536 - d2 : 0;
      hillfield.heights.push_back((mfp_fixed)((m(0.8) * ((k * k) >> 16)) >> 16));
    }
  }
  g.push_back(hillfield);
  g.push_back(box(9.5, 10.2, -1, 0.1, -1, 1));    // a block under the idler's left foot
  g.push_back(box(10.2, 10.3, -1, 0, -1, 1));
  g.push_back(box(10.3, 11.5, -1, -0.15, -1, 1));  // a dip under the right
  g.push_back(box(12.5, 14.5, -1, 0, -2, 2));
  g.push_back(box(-5.5, -5, -1, 30, -2, 2));

  biped_segment(&s, "flat", kStartZ, 3);
  biped_segment(&s, "20 deg up", 3, 6);
  biped_segment(&s, "20 deg down", 7, 10);
  biped_segment(&s, "stairs up", 11, 12.4);
  biped_segment(&s, "stairs down", 13.4, 14.8);
  biped_segment(&s, "cross slope", 16, 19);
  biped_segment(&s, "gap", 19.6, 21.2, true);
  biped_segment(&s, "boxes", 22, 24.4);

  CharacterSpec biped = character("biped", 2);
  biped.gait.start = v3(0, 0, kStartZ);
  biped.gait.speed = m(kSpeed);
  s.characters.push_back(biped);

  CharacterSpec runner = character("runner", 2);
  runner.gait.kind = GaitKind::kRun;
  runner.gait.start = v3(3, 0, -1);
  runner.gait.speed = m(2.4), runner.gait.period = m(0.7), runner.gait.lift = m(0.2);
  s.characters.push_back(runner);

  CharacterSpec quadruped = character("quadruped", 4);
  quadruped.gait.kind = GaitKind::kQuadrupedWalk;
  quadruped.gait.start = v3(8, 0, -1);
  quadruped.gait.speed = m(0.6);
  s.characters.push_back(quadruped);

  CharacterSpec climber = character("climber", 4);
  for (mfp_limb_def &d : climber.limbs) {
    d.up = v3(1, 0, 0);
    d.forward = v3(0, 1, 0);
    d.auto_extra_ray_distance = 0;
    d.extra_ray_distance = m(0.05);
  }
  climber.gait.kind = GaitKind::kClimb;
  climber.gait.start = v3(-5, 0.6, 0);
  climber.gait.speed = m(0.25), climber.gait.period = m(1.6);
  climber.rig.hip_height = m(0.5), climber.rig.body_length = m(0.8);
  Event tilt;  // halfway up, the wall leans: a new up vector for every limb
  tilt.frame = s.frames / 2, tilt.kind = EventKind::kSetUp, tilt.up = v3(1, 0.08, 0);
  climber.events.push_back(tilt);
  s.characters.push_back(climber);

  CharacterSpec idler = character("idler", 2);
  idler.gait.kind = GaitKind::kIdle;
  idler.gait.start = v3(10.25, 0, 0);
  idler.gait.period = m(3);
  idler.rig.hip_width = m(0.16);
  idler.pelvis.adjust_vertically = 1;
  idler.pelvis.damp = 1;
  idler.pelvis.max_leg_length = m(0.85);
  Event off, on;
  off.frame = s.frames / 3, off.kind = EventKind::kPelvisOff;
  on.frame = 2 * s.frames / 3, on.kind = EventKind::kPelvisOn;
  idler.events = {off, on};
  s.characters.push_back(idler);

  CharacterSpec turner = character("turner", 2);
  turner.gait.kind = GaitKind::kTurn;
  turner.gait.start = v3(13.5, 0, 0);
  turner.gait.turn_rate = m(45);
  turner.gait.lift = m(0.08);
  s.characters.push_back(turner);
  return s;
}

}  // namespace sim

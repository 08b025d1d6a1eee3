#include "course.h"

#include "course_parts.h"

namespace sim {

using namespace course_detail;

namespace {

constexpr int32_t kSettled = 60;  // frames: the limbs faded in, the body turned

// The last character's segment [first, end); with align_body, its body's
// pitch and roll held to within `degrees` of the ground's under its limbs.
void body_segment(Scenario *s, const char *name, int32_t first, int32_t end, double degrees) {
  const int32_t c = (int32_t)s->characters.size() - 1;
  Segment seg{name, c, first, end, false, s->bounds};
  if (s->characters.back().pelvis.align_body) seg.bounds.body = m(degrees);
  s->segments.push_back(seg);
}

// The climbing wall, facing +x at x = -5, is vertical up to kOverhangFrom and
// then leans out toward the climber by 6° (an overhang), a face the
// climber's root keeps to as it goes up (gait.cpp).
constexpr double kOverhangFrom = 4.0;             // m
constexpr double kTanLean = 0.10510423526567646;  // tan 6°: no libm here
constexpr double kClimbStartY = 0.6, kClimbSpeed = 0.25;  // the climber's root: m, m/s up the wall

// The frame at which the climber's root is y m high.
int32_t climber_frame_at(double y) { return (int32_t)((y - kClimbStartY) / kClimbSpeed * 60.0 + 0.5); }

// The overhang: a quad from the vertical wall's top edge up to y1, across z in [-2, 2].
Shape overhang(double y1) {
  const double x1 = -5 + (y1 - kOverhangFrom) * kTanLean;
  Shape s;
  s.kind = ShapeKind::kMesh;
  s.vertices = {v3(-5, kOverhangFrom, -2), v3(-5, kOverhangFrom, 2), v3(x1, y1, 2), v3(x1, y1, -2)};
  s.indices = {0, 1, 2, 0, 2, 3};
  return s;
}

}  // namespace

Scenario builtin_course() {
  Scenario s;
  s.name = "built-in course";
  s.frames = frame_at(27.0);
  std::vector<Shape> &g = s.ground;

  add_biped_lane(&s);

  // The runner's lane, the quadruped's hill, the idler's uneven patch, the
  // turner's floor, and the climbing wall with its overhang.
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
  g.push_back(box(-5.5, -5, -1, kOverhangFrom, -2, 2));
  g.push_back(overhang(10));
  // The rider's platform, 0.2 m high, moving along +z at 1 m/s.
  Shape platform = box(16, 18, -0.3, 0.2, -1, 1);
  platform.velocity = v3(0, 0, 1);
  g.push_back(platform);

  CharacterSpec runner = character("runner", 2);
  runner.gait.kind = GaitKind::kRun;
  runner.gait.start = v3(3, 0, -1);
  runner.gait.speed = m(2.4), runner.gait.period = m(0.7), runner.gait.lift = m(0.2);
  s.characters.push_back(runner);

  CharacterSpec quadruped = character("quadruped", 4);
  quadruped.gait.kind = GaitKind::kQuadrupedWalk;
  quadruped.gait.start = v3(8, 0, -1);
  quadruped.gait.speed = m(0.6);
  quadruped.rig.hip_width = m(0.2);  // a 0.4 m track under a 0.6 m body
  // Twice: as animated, then with the body turned to the hill (align_body).
  // The hands reach the hill's foot (z = 8) at 14 s. On the hill the body
  // follows the plane of the three or four grounded contacts, which on the
  // curved hill (and with the feet staggered by the gait) is within 5° of
  // the plane fitted through the ground under all four limbs.
  const int32_t hill = 13 * 60;
  for (int aligned = 0; aligned < 2; ++aligned) {
    quadruped.name = aligned ? "quadruped 2.0" : "quadruped";
    quadruped.pelvis.align_body = aligned;
    s.characters.push_back(quadruped);
    body_segment(&s, "flat", kSettled, hill, 0.01);
    body_segment(&s, "hill", hill, s.frames, 5);
  }

  CharacterSpec climber = character("climber", 4);
  for (mfp_limb_def &d : climber.limbs) {
    d.up = v3(1, 0, 0);
    d.forward = v3(0, 1, 0);
    d.auto_extra_ray_distance = 0;
    d.extra_ray_distance = m(0.05);
  }
  climber.gait.kind = GaitKind::kClimb;
  climber.gait.start = v3(-5, kClimbStartY, 0);
  climber.gait.speed = m(kClimbSpeed), climber.gait.period = m(1.6);
  climber.gait.lift = m(0.2);  // the hands, nearer the overhang than the feet, still leave it in a swing
  climber.rig.hip_height = m(0.5), climber.rig.body_length = m(0.8);
  // The body follows the wall; its up vectors stay +x, the vertical wall's normal.
  climber.pelvis.align_body = 1;
  s.characters.push_back(climber);
  // Every ray of the climber's is on the vertical wall while the hands'
  // highest (0.8 m up the body, half a stride and a 0.22 m foot further)
  // is under the overhang, and every contact on the overhang once the feet's
  // lowest (half a stride under the root) is over its edge. On one plane the
  // body lies on it exactly; over the kink it follows the plane of the three
  // or four contacts on two faces, a few degrees off the plane fitted
  // through the ground under all four limbs.
  const double half_stride = kClimbSpeed * 1.6 * 0.75 / 2;  // speed * period * duty / 2: 0.15 m
  const int32_t kink = climber_frame_at(kOverhangFrom - 0.8 - half_stride - 0.22);
  const int32_t over = climber_frame_at(kOverhangFrom + half_stride) + kSettled / 4;  // and the last turn done
  body_segment(&s, "wall", kSettled, kink, 0.01);
  body_segment(&s, "kink", kink, over, 5);
  body_segment(&s, "overhang", over, s.frames, 0.02);  // a few of body_rotation's Q16 steps (0.0017°)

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

  CharacterSpec rider = character("rider", 2);  // standing on the moving platform, carried with it
  rider.gait.kind = GaitKind::kIdle;
  rider.gait.start = v3(17, 0.2, 0);
  rider.gait.period = m(3);
  rider.gait.carry = v3(0, 0, 1);
  s.characters.push_back(rider);

  add_stander(&s);
  return s;
}

}  // namespace sim

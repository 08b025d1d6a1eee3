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

}  // namespace

Scenario builtin_course() {
  Scenario s;
  s.name = "built-in course";
  s.frames = frame_at(27.0);
  std::vector<Shape> &g = s.ground;

  add_biped_lane(&s);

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
  climber.gait.start = v3(-5, 0.6, 0);
  climber.gait.speed = m(0.25), climber.gait.period = m(1.6);
  climber.rig.hip_height = m(0.5), climber.rig.body_length = m(0.8);
  Event tilt;  // halfway up, the wall leans: a new up vector for every limb
  tilt.frame = s.frames / 2, tilt.kind = EventKind::kSetUp, tilt.up = v3(1, 0.08, 0);
  climber.events.push_back(tilt);
  climber.pelvis.align_body = 1;  // the body follows the wall, not the limbs' up vector
  s.characters.push_back(climber);
  // On the flat wall every plane of contacts is the wall's: the body on it exactly.
  body_segment(&s, "wall", kSettled, tilt.frame, 0.01);
  body_segment(&s, "leaning wall", tilt.frame + kSettled / 2, s.frames, 0.01);  // half a second after the lean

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

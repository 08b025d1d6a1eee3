// The golden scenario "body": 2.0's pelvis settings, four characters side by side on the
// reference ground. Body alignment (align_body) turns a quadruped walking onto a 15 degree hill
// and standing on it, a second one (turning at 45 degrees a second, limited to 6 degrees) along a
// 10 degree cross slope, and a climber moving up a wall onto its leaning top; a biped idling over
// a dip has its pelvis offset capped (max_offset) and damped over 0.4 s (damp_time). The second
// quadruped's alignment is switched off and on again (mfp_set_pelvis_def), and its state saved
// and loaded back while it turns.
#include <math.h>

#include <memory>
#include <vector>

#include "scenario_kit.h"
#include "scenarios.h"
#include "trace_io.h"

namespace trace {
namespace {

constexpr int kFrames = 420;
constexpr double kHill = 15, kCrossSlope = 10, kLean = 20;  // degrees
constexpr double kHillX = -3, kSlopeX = 3;                  // the quadrupeds' lanes, along +z
constexpr double kIdlerZ = 12, kWallZ = 20;                 // the biped's spot, the climber's lane
constexpr double kStop = 220 / 60.0;                        // s: the first quadruped stands from then on
// The second quadruped's calls: alignment off, on again, then a save and a load while it turns.
constexpr int kAlignOff = 200, kAlignOn = 260, kSave = 263, kLoad = 268;

double tan_degrees(double d) { return tan(d * M_PI / 180); }

// Where the climber's wall is at height y: x = 1 up to y = 2, then leaning away from it.
double wall_x(double y) { return 1 + (y > 2 ? (y - 2) * tan_degrees(kLean) : 0); }

// The hill lane (flat to z = 1, the hill over z 1..4, flat on top), the cross-slope lane
// (falling toward +x), the idler's floor with a dip under its right foot and a block under its
// left, and the climber's wall. False when a ground call fails.
bool body_course(mfp_ground *g) {
  const double top = 3 * tan_degrees(kHill), drop = 1.5 * tan_degrees(kCrossSlope);
  box(g, kHillX - 1.5, kHillX + 1.5, -1, 0, -3, 1);
  bool ok = quad(g, v3(kHillX - 1.5, 0, 1), v3(kHillX + 1.5, 0, 1), v3(kHillX + 1.5, top, 4), v3(kHillX - 1.5, top, 4));
  box(g, kHillX - 1.5, kHillX + 1.5, top - 1, top, 4, 8);
  ok = ok && quad(g, v3(kSlopeX - 1.5, drop, -3), v3(kSlopeX + 1.5, -drop, -3), v3(kSlopeX + 1.5, -drop, 8),
                  v3(kSlopeX - 1.5, drop, 8));
  box(g, -1, 0.05, -1, 0, kIdlerZ - 2, kIdlerZ + 2);
  box(g, 0.4, 1, -1, 0, kIdlerZ - 2, kIdlerZ + 2);
  box(g, 0.05, 0.4, -1, -0.25, kIdlerZ - 2, kIdlerZ + 2);        // the dip
  box(g, -0.4, -0.05, 0, 0.12, kIdlerZ - 0.5, kIdlerZ + 0.5);    // the block
  box(g, 1, 2, -1, 2, kWallZ - 2, kWallZ + 2);
  const double lean_x = wall_x(6);
  return ok &&
         quad(g, v3(1, 2, kWallZ - 2), v3(1, 2, kWallZ + 2), v3(lean_x, 6, kWallZ + 2), v3(lean_x, 6, kWallZ - 2));
}

// Every limb: a fixed 0.4 m of extra ray (the animation keeps the feet level with the root's
// ground, the ground under a hand can be 16 cm off that), and the leg solved.
void tune_body_limb(mfp_limb_def *d) {
  d->auto_extra_ray_distance = 0;
  d->extra_ray_distance = f(0.4);
  d->solve_leg = 1;
  d->leg_soften = f(0.1);
}

void tune_climber_limb(mfp_limb_def *d) {
  tune_body_limb(d);
  d->up = v3(-1, 0, 0);
  d->forward = v3(0, 1, 0);
}

mfp_pelvis_def aligned_pelvis() {
  mfp_pelvis_def p;
  mfp_pelvis_def_default(&p);
  p.align_body = 1;
  return p;
}

// The second quadruped's pelvis: a slower turn, limited to less than its slope.
mfp_pelvis_def slow_limited_pelvis(int align_body) {
  mfp_pelvis_def p = aligned_pelvis();
  p.align_body = align_body;
  p.align_speed = f(45);
  p.align_limit = f(6);
  return p;
}

std::vector<CharacterSetup> body_characters() {
  CharacterSetup hill = character(4, tune_body_limb);
  hill.pelvis = aligned_pelvis();
  hill.pelvis.adjust_vertically = 1;
  hill.pelvis.max_leg_length = f(0.74);  // the back legs lower the pelvis on the flat
  CharacterSetup slope = character(4, tune_body_limb);
  slope.pelvis = slow_limited_pelvis(1);
  CharacterSetup idler = character(2, tune_body_limb);
  idler.pelvis = aligned_pelvis();  // a biped: it stays upright
  idler.pelvis.adjust_vertically = 1;
  idler.pelvis.damp = 1;
  idler.pelvis.damp_time = f(0.4);
  idler.pelvis.max_offset = f(0.06);  // the dip asks for more
  CharacterSetup climber = character(4, tune_climber_limb);
  climber.pelvis = aligned_pelvis();
  return {hill, slope, idler, climber};
}

// A quadruped's frame: its gait at time t (held, with every foot down, from stop on), the root at
// the body's centre, hip height half-way between the hips, which the body turns about.
void quadruped_frame(Gait g, mfp_ground *ground, double t, double stop, double *root_y, mfp_frame_input *in) {
  if (t > stop) t = stop, g.lift = 0;
  walk(g, ground, t, root_y, in);
  in->root_position = v3(g.x, *root_y + g.hip, g.z0 + g.speed * t + 0.3);
}

// The idler: the pelvis scenario's swaying stance over the dip, its hips bobbing.
void idler_frame(double t, mfp_frame_input *in) {
  in->root_position = v3(0, 0, kIdlerZ);
  for (int l = 0; l < 2; ++l) {
    const double x = l ? 0.2 : -0.2, z = kIdlerZ + 0.2 * sin(2 * M_PI * t / 8 + l);
    in->limbs[l].foot_position = v3(x, 0.08, z);
    in->limbs[l].foot_rotation = yaw(10 * sin(t));
    in->limbs[l].knee_position = v3(x, 0.5, z + 0.05);
    in->limbs[l].hip_position = v3(x * 0.6, 0.9 + 0.08 * sin(2 * M_PI * t / 3), kIdlerZ);
  }
}

// The climber: wall_climb's gait up +y, its root 0.4 m off the wall at the root's height (so on
// the leaning part the hands reach farther than the feet).
void climber_frame(double t, mfp_frame_input *in) {
  static const double kOffsets[4] = {0, 0.5, 0.25, 0.75};
  const double speed = 0.3, period = 1.6, stride = speed * period / 2, y = 1 + speed * t, x = wall_x(y) - 0.4;
  in->root_position = v3(x, y, kWallZ);
  for (int l = 0; l < 4; ++l) {
    const double p = fmod(t / period + kOffsets[l], 1.0), q = 2 * p - 1;
    const double local = p < 0.5 ? stride / 2 - stride * 2 * p : -stride / 2 + stride * q;
    const double off = p < 0.5 ? 0 : 0.3 * q * (1 - q);  // away from the wall while it reaches
    const double z = kWallZ + (l % 2 ? 0.15 : -0.15), reach = l < 2 ? -0.4 : 0.4;
    mfp_limb_pose &pose = in->limbs[l];
    pose.foot_position = v3(x + 0.32 - off, y + reach + local, z);
    pose.foot_rotation = kIdentity;
    pose.knee_position = v3(x + 0.15 - off, y + reach / 2 + local, z);
    pose.hip_position = v3(x, y + reach / 4, z);
  }
}

void slope_calls(int frame, std::vector<Call> *calls) {
  Call c{0, 1};
  switch (frame) {
    case kAlignOff:
    case kAlignOn:
      c.op = TRACE_OP_SET_PELVIS_DEF;
      c.pelvis_def = slow_limited_pelvis(frame == kAlignOn);
      break;
    case kSave: c.op = TRACE_OP_SAVE_STATE; break;
    case kLoad: c.op = TRACE_OP_LOAD_STATE; break;  // back to 3 steps into the turn, from 8
    default: return;
  }
  calls->push_back(c);
}

Scenario body() {
  Scenario s;
  s.name = "body";
  s.frames = kFrames;
  mfp_ground_create(nullptr, &s.ground);
  if (!body_course(s.ground)) *s.failure = "building the course failed";
  s.characters = body_characters();
  mfp_ground *ground = s.ground;
  auto root_y = std::make_shared<std::vector<double>>(2, 0.0);
  s.inputs = [ground, root_y](int frame, std::vector<mfp_frame_input> *inputs) {
    const double t = frame / 60.0;
    Gait hill, slope;
    hill.limbs = slope.limbs = 4;
    hill.hip = slope.hip = 0.8;  // the legs bend a little on flat ground
    hill.x = kHillX, hill.speed = 0.6, hill.z0 = -0.2;
    slope.x = kSlopeX, slope.speed = 0.5;
    for (mfp_frame_input &in : *inputs) in = empty_input();
    quadruped_frame(hill, ground, t, kStop, &(*root_y)[0], &(*inputs)[0]);
    quadruped_frame(slope, ground, t, 1e9, &(*root_y)[1], &(*inputs)[1]);
    idler_frame(t, &(*inputs)[2]);
    climber_frame(t, &(*inputs)[3]);
  };
  s.calls = slope_calls;
  return s;
}

}  // namespace

GoldenScenario body_scenario() { return {"body", body}; }

}  // namespace trace

// A simulator scenario: ground, characters with their rigs, gaits and timed
// events, duration and step, and the segments the summary reports. The
// built-in course (course.cpp) and JSON files (scenario_json.cpp) both
// produce one; the runner (run.cpp) plays it through the public C API.
// All quantities are fixed point so that a run is the same on every machine.
#pragma once

#include <stdint.h>

#include <string>
#include <vector>

#include "mfp.h"

namespace sim {

enum class ShapeKind { kPlane, kBox, kHeightfield, kMesh };

struct Shape {
  ShapeKind kind = ShapeKind::kPlane;
  int32_t layer = 0;
  mfp_vec3 point{};         // plane: a point; box: centre; heightfield: origin
  mfp_vec3 vector{};        // plane: normal; box: half extents
  mfp_quat rotation{0, 0, 0, MFP_FIXED_ONE};  // box
  mfp_fixed cell = 0;       // heightfield cell size
  int32_t columns = 0, rows = 0;
  std::vector<mfp_fixed> heights;  // heightfield, rows * columns
  std::vector<mfp_vec3> vertices;  // mesh
  std::vector<int32_t> indices;    // mesh, triples
  // m/s: a moving platform. Each frame after the first the run moves the
  // shape by velocity * dt (mfp_ground_move_shape), and its hits report it
  // (mfp_ground_set_velocity).
  mfp_vec3 velocity{};
};

enum class GaitKind { kWalk, kRun, kIdle, kTurn, kQuadrupedWalk, kClimb };

// A deterministic procedural animation of the character's FK pose.
struct Gait {
  GaitKind kind = GaitKind::kWalk;
  mfp_vec3 start{};               // root position at t = 0 (the root follows the ground's height)
  mfp_fixed heading = 0;          // degrees about +Y; 0 walks along +Z
  mfp_fixed speed = 78643;        // m/s along the heading (climb: up the wall)
  mfp_fixed period = MFP_FIXED_ONE;  // s per full cycle
  mfp_fixed lift = 7864;          // m, swing apex
  mfp_fixed slide = 0;            // 0..1 of a stride the stance foot skates (tests planting)
  mfp_fixed turn_rate = 0;        // degrees per second (turn in place)
  mfp_vec3 carry{};               // m/s: the whole pose moves at this velocity too (riding a platform)
};

// Body proportions of the FK rig.
struct Rig {
  mfp_fixed hip_height = 58982;   // 0.9 m: hip above the ankle at rest
  mfp_fixed knee_height = 29491;  // 0.45 m
  mfp_fixed hip_width = 7864;     // 0.12 m: half the stance width
  mfp_fixed body_length = 39322;  // 0.6 m: hands ahead of the feet (quadrupeds)
  mfp_fixed ankle_drop = 1311;    // 0.02 m: the animation's stance ankle sits this low
};

enum class EventKind { kEnablePlant, kDisablePlant, kPelvisOn, kPelvisOff, kSetUp, kSetActive };

struct Event {
  int32_t frame = 0;
  EventKind kind = EventKind::kEnablePlant;
  int32_t limb = -1;          // -1: every limb (plant, up, activation)
  mfp_fixed speed = MFP_FIXED_ONE;  // plant blend speed
  mfp_vec3 up{0, MFP_FIXED_ONE, 0};
  int32_t active = 1;
};

struct CharacterSpec {
  std::string name;
  Rig rig;
  Gait gait;
  uint32_t layer_mask = 0xFFFFFFFFu;
  mfp_pelvis_def pelvis{};           // mfp_pelvis_def_default first
  std::vector<mfp_limb_def> limbs;   // mfp_limb_def_default first
  std::vector<Event> events;         // by frame
};

// What mfp-sim --check holds a segment to, on the measures of measures.h
// and body_tilt.h. kUnbounded leaves a measure unchecked: by default the
// sole, the pop and the body, since Mec's own placement (every 2.0 setting at
// its default) sinks a heel on a slope, pops over a stair lip and keeps the
// body as animated by design; a scenario bounds them where its settings
// should do better. A plant must always hold.
constexpr mfp_fixed kUnbounded = INT32_MAX;
struct Bounds {
  mfp_fixed sole = kUnbounded;  // m: the deepest sole corner under, and the lowest one over, the ground
  mfp_fixed pop = kUnbounded;   // m/s: the placed ankle's speed along up beyond the animation's
  int32_t stretch = 0;          // limb-frames where a solved leg fell short of its target
  mfp_fixed skate = 66;         // 0.001 m: a holding plant's drift over the surface under it
  mfp_fixed body = kUnbounded;  // degrees: the body's pitch and roll from the ground's under the limbs
};

// A stretch of the run the summary reports on: one character, a frame range.
struct Segment {
  std::string name;
  int32_t character = 0;
  int32_t first_frame = 0, end_frame = 0;  // [first, end)
  bool expect_fk = false;                  // a gap: the feet should fall back to FK
  Bounds bounds;
};

// Files a run writes unless the command line names others; empty: none.
struct Outputs {
  std::string svg, csv, record;
};

struct Scenario {
  std::string name;
  Outputs outputs;
  mfp_fixed dt = 1092;  // 1/60 s
  int32_t frames = 0;
  std::vector<Shape> ground;
  std::vector<CharacterSpec> characters;
  std::vector<Segment> segments;  // empty: one per character, whole run
  Bounds bounds;                  // segments start from these (and the implicit ones keep them)
};

}  // namespace sim

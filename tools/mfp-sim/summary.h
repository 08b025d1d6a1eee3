// The per-segment summary of a run, and the bounds a good run meets.
#pragma once

#include <stdio.h>

#include <string>
#include <vector>

#include "run.h"
#include "scenario.h"

namespace sim {

struct SegmentSummary {
  std::string name;
  std::string character;
  int32_t frames = 0;
  double grounded_percent = 0;  // of active limb-frames
  // What a player would see (measures.h), the worst over the segment's limb-frames:
  double sole_sink = 0;         // m: the deepest sole corner under the ground
  double sole_gap = 0;          // m: the lowest sole corner over the ground
  double pop = 0;               // m/s: the placed ankle's speed along up beyond the animation's
  int32_t stretch_frames = 0;   // limb-frames where a solved leg did not reach its target
  double skate = 0;             // m: a holding plant's drift over the surface under it
  // The body against the ground under the limbs (body_tilt.h), the worst over the segment's frames:
  bool body_measured = false;   // on some frame (three limbs or more found ground)
  double ground_pitch = 0, ground_roll = 0;  // degrees: the ground's steepest slopes, along and across
  double pitch_off = 0, roll_off = 0;        // degrees: the body's pitch and roll furthest from the ground's
  double body_off = 0;          // degrees: the larger of pitch_off and roll_off (what the body bound holds)
  double pelvis_min = 0, pelvis_max = 0;  // m, the pelvis offset's y
  double rays_per_step = 0;     // the character's, mean
  double microseconds_per_step = 0;  // the whole batch's mean wall time
  int32_t fk_limb_frames = 0;   // active limb-frames at IK weight 0
  bool expect_fk = false;
  Bounds bounds;                // the segment's, for --check
};

// One summary per segment (one per character when the scenario names none).
std::vector<SegmentSummary> summarize(const Scenario &s, const RunRecord &r);

void print_summary(FILE *out, const Scenario &s, const RunRecord &r, const std::vector<SegmentSummary> &rows);

// Each row within its segment's bounds (sole sink and gap, pop, stretch,
// skate, body), and a segment expecting FK (a gap) with feet at IK weight 0.
// Prints each violation; true when there are none.
bool check_bounds(FILE *out, const std::vector<SegmentSummary> &rows);

}  // namespace sim

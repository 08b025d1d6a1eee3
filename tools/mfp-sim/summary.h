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
  double worst_ankle_error = 0; // m, over measured frames
  double planted_drift = 0;     // m: the farthest a planted, fully placed foot moved from where it planted
  double pelvis_min = 0, pelvis_max = 0;  // m, the pelvis offset's y
  double rays_per_step = 0;     // the character's, mean
  double microseconds_per_step = 0;  // the whole batch's mean wall time
  int32_t fk_limb_frames = 0;   // active limb-frames at IK weight 0
  bool expect_fk = false;
};

// One summary per segment (one per character when the scenario names none).
std::vector<SegmentSummary> summarize(const Scenario &s, const RunRecord &r);

void print_summary(FILE *out, const Scenario &s, const RunRecord &r, const std::vector<SegmentSummary> &rows);

// The stated bounds (README, "Reading the demo"): ankle error and planted
// drift at most 1 mm; a segment expecting FK (a gap) has feet at IK weight 0.
// Prints each violation; true when there are none.
bool check_bounds(FILE *out, const std::vector<SegmentSummary> &rows);

constexpr double kAnkleErrorBound = 0.001;
constexpr double kPlantedDriftBound = 0.001;

}  // namespace sim

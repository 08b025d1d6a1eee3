// What a player would see, measured from a run's output against the
// reference ground, independently of how mfp placed the foot: no placement
// rule of the library is re-applied, only the output, the FK input, the
// limb's settings and mfp_ground_raycast, probed straight down along the
// limb's up.
//
// - sole: how far the sole's corners are under or over the ground;
// - pop: how fast the placed ankle moves along up beyond the FK ankle;
// - stretch: frames where a solved leg did not reach its target;
// - skate: how far a planted foot drifts over the surface under it.
//
// Floating point is fine here: these only report on a finished step.
#pragma once

#include "mfp.h"
#include "run.h"
#include "scenario.h"

namespace sim {

// The sole's corners under or over the ground, in metres (both >= 0).
struct SoleMeasure {
  bool measured = false;  // at least one corner found ground under it
  double sink = 0;        // the deepest corner's depth under the ground
  double gap = 0;         // the lowest corner's height over the ground (0 when any corner is under)
};

// The sole is the rectangle foot_height under the placed ankle, from the
// ankle to foot_length forward and foot_half_width to each side, in the
// placed foot's frame. That frame is the FK heading frame (right r, up U,
// forward fy: fy the FK foot's R * forward flattened onto the plane normal
// to U, or the root's Q * forward when the foot points along U; r = U x fy)
// turned by ik_rotation * inverse(R), the rotation the placement added to
// the animation. A foot that mfp placed flat on flat ground keeps
// ik_rotation = R, so its sole is exactly foot_height under the ankle.
//
// Under each corner the ground is probed straight down along U from half a
// metre above it. A corner's depth is its distance to the surface (the
// height along U times the probed normal's cosine with U), so on a plane it
// is the distance to the plane. Corners with no ground under them are left
// out.
SoleMeasure measure_sole(mfp_ground *ground, const LimbFrame &limb, const mfp_limb_def &def, mfp_quat root_rotation);

// The velocity (m/s) of the surface straight under point along up (the
// probe's surface_velocity), zero when nothing is under it.
mfp_vec3 surface_velocity_under(mfp_ground *ground, mfp_vec3 point, mfp_vec3 up);

// Fills every limb-frame's pop, stretched and skate from the frames before
// it (the record's own fields: ik, fk, up, flags, weights, surface_shift).
void measure_motion(const Scenario &s, RunRecord *r);

}  // namespace sim

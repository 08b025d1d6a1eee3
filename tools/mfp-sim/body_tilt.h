// The body against the ground under the limbs: how far body_rotation's
// pitch and roll are from the ground's, measured from a step's output and
// the reference ground without re-applying mfp's own rule (align_body's
// normal of the contact midpoints).
//
// - The frame: U the limbs' mean up vector; f the spine (the root's rotation
//   applied to the first limb's forward) flattened onto the plane normal to
//   U; s = U x f, across.
// - The ground: under each active limb's placed ankle the reference ground
//   is probed straight down along the limb's up, and a plane is fitted
//   through the points by least squares, height along U against the
//   position along f and s. Its slopes along f and s, as angles, are the
//   ground's pitch and roll.
// - The body: body_rotation turns U to U'; the plane normal to U' has the
//   body's pitch and roll, its slopes along f and s.
//
// A body turned exactly onto a planar ground has the ground's pitch and roll;
// one left as animated (the identity) has 0 and 0.
//
// Floating point is fine here: this only reports on a finished step.
#pragma once

#include "mfp.h"
#include "run.h"
#include "scenario.h"
#include "svg/geometry.h"

namespace sim {

// The frame's U: the normalised mean of the limbs' up vectors (zero when they cancel).
svg_detail::V3 mean_limb_up(const CharacterFrame &frame, const CharacterSpec &spec);
// The animated spine's direction: the root's rotation applied to the first limb's forward.
svg_detail::V3 animated_spine(const CharacterFrame &frame, const CharacterSpec &spec);

// Not measured when fewer than three active limbs find ground under them, when
// those points are in a line across the frame, or when the spine is along U.
BodyTilt measure_body_tilt(mfp_ground *ground, const CharacterFrame &frame, const CharacterSpec &spec);

}  // namespace sim

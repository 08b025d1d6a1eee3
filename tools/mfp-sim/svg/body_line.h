// The side view's body layer, for characters whose pelvis has align_body:
// now and then along the run, the character's back as mfp turned it
// (body_rotation about the root, as the leg solve turns the FK chains) and,
// for comparison, as animated.
#pragma once

#include "mfp.h"
#include "panel.h"
#include "plot.h"
#include "view.h"

namespace sim {
namespace svg_detail {

// The back at one frame, in world space.
struct Back {
  V3 hips, shoulders;
};

// True when t's character has align_body (and limbs to take its up from).
bool draws_body(const Track &t);

// Frame f's back: hips = root + U * hip height, shoulders = hips + spine *
// length (U the limbs' mean up; spine = root_rotation * the first limb's
// forward; length the rig's body_length, or its hip height when that is 0);
// turned by body_rotation about the root when `turned`; then moved by the
// pelvis offset.
Back back_at(const Track &t, int f, bool turned);

// Into the body layer: both backs every so often. Along the walk they are
// drawn in the side view's own coordinates (so with its vertical
// exaggeration, parallel to the terrain); over time, about the root's point
// of the plot, with the same scale both ways (the back 48 px long, so that its
// angles are true), across the page along the spine's horizontal part (or
// up's, for a climber), beside the surface under the animated back (probed in
// ground along -up from its hips and its shoulders: a climber's wall, which
// the vertical rays of the terrain layer do not show).
void draw_body_lines(const Track &t, const View &view, const Plot &side, mfp_ground *ground, Panel *panel);

}  // namespace svg_detail
}  // namespace sim

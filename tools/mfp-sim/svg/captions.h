// The text of a character's block, in the labels layer: its title, the
// captions under its two views and one figure line per limb. Each is drawn
// at the given y; the block's layout (character.cpp) spaces them.
#pragma once

#include <string>

#include "extents.h"
#include "view.h"

namespace sim {
namespace svg_detail {

// "Character 0: name (walk, 1.00 m/s, heading 0°, 2 limbs)".
void draw_character_title(const Track &t, double y, std::string *labels);

// What the side view shows: its mode and vertical scale, and the pelvis;
// and over time, how the backs are drawn (a second line). Returns the height
// taken, the gap before the top view included.
double draw_side_caption(const Track &t, const View &view, const Extents &e, double exaggeration, double y,
                         std::string *labels);

// What the top view shows, and its scale across when that is not 1.
void draw_top_caption(const View &view, double across_scale, double y, std::string *labels);

// Each limb's plants, grounded share, worst sole (sink or gap) and pop in its colour,
// packed into lines from y; returns the last line's y.
double draw_limb_figures(const Track &t, const View &view, const Extents &e, double y, std::string *labels);

}  // namespace svg_detail
}  // namespace sim

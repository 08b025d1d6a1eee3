// The segments layer: the scenario's named stretches of a character's run
// (Scenario::segments) as alternating bands and boundaries on the side view,
// their names above it, and the same boundaries on the top view.
#pragma once

#include <string>
#include <vector>

#include "../scenario.h"
#include "plot.h"
#include "view.h"

namespace sim {
namespace svg_detail {

// A segment of one character, its frames clamped to the run: [first, last].
struct SegmentSpan {
  std::string name;
  int first, last;
  bool fk;  // a gap: the feet should fall back to FK
};

// Character c's segments that overlap the run's `frames` frames.
std::vector<SegmentSpan> segments_of(const Scenario &s, int c, int frames);

struct SegmentMarks {
  std::string bands;           // for the side view's axes, under the grid
  std::vector<double> bounds;  // the boundaries' pixel x, sorted
};

// Draws the names and boundaries on the side plot into *layer, and returns
// the bands (drawn with the axes) and the boundaries for the top view.
SegmentMarks draw_side_segments(const std::vector<SegmentSpan> &segs, const Track &t, const View &view,
                                const Plot &side, std::string *layer);

// The boundaries as dashed vertical lines across plot p (none if none).
void draw_segment_bounds(const std::vector<double> &bounds, const Plot &p, std::string *layer);

}  // namespace svg_detail
}  // namespace sim

// One character's block (character.h): the two plots' layout, and the
// layers drawn in order (svg_segments, svg_terrain, svg_limb_paths,
// svg_body_line, svg_footprints, svg_captions).
#include "character.h"

#include <algorithm>
#include <vector>

#include "body_line.h"
#include "captions.h"
#include "extents.h"
#include "footprints.h"
#include "limb_paths.h"
#include "plot.h"
#include "segments.h"
#include "style.h"
#include "terrain.h"
#include "view.h"

namespace sim {
namespace svg_detail {
namespace {

// A plot and how much one axis is stretched against the other.
struct ScaledPlot {
  Plot plot;
  double scale = 1;  // side view: vertical exaggeration; top view: across scale (distance mode)
};

// The side view at y: full width; in distance mode its height follows the
// data (within limits), which sets the vertical exaggeration.
ScaledPlot side_plot(const View &view, const Extents &e, double y, const std::string &clip) {
  const Range &xr = e.side_x, &yr = e.side_y;
  const double sx = kPlotW / (xr.hi - xr.lo);
  double side_h = 260;
  ScaledPlot side;
  if (!view.by_time) {
    side_h = std::max(240.0, std::min(340.0, (yr.hi - yr.lo) * sx));
    side.scale = side_h / (yr.hi - yr.lo) / sx;
  }
  side.plot = make_plot(kLeft, y, kPlotW, side_h, xr.lo, xr.hi, yr.lo, yr.hi, clip);
  return side;
}

// The top view at y. In distance mode it shares the side view's x axis, its
// height following the data across (within limits); over time it is drawn
// to scale. Across the walk, "right" (mfp's side axis) points down the page.
ScaledPlot top_plot(const View &view, const Extents &e, double y, const std::string &clip) {
  const Range &xr = e.side_x;
  Range vr = e.across, tu = e.along;
  vr.pad(0.12, 0.5);
  ScaledPlot top;
  if (!view.by_time) {
    const double sx = kPlotW / (xr.hi - xr.lo);
    const double h = std::max(80.0, std::min(200.0, (vr.hi - vr.lo) * sx));
    top.plot = make_plot(kLeft, y, kPlotW, h, xr.lo, xr.hi, vr.lo, vr.hi, clip);
    top.scale = h / (vr.hi - vr.lo) / sx;
  } else {
    tu.pad(0.15, 1.0);
    const double scale = std::min(kPlotW / (tu.hi - tu.lo), 200.0 / (vr.hi - vr.lo));
    top.plot = make_plot(kLeft, y, (tu.hi - tu.lo) * scale, (vr.hi - vr.lo) * scale, tu.lo, tu.hi, vr.lo, vr.hi, clip);
  }
  std::swap(top.plot.y.p0, top.plot.y.p1);
  return top;
}

const char *top_x_title(const View &view) {
  return !view.by_time ? "distance along the walk (m)" : view.up_vertical ? "along the heading (m)" : "forward on the surface (m)";
}

}  // namespace

void draw_character(const Scenario &s, const RunRecord &r, int c, mfp_ground *ground, double *cursor, Panel *panel,
                    std::string *defs) {
  const Track t(s, r, c);
  const View view = make_view(t, d(s.dt));
  const Extents e = measure_extents(t, view);
  std::string &labels = panel->side[kLabels];

  double y = *cursor;
  draw_character_title(t, y, &labels);
  y += 22;
  const std::vector<SegmentSpan> segs = segments_of(s, c, t.frames);
  y += segs.empty() ? 0 : 28;  // two rows of segment names over the side view

  panel->side_clip = "side-" + std::to_string(c);
  const ScaledPlot side = side_plot(view, e, y, panel->side_clip);
  define_clip(side.plot, defs);
  const SegmentMarks marks = draw_side_segments(segs, t, view, side.plot, &panel->side[kSegments]);
  draw_axes(side.plot, view.by_time ? "time (s)" : "distance along the walk (m)", "height (m)", marks.bands,
            &panel->side[kAxes]);
  draw_terrain(t, view, e, side.plot, ground, &panel->side[kTerrain]);
  draw_limb_paths(t, view, side.plot, panel);
  draw_pelvis(t, view, e, side.plot, panel);
  draw_body_lines(t, view, side.plot, ground, panel);
  y += side.plot.h + 32;
  y += draw_side_caption(t, view, e, side.scale, y, &labels);

  panel->top_clip = "top-" + std::to_string(c);
  const ScaledPlot top = top_plot(view, e, y, panel->top_clip);
  define_clip(top.plot, defs);
  draw_axes(top.plot, top_x_title(view), "across (m)", std::string(), &panel->top[kAxes]);
  if (!view.by_time) draw_segment_bounds(marks.bounds, top.plot, &panel->top[kSegments]);
  draw_footprints(t, view, top.plot, &panel->top[kFootprints]);
  y += top.plot.h + 32;
  draw_top_caption(view, top.scale, y, &labels);
  y += 16;
  y = draw_limb_figures(t, view, e, y, &labels);
  y += 30;
  *cursor = y;
}

}  // namespace svg_detail
}  // namespace sim

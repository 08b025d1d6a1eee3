// The segments layer (segments.h).
#include "segments.h"

#include <algorithm>

#include "text.h"

namespace sim {
namespace svg_detail {

std::vector<SegmentSpan> segments_of(const Scenario &s, int c, int frames) {
  std::vector<SegmentSpan> segs;
  for (const Segment &sg : s.segments) {
    if (sg.character != c) continue;
    const int first = std::max(0, std::min(frames - 1, sg.first_frame));
    const int last = std::max(first, std::min(frames - 1, sg.end_frame - 1));
    if (sg.end_frame <= sg.first_frame || sg.first_frame >= frames) continue;
    segs.push_back(SegmentSpan{sg.name, first, last, sg.expect_fk});
  }
  return segs;
}

SegmentMarks draw_side_segments(const std::vector<SegmentSpan> &segs, const Track &t, const View &view,
                                const Plot &side, std::string *layer) {
  // A segment spans from its first frame to the one after its last.
  auto seg_x0 = [&](const SegmentSpan &sg) { return view.side_x(sg.first, t.at(sg.first).root); };
  auto seg_x1 = [&](const SegmentSpan &sg) {
    const int e = std::min(t.frames - 1, sg.last + 1);
    return view.side_x(e, t.at(e).root);
  };
  SegmentMarks marks;
  for (size_t i = 0; i < segs.size(); ++i) {
    double a = side.x.at(seg_x0(segs[i])), b = side.x.at(seg_x1(segs[i]));
    if (a > b) std::swap(a, b);
    if (i % 2 == 1)
      appendf(&marks.bands, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"#f0f0f4\"/>\n", a,
              side.top, b - a, side.h);
    marks.bounds.push_back(a);
    marks.bounds.push_back(b);
    // Names alternate between two rows, so that neighbours do not overlap.
    std::string name = segs[i].name + (segs[i].fk ? " (FK expected)" : "");
    const double mid = std::max(side.left + 4, std::min(side.left + side.w - 4, (a + b) / 2));
    appendf(layer, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-size=\"11\" fill=\"#333366\">%s</text>\n",
            mid, side.top - (i % 2 == 0 ? 17 : 5), xml(name).c_str());
  }
  std::sort(marks.bounds.begin(), marks.bounds.end());
  draw_segment_bounds(marks.bounds, side, layer);
  return marks;
}

void draw_segment_bounds(const std::vector<double> &bounds, const Plot &p, std::string *layer) {
  if (bounds.empty()) return;
  std::string path;
  for (size_t i = 0; i < bounds.size(); ++i) {
    if (i > 0 && bounds[i] - bounds[i - 1] < 1.5) continue;  // one line where two segments meet
    appendf(&path, "M%.2f %.2fV%.2f", bounds[i], p.top, p.top + p.h);
  }
  appendf(layer, "<path d=\"%s\" stroke=\"#5555aa\" stroke-width=\"1\" stroke-dasharray=\"5,3\" fill=\"none\"/>\n",
          path.c_str());
}

}  // namespace svg_detail
}  // namespace sim

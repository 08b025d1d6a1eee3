// The side view's limb and pelvis layers (limb_paths.h).
#include "limb_paths.h"

#include "polyline.h"
#include "style.h"
#include "text.h"

namespace sim {
namespace svg_detail {
namespace {

// Limb l's marks, each group in its colour and named after it.
void draw_limb(const Track &t, const View &view, const Plot &side, int l, Panel *panel) {
  Polyline fk, ik;
  double last_cx = -1e9, last_cy = -1e9;
  // Over time a standing foot's contacts would be a solid row: sparser.
  const double spacing = view.by_time ? 3 * kDotSpacingPx : kDotSpacingPx;
  std::string dots, tris;
  for (int f = 0; f < t.frames; ++f) {
    const LimbFrame &lf = t.at(f).limbs[l];
    fk.add(side.x.at(view.side_x(f, lf.fk)), side.y.at(d(lf.fk.y)));
    ik.add(side.x.at(view.side_x(f, lf.ik)), side.y.at(d(lf.ik.y)));
    if (grounded(lf)) {
      const double cx = side.x.at(view.side_x(f, lf.contact)), cy = side.y.at(d(lf.contact.y));
      if (fabs(cx - last_cx) >= spacing || fabs(cy - last_cy) >= spacing) {
        appendf(&dots, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"1.6\"/>\n", cx, cy);
        last_cx = cx;
        last_cy = cy;
      }
    }
    if (t.plant_starts(f, l)) {
      const double px = side.x.at(view.side_x(f, lf.ik)), py = side.y.at(d(lf.ik.y));
      appendf(&tris, "<path d=\"M%.1f %.1fl-4.5 -8h9z\"/>\n", px, py - 1);
    }
  }
  std::string fk_line, ik_line;
  fk.flush(&fk_line, "");
  ik.flush(&ik_line, "");
  appendf(&panel->side[kFk], "<g data-limb=\"%s\">\n%s</g>\n", kLimbName[l], fk_line.c_str());
  appendf(&panel->side[kIk], "<g stroke=\"%s\" data-limb=\"%s\">\n%s</g>\n", kLimbColour[l], kLimbName[l],
          ik_line.c_str());
  if (!dots.empty())
    appendf(&panel->side[kContacts], "<g fill=\"%s\" data-limb=\"%s\">\n%s</g>\n", kLimbColour[l], kLimbName[l],
            dots.c_str());
  if (!tris.empty())
    appendf(&panel->side[kPlants], "<g fill=\"%s\" data-limb=\"%s\">\n%s</g>\n", kLimbColour[l], kLimbName[l],
            tris.c_str());
}

}  // namespace

void draw_limb_paths(const Track &t, const View &view, const Plot &side, Panel *panel) {
  for (int l = 0; l < MFP_LIMB_COUNT; ++l)
    if (view.present[l]) draw_limb(t, view, side, l, panel);
}

void draw_pelvis(const Track &t, const View &view, const Extents &e, const Plot &side, Panel *panel) {
  Polyline p, rest;
  for (int f = 0; f < t.frames; ++f) {
    p.add(side.x.at(view.side_x(f, t.at(f).root)), side.y.at(t.pelvis_y(f)));
    rest.add(side.x.at(view.side_x(f, t.at(f).root)), side.y.at(t.unmoved_pelvis_y(f)));
  }
  std::string line;
  if (e.pelvis_offset.lo != 0 || e.pelvis_offset.hi != 0) rest.flush(&line, "stroke-dasharray=\"1,3\" stroke-width=\"1\"");
  p.flush(&line, "");
  panel->side[kPelvis] += line;
  const double lx = side.x.at(view.side_x(0, t.at(0).root)) + 6, ly = side.y.at(t.pelvis_y(0)) - 6;
  appendf(&panel->side[kLabels], "<text x=\"%.2f\" y=\"%.2f\" fill=\"%s\" font-size=\"10\">pelvis</text>\n",
          std::min(lx, side.left + side.w - 40), std::max(ly, side.top + 10), kPelvisColour);
}

}  // namespace svg_detail
}  // namespace sim

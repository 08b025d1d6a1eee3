// The footprints layer (footprints.h).
#include "footprints.h"

#include "polyline.h"
#include "style.h"
#include "text.h"

namespace sim {
namespace svg_detail {
namespace {

// The foot drawn for a limb: its definition's, or a default foot facing +z.
struct Foot {
  double length = 0.22, half_width = 0.05;
  mfp_vec3 forward = {0, 0, MFP_FIXED_ONE};
};

Foot foot_of(const Track &t, int l) {
  Foot foot;
  if (const mfp_limb_def *def = t.limb_def(l)) {
    foot.length = d(def->foot_length);
    foot.half_width = d(def->foot_half_width);
    foot.forward = def->forward;
  }
  return foot;
}

// The animation's yaw (degrees about +y; 0 faces +z) at frame f.
double animation_yaw(const Track &t, const View &view, int f) {
  double yaw = d(t.spec.gait.heading);
  if (t.spec.gait.kind == GaitKind::kTurn) yaw += d(t.spec.gait.turn_rate) * f * view.dt;
  return yaw;
}

// A foot outline from just behind the ankle to the toe, turned as the
// animation turns the foot (the root's yaw on the limb's forward; a climber's
// feet are not turned).
void draw_outline(const Track &t, const View &view, const Plot &top, const Foot &foot, const mfp_vec3 &ankle, int f,
                  std::string *out) {
  const bool climbing = t.spec.gait.kind == GaitKind::kClimb;
  const double yaw = animation_yaw(t, view, f) * kRadiansPerDegree;
  const V3 fw0 = dv(foot.forward);
  const V3 fw = climbing ? fw0 : V3{fw0.x * cos(yaw) + fw0.z * sin(yaw), fw0.y, -fw0.x * sin(yaw) + fw0.z * cos(yaw)};
  double au = dot(fw, view.eu), av = dot(fw, view.ev);
  const double alen = sqrt(au * au + av * av);
  if (alen < 0.3) {  // the foot points out of the plane: draw it forward
    au = 1;
    av = 0;
  } else {
    au /= alen;
    av /= alen;
  }
  const double cu = view.fu(ankle), cv = view.fv(ankle);
  const double along_[4] = {-0.25 * foot.length, 0.75 * foot.length, 0.75 * foot.length, -0.25 * foot.length};
  const double side_[4] = {-foot.half_width, -foot.half_width, foot.half_width, foot.half_width};
  appendf(out, "<path d=\"");
  for (int k = 0; k < 4; ++k)
    appendf(out, "%s%.1f %.1f", k ? "L" : "M", top.x.at(cu + along_[k] * au - side_[k] * av),
            top.y.at(cv + along_[k] * av + side_[k] * au));
  appendf(out, "Z\"/>\n");
}

// Limb l's dots (at most one per kDotSpacingPx) and outlines.
void draw_limb_footprints(const Track &t, const View &view, const Plot &top, int l, std::string *layer) {
  const Foot foot = foot_of(t, l);
  std::string dots, prints;
  double lx = -1e9, ly = -1e9;
  for (int f = 0; f < t.frames; ++f) {
    const LimbFrame &lf = t.at(f).limbs[l];
    if (!grounded(lf) && !planted(lf)) continue;
    const double px = top.x.at(view.fu(lf.ik)), py = top.y.at(view.fv(lf.ik));
    if (fabs(px - lx) >= kDotSpacingPx || fabs(py - ly) >= kDotSpacingPx) {
      appendf(&dots, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"1.3\"/>\n", px, py);
      lx = px;
      ly = py;
    }
    if (t.plant_starts(f, l)) draw_outline(t, view, top, foot, lf.ik, f, &prints);
  }
  appendf(layer, "<g fill=\"%s\" fill-opacity=\"0.5\" data-limb=\"%s\">\n%s</g>\n", kLimbColour[l], kLimbName[l],
          dots.c_str());
  if (!prints.empty())
    appendf(layer, "<g fill=\"%s\" fill-opacity=\"0.22\" stroke=\"%s\" stroke-width=\"1\" data-limb=\"%s\">\n%s</g>\n",
            kLimbColour[l], kLimbColour[l], kLimbName[l], prints.c_str());
}

}  // namespace

void draw_footprints(const Track &t, const View &view, const Plot &top, std::string *layer) {
  Polyline root;
  for (int f = 0; f < t.frames; ++f) root.add(top.x.at(view.fu(t.at(f).root)), top.y.at(view.fv(t.at(f).root)));
  std::string line;
  root.flush(&line, "stroke=\"#b0b0b0\" stroke-width=\"1\" fill=\"none\" stroke-dasharray=\"6,3\"");
  *layer += line;
  for (int l = 0; l < MFP_LIMB_COUNT; ++l)
    if (view.present[l]) draw_limb_footprints(t, view, top, l, layer);
}

}  // namespace svg_detail
}  // namespace sim

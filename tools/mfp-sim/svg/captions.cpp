// The text of a character's block (captions.h).
#include "captions.h"

#include <stdio.h>

#include "body_line.h"
#include "style.h"
#include "text.h"

namespace sim {
namespace svg_detail {
namespace {

const char *gait_name(GaitKind k) {
  switch (k) {
    case GaitKind::kWalk: return "walk";
    case GaitKind::kRun: return "run";
    case GaitKind::kIdle: return "idle";
    case GaitKind::kTurn: return "turn in place";
    case GaitKind::kQuadrupedWalk: return "quadruped walk";
    case GaitKind::kClimb: return "climb";
  }
  return "gait";
}

void draw_caption(const std::string &text, double y, std::string *labels) {
  appendf(labels, "<text x=\"%.2f\" y=\"%.2f\" fill=\"#555555\" font-size=\"10.5\">%s</text>\n", kLeft, y + 6,
          xml(text).c_str());
}

// The 2.0 settings the first limb and the pelvis turn on ("; Mec's
// defaults" for none), so that two runs of one walk can be told apart.
std::string settings_note(const CharacterSpec &spec) {
  if (spec.limbs.empty()) return "";
  const mfp_limb_def &l = spec.limbs[0];
  std::string note;
  auto add = [&](const std::string &what) { note += (note.empty() ? "; " : ", ") + what; };
  if (l.sole_on_slope) add("sole on slope");
  if (l.height_smoothing_time || l.rotation_smoothing_time)
    add("smoothing " + num(d(l.height_smoothing_time), 2) + " s / " + num(d(l.rotation_smoothing_time), 2) + " s");
  if (l.foot_radius) add("foot radius " + num(d(l.foot_radius), 3) + " m");
  if (l.disable_plant_speed) add("plant release " + num(d(l.disable_plant_speed), 2) + " m/s");
  if (l.transition_curve) add("smoothstep fades");
  const mfp_pelvis_def &p = spec.pelvis;
  if (p.align_body)
    add("body aligned at " + num(d(p.align_speed), 0) + "°/s up to " + num(d(p.align_limit), 0) + "°");
  return note.empty() ? "; Mec's defaults" : note;
}

}  // namespace

void draw_character_title(const Track &t, double y, std::string *labels) {
  const CharacterSpec &spec = t.spec;
  std::string head = "Character " + std::to_string(t.character) + (spec.name.empty() ? "" : ": " + spec.name);
  char buf[256];
  const bool moves = spec.gait.kind != GaitKind::kIdle && spec.gait.kind != GaitKind::kTurn;
  snprintf(buf, sizeof buf, "(%s%s%s, heading %s°, %d limb%s%s)", gait_name(spec.gait.kind), moves ? ", " : "",
           moves ? (num(d(spec.gait.speed), 2) + " m/s").c_str() : "", num(d(spec.gait.heading), 0).c_str(),
           (int)spec.limbs.size(), spec.limbs.size() == 1 ? "" : "s", settings_note(spec).c_str());
  appendf(labels, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"14\" font-weight=\"bold\" fill=\"%s\">%s<tspan dx=\"10\" font-weight=\"normal\" font-size=\"12\">%s</tspan></text>\n",
          kLeft - 60, y + 14, kText, xml(head).c_str(), xml(buf).c_str());
}

double draw_side_caption(const Track &t, const View &view, const Extents &e, double exaggeration, double y,
                         std::string *labels) {
  std::string caption;
  if (view.by_time)
    caption = "Side view over time: the root goes less than 1 m along its heading, or mostly up (idle, turn, climb).";
  else
    caption = "Side view along the walk, vertical scale x" + num(exaggeration, 1) + ".";
  caption += " Pelvis: root + hip height " + num(t.hip, 2) + " m + pelvis offset (" +
             num(e.pelvis_offset.lo * 100, 1) + " to " + num(e.pelvis_offset.hi * 100, 1) + " cm).";
  draw_caption(caption, y, labels);
  if (!view.by_time || !draws_body(t)) return 24;
  draw_caption("Backs to scale (as long as the body, at their true angles), each beside the surface under it "
               "(sand, its face brown).",
               y + 13, labels);
  return 37;
}

void draw_top_caption(const View &view, double across_scale, double y, std::string *labels) {
  std::string caption = view.up_vertical ? "Top view" : "Footprints seen along the limbs' up vector (face-on to the surface)";
  caption += ": placed ankles on grounded frames (dots), an outline where each plant starts";
  if (!view.by_time && fabs(across_scale - 1) > 0.05) caption += "; across scale x" + num(across_scale, 1);
  caption += ".";
  draw_caption(caption, y, labels);
}

double draw_limb_figures(const Track &t, const View &view, const Extents &e, double y, std::string *labels) {
  double x = kLeft;
  char buf[256];
  for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
    if (!view.present[l]) continue;
    const LimbStats &st = e.stats[l];
    snprintf(buf, sizeof buf, "%s: %d plant%s, grounded %s%% of frames, worst sole %s mm, pop %s m/s",
             kLimbName[l], st.plants, st.plants == 1 ? "" : "s",
             num(100.0 * st.grounded / std::max(1, t.frames), 0).c_str(), num(st.worst_sole * 1000, 2).c_str(),
             num(st.worst_pop, 2).c_str());
    const double w = text_width(buf, 10.5) + 24;
    if (x + w > kWidth - kRight && x > kLeft) {
      x = kLeft;
      y += 14;
    }
    appendf(labels, "<text x=\"%.2f\" y=\"%.2f\" fill=\"%s\" font-size=\"10.5\">%s</text>\n", x, y + 6,
            kLimbColour[l], xml(buf).c_str());
    x += w;
  }
  return y;
}

}  // namespace svg_detail
}  // namespace sim

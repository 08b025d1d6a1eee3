// write_svg (svg.h): the page's header and legend, one block per character
// (character.cpp), and the document put together layer by layer.
#include "svg.h"

#include <math.h>
#include <stdio.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../output_file.h"
#include "character.h"
#include "geometry.h"
#include "ground.h"
#include "legend.h"
#include "panel.h"
#include "style.h"
#include "text.h"

namespace sim {
namespace svg_detail {
namespace {

// The line under the title: the run's length, the characters and what is
// not shown.
std::string page_subtitle(const Scenario &s, int frames, int drawn, const std::string &note) {
  const int characters = (int)s.characters.size();
  char buf[512];
  snprintf(buf, sizeof buf, "%d frames of %s s (%s s), %d character%s", frames, num(d(s.dt), 4).c_str(),
           num(frames * d(s.dt), 2).c_str(), characters, characters == 1 ? "" : "s");
  std::string sub = buf;
  if (drawn < characters && drawn > 0)
    sub += "; showing the first " + std::to_string(drawn) + " of " + std::to_string(characters) + " characters";
  if (frames == 0) sub += "; nothing to draw";
  if (!note.empty()) sub += "; " + note;
  return sub;
}

// The limbs of the first `drawn` characters, for the legend; true when one
// of them has align_body (its back is drawn).
bool limbs_used(const Scenario &s, int drawn, bool used[MFP_LIMB_COUNT]) {
  for (int l = 0; l < MFP_LIMB_COUNT; ++l) used[l] = false;
  bool body = false;
  for (int c = 0; c < drawn; ++c) {
    const CharacterSpec &spec = s.characters[(size_t)c];
    body = body || (spec.pelvis.align_body && !spec.limbs.empty());
    for (const mfp_limb_def &def : spec.limbs)
      if (def.limb >= 0 && def.limb < MFP_LIMB_COUNT) used[def.limb] = true;
  }
  return body;
}

// Character c's part of a layer (if any) in its own group, clipped to the
// clipPath named *clip unless clip is nullptr.
void append_part(const std::string &part, const std::string *clip, int c, std::string *doc) {
  if (part.empty()) return;
  if (clip)
    appendf(doc, "<g clip-path=\"url(#%s)\" data-character=\"%d\">\n", clip->c_str(), c);
  else
    appendf(doc, "<g data-character=\"%d\">\n", c);
  *doc += part;
  *doc += "</g>\n";
}

// The whole document: every layer one group, holding each panel's part.
std::string assemble(const std::string &title, const std::string &sub, double height, const std::string &defs,
                     const std::string &head, const std::vector<Panel> &panels, const std::string &legend) {
  std::string doc;
  doc.reserve(1 << 20);
  appendf(&doc, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  appendf(&doc, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"%.0f\">\n",
          kWidth, height, kWidth, height, kFontSize);
  appendf(&doc, "<title>%s</title>\n", xml(title).c_str());
  appendf(&doc, "<desc>%s. Side view: terrain, FK and placed ankle paths, contacts, plant starts, pelvis height, aligned bodies. Top view: footprints.</desc>\n",
          xml(sub).c_str());
  doc += "<defs>\n" + defs + "</defs>\n";
  appendf(&doc, "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"#ffffff\"/>\n", kWidth, height);
  doc += "<g id=\"header\">\n" + head + "</g>\n";
  for (int k = 0; k < kLayerCount; ++k) {
    appendf(&doc, "<g id=\"%s\"%s%s>\n", kLayerId[k], kLayerStyle[k][0] ? " " : "", kLayerStyle[k]);
    // Axes and labels lie outside the plots: only the data is clipped.
    const bool clip = k != kAxes && k != kLabels && k != kSegments;
    for (size_t c = 0; c < panels.size(); ++c) {
      const Panel &p = panels[c];
      append_part(p.side[k], clip ? &p.side_clip : nullptr, (int)c, &doc);
      append_part(p.top[k], clip ? &p.top_clip : nullptr, (int)c, &doc);
    }
    doc += "</g>\n";
  }
  doc += legend;
  doc += "</svg>\n";
  return doc;
}

}  // namespace
}  // namespace svg_detail

bool write_svg(const Scenario &s, const RunRecord &r, const char *path, std::string *error) {
  using namespace svg_detail;
  if (!can_write(s, r, path, "SVG", error)) return false;

  const int frames = (int)r.frames.size();
  const int characters = (int)s.characters.size();
  const int drawn = frames > 0 ? std::min(characters, kMaxPanels) : 0;
  const std::string name = s.name.empty() ? "unnamed scenario" : s.name;

  std::string note;
  mfp_ground *ground = drawn > 0 ? build_terrain_ground(s, &note) : nullptr;

  std::string head, defs;
  const std::string title = "mfp-sim: " + name;
  appendf(&head, "<text x=\"%.2f\" y=\"30\" font-size=\"20\" font-weight=\"bold\" fill=\"%s\">%s</text>\n", kLeft - 60,
          kText, xml(title).c_str());
  const std::string sub = page_subtitle(s, frames, drawn, note);
  appendf(&head, "<text x=\"%.2f\" y=\"50\" font-size=\"12\" fill=\"#444444\">%s</text>\n", kLeft - 60,
          xml(sub).c_str());

  bool limbs[MFP_LIMB_COUNT];
  const bool body = limbs_used(s, drawn, limbs);
  std::string legend;
  double y = draw_legend(limbs, body, 72, &legend) + 10;

  std::vector<Panel> panels((size_t)drawn);
  for (int c = 0; c < drawn; ++c) draw_character(s, r, c, ground, &y, &panels[(size_t)c], &defs);
  mfp_ground_destroy(ground);
  if (drawn < characters && drawn > 0) {
    appendf(&head, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"12\" fill=\"#444444\">%d more character%s not drawn (the trace, --csv, has them all).</text>\n",
            kLeft - 60, y + 4, characters - drawn, characters - drawn == 1 ? "" : "s");
    y += 20;
  }
  const double height = ceil(y + 10);

  const std::string doc = assemble(title, sub, height, defs, head, panels, legend);
  FILE *file = open_output(path, error);
  if (!file) return false;
  return close_output(file, fwrite(doc.data(), 1, doc.size(), file) == doc.size(), path, error);
}

}  // namespace sim

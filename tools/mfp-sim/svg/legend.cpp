// The legend (legend.h).
#include "legend.h"

#include <stdio.h>

#include <vector>

#include "style.h"
#include "text.h"

namespace sim {
namespace svg_detail {

double draw_legend(const bool limbs[MFP_LIMB_COUNT], bool body, double y, std::string *out) {
  struct Item {
    std::string symbol;  // drawn with (0, 0) at the symbol's centre-left
    std::string text;
  };
  std::vector<Item> items;
  char buf[512];
  snprintf(buf, sizeof buf, "<rect x=\"0\" y=\"-6\" width=\"22\" height=\"12\" fill=\"%s\" stroke=\"none\"/><path d=\"M0 -6H22\" stroke=\"%s\" stroke-width=\"1.5\"/>",
           kTerrainFill, kTerrainLine);
  items.push_back({buf, "terrain (vertical rays)"});
  snprintf(buf, sizeof buf, "<path d=\"M0 0H22\" stroke=\"%s\" stroke-width=\"1\" stroke-dasharray=\"4,3\"/>", kFkColour);
  items.push_back({buf, "FK ankle path"});
  for (int l = 0; l < MFP_LIMB_COUNT; ++l) {
    if (!limbs[l]) continue;
    snprintf(buf, sizeof buf, "<path d=\"M0 0H22\" stroke=\"%s\" stroke-width=\"1.8\"/>", kLimbColour[l]);
    items.push_back({buf, std::string("placed ") + kLimbName[l]});
  }
  items.push_back({"<circle cx=\"5\" cy=\"0\" r=\"2\" fill=\"#555555\"/>", "contact"});
  items.push_back({"<path d=\"M5 4l-4.5 -8h9z\" fill=\"#555555\"/>", "plant starts"});
  snprintf(buf, sizeof buf, "<path d=\"M0 0H22\" stroke=\"%s\" stroke-width=\"1.6\"/>", kPelvisColour);
  items.push_back({buf, "pelvis height"});
  if (body) {
    snprintf(buf, sizeof buf, "<path d=\"M0 0H22\" stroke=\"%s\" stroke-width=\"2.4\"/><circle cx=\"0\" cy=\"0\" r=\"2.2\" fill=\"%s\"/>",
             kBodyColour, kBodyColour);
    items.push_back({buf, "back, hips to shoulders, turned by body_rotation"});
    snprintf(buf, sizeof buf, "<path d=\"M0 0H22\" stroke=\"%s\" stroke-width=\"1.4\" stroke-dasharray=\"3,2\"/>", kFkColour);
    items.push_back({buf, "back as animated"});
  }
  items.push_back({"<rect x=\"0\" y=\"-4\" width=\"14\" height=\"8\" rx=\"2\" fill=\"#555555\" fill-opacity=\"0.22\" stroke=\"#555555\"/>",
                   "footprint (top view)"});
  items.push_back({"<path d=\"M6 -7V7\" stroke=\"#5555aa\" stroke-dasharray=\"3,2\"/>", "segment boundary"});

  appendf(out, "<g id=\"legend\" font-size=\"%.0f\" fill=\"%s\">\n", kFontSize, kText);
  double x = kLeft;
  for (const Item &it : items) {
    const double w = 28 + text_width(it.text, kFontSize) + 18;
    if (x + w > kWidth - kRight && x > kLeft) {
      x = kLeft;
      y += 18;
    }
    appendf(out, "<g transform=\"translate(%.2f %.2f)\">%s<text x=\"28\" y=\"4\">%s</text></g>\n", x, y,
            it.symbol.c_str(), xml(it.text).c_str());
    x += w;
  }
  out->append("</g>\n");
  return y + 18;
}

}  // namespace svg_detail
}  // namespace sim

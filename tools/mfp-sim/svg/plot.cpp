// A plot's layout and axes (plot.h).
#include "plot.h"

#include "text.h"

namespace sim {
namespace svg_detail {
namespace {

// 1, 2 or 5 times a power of ten: about `target` intervals over span.
double nice_step(double span, double target) {
  if (!(span > 0)) return 1;
  const double raw = span / target;
  const double p = pow(10.0, floor(log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

// The decimals a tick label needs to show multiples of step exactly.
int decimals_for(double step) {
  int dec = 0;
  while (dec < 6 && fabs(step * pow(10.0, dec) - round(step * pow(10.0, dec))) > 1e-6) ++dec;
  return dec;
}

}  // namespace

Plot make_plot(double left, double top, double w, double h, double xlo, double xhi, double ylo, double yhi,
               const std::string &clip) {
  Plot p;
  p.left = left;
  p.top = top;
  p.w = w;
  p.h = h;
  p.x = Axis{xlo, xhi, left, left + w};
  p.y = Axis{ylo, yhi, top + h, top};
  p.clip = clip;
  return p;
}

void define_clip(const Plot &p, std::string *defs) {
  appendf(defs, "<clipPath id=\"%s\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"/></clipPath>\n",
          p.clip.c_str(), p.left, p.top, p.w, p.h);
}

void draw_axes(const Plot &p, const char *xtitle, const char *ytitle, const std::string &underlay, std::string *out) {
  appendf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"#fbfbfb\" stroke=\"none\"/>\n",
          p.left, p.top, p.w, p.h);
  out->append(underlay);
  const double xs = nice_step(p.x.hi - p.x.lo, std::max(2.0, p.w / 95));
  const double ys = nice_step(p.y.hi - p.y.lo, std::max(2.0, p.h / 45));
  const int xd = decimals_for(xs), yd = decimals_for(ys);
  std::string grid, labels;
  for (double v = ceil(p.x.lo / xs - 1e-9) * xs; v <= p.x.hi + 1e-9 * xs; v += xs) {
    const double px = p.x.at(v);
    appendf(&grid, "M%.2f %.2fV%.2f", px, p.top, p.top + p.h);
    appendf(&labels, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">%s</text>\n", px, p.top + p.h + 13,
            num(v, xd).c_str());
  }
  for (double v = ceil(p.y.lo / ys - 1e-9) * ys; v <= p.y.hi + 1e-9 * ys; v += ys) {
    const double py = p.y.at(v);
    appendf(&grid, "M%.2f %.2fH%.2f", p.left, py, p.left + p.w);
    appendf(&labels, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\">%s</text>\n", p.left - 5, py + 3.5,
            num(v, yd).c_str());
  }
  if (!grid.empty()) appendf(out, "<path d=\"%s\" stroke=\"#e2e2e2\" stroke-width=\"1\" fill=\"none\"/>\n", grid.c_str());
  appendf(out, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#666666\"/>\n",
          p.left, p.top, p.w, p.h);
  appendf(out, "<g fill=\"#444444\" font-size=\"10\">\n%s</g>\n", labels.c_str());
  appendf(out, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" fill=\"#444444\">%s</text>\n", p.left + p.w / 2,
          p.top + p.h + 27, xtitle);
  const double yx = p.left - 48, yy = p.top + p.h / 2;
  appendf(out, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" fill=\"#444444\" transform=\"rotate(-90 %.2f %.2f)\">%s</text>\n",
          yx, yy, yx, yy, ytitle);
}

}  // namespace svg_detail
}  // namespace sim

// A plot of the picture: the data ranges it spans, the linear maps from data
// to pixels, its clip path and its axes (frame, grid, ticks, titles).
#pragma once

#include <algorithm>
#include <string>

#include <math.h>

namespace sim {
namespace svg_detail {

// The smallest interval holding every value added; empty until one is.
struct Range {
  double lo = 1e300, hi = -1e300;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
  // Widens by `amount` each side, then to at least min_span about its middle.
  void pad(double amount, double min_span) {
    if (empty()) {
      lo = 0;
      hi = 0;
    }
    lo -= amount;
    hi += amount;
    if (hi - lo < min_span) {
      const double mid = (lo + hi) / 2;
      lo = mid - min_span / 2;
      hi = mid + min_span / 2;
    }
  }
};

// A linear map from data to pixels.
struct Axis {
  double lo = 0, hi = 1;    // data
  double p0 = 0, p1 = 1;    // pixels of lo and hi
  double at(double v) const { return p0 + (v - lo) * (p1 - p0) / (hi - lo); }
  double scale() const { return fabs(p1 - p0) / (hi - lo); }  // pixels per unit
};

struct Plot {
  double left = 0, top = 0, w = 0, h = 0;
  Axis x, y;
  std::string clip;  // clipPath id
};

// The plot at (left, top), w by h pixels, over [xlo, xhi] x [ylo, yhi] (y up).
Plot make_plot(double left, double top, double w, double h, double xlo, double xhi, double ylo, double yhi,
               const std::string &clip);

// Appends the plot's clipPath (its rectangle, named p.clip) to *defs.
void define_clip(const Plot &p, std::string *defs);

// Frame, grid, ticks and axis titles.
// underlay: drawn over the background, under the grid (segment bands).
void draw_axes(const Plot &p, const char *xtitle, const char *ytitle, const std::string &underlay, std::string *out);

}  // namespace svg_detail
}  // namespace sim

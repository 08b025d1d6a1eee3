// A decimated polyline (polyline.h).
#include "polyline.h"

#include <math.h>

#include "style.h"
#include "text.h"

namespace sim {
namespace svg_detail {

void Polyline::add(double x, double y) {
  if (n_ > 0 && fabs(x - lx_) < kMinStepPx && fabs(y - ly_) < kMinStepPx) {
    pending_ = true;
    px_ = x;
    py_ = y;
    return;
  }
  push(x, y);
}

void Polyline::flush(std::string *out, const char *style) {
  if (pending_) push(px_, py_);
  if (n_ == 1) push(lx_, ly_);  // a single point: a dot with round caps
  if (n_ > 0) {
    appendf(out, "<polyline %s points=\"", style);
    out->append(points_);
    out->append("\"/>\n");
  }
  points_.clear();
  n_ = 0;
  pending_ = false;
}

void Polyline::push(double x, double y) {
  appendf(&points_, n_ ? " %.1f,%.1f" : "%.1f,%.1f", x, y);
  lx_ = x;
  ly_ = y;
  ++n_;
  pending_ = false;
}

}  // namespace svg_detail
}  // namespace sim

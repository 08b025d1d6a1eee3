// A polyline in pixels, thinned as it is built so that a long run stays a
// small file.
#pragma once

#include <string>

namespace sim {
namespace svg_detail {

// Points in pixels, decimated: a point closer than kMinStepPx to the last kept
// one is dropped, but the last point of a run is always kept.
class Polyline {
 public:
  void add(double x, double y);
  // Writes the run so far (if any) as a <polyline> with the given attributes,
  // and starts a new one.
  void flush(std::string *out, const char *style);

 private:
  void push(double x, double y);
  std::string points_;
  int n_ = 0;
  double lx_ = 0, ly_ = 0, px_ = 0, py_ = 0;  // the last point kept, the last dropped
  bool pending_ = false;                      // a point dropped since the last kept
};

}  // namespace svg_detail
}  // namespace sim

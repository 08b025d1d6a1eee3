// What one character's run spans in its view (the plots' data ranges) and
// the per-limb figures printed under its footprints.
#pragma once

#include "plot.h"
#include "view.h"

namespace sim {
namespace svg_detail {

struct LimbStats {
  int grounded = 0, plants = 0;
  double worst_sole = 0;  // m: the largest sole sink or gap (measures.h)
  double worst_pop = 0;   // m/s: the largest pop
};

struct Extents {
  Range side_x, side_y;  // the side view's axes, padded
  Range across;          // the footprints across (fv), unpadded
  Range along;           // the footprints along (fu), unpadded: the top view's x over time
  Range pelvis_offset;   // its y
  LimbStats stats[MFP_LIMB_COUNT];
};

Extents measure_extents(const Track &t, const View &view);

}  // namespace svg_detail
}  // namespace sim

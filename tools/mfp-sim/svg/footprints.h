// The top view's footprints layer: the root's path, each limb's placed
// ankle on grounded frames (dots) and a foot outline where each plant
// starts.
#pragma once

#include <string>

#include "plot.h"
#include "view.h"

namespace sim {
namespace svg_detail {

void draw_footprints(const Track &t, const View &view, const Plot &top, std::string *layer);

}  // namespace svg_detail
}  // namespace sim

// The terrain layer of the side view: the scenario's ground as profiles
// measured by vertical rays (with the character's layer mask), under the
// root's line or the root itself, then under each foot where that differs
// (a cross slope). None where the limbs' up is not vertical (a climber).
#pragma once

#include <string>

#include "mfp.h"
#include "extents.h"
#include "plot.h"
#include "view.h"

namespace sim {
namespace svg_detail {

// ground may be nullptr: no terrain.
void draw_terrain(const Track &t, const View &view, const Extents &e, const Plot &side, mfp_ground *ground,
                  std::string *layer);

}  // namespace svg_detail
}  // namespace sim

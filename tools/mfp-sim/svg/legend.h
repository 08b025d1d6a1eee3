// The legend: one symbol and name per kind of mark, under the page's header.
#pragma once

#include <string>

#include "mfp.h"

namespace sim {
namespace svg_detail {

// Lays the legend out in lines across the page from y, with a placed path
// for each limb in `limbs`, and the two backs when `body` (a character with
// align_body is drawn); returns the y below it.
double draw_legend(const bool limbs[MFP_LIMB_COUNT], bool body, double y, std::string *out);

}  // namespace svg_detail
}  // namespace sim

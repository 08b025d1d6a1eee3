// The scenario's ground for the picture: rebuilt through the C API, and
// sampled by vertical rays for the terrain profiles.
#pragma once

#include <stdint.h>

#include <string>
#include <vector>

#include "mfp.h"
#include "../scenario.h"

namespace sim {
namespace svg_detail {

// The scenario's ground, or nullptr with the reason in *note ("terrain not
// drawn: ..."): the picture is then drawn without terrain.
mfp_ground *build_terrain_ground(const Scenario &s, std::string *note);

// Heights under (x, z) points by rays straight down from `top` to `bottom`
// against the shapes in `mask`; (*hit)[i] false where ray i found nothing.
// g may be nullptr: nothing is hit.
void ground_heights(mfp_ground *g, uint32_t mask, const std::vector<double> &xs, const std::vector<double> &zs,
                    double top, double bottom, std::vector<double> *ys, std::vector<bool> *hit);

}  // namespace svg_detail
}  // namespace sim

// A scenario's shapes as a reference ground.
#pragma once

#include <string>
#include <vector>

#include "mfp.h"
#include "scenario.h"

namespace sim {

// nullptr with a message naming the failing shape.
mfp_ground *build_ground(const std::vector<Shape> &shapes, std::string *error);

}  // namespace sim

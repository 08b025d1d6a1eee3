// The built-in default course (docs/DESIGN.md, "The simulator"): a biped
// over flat ground, 20° up and down, stairs up and down, a cross slope, a
// gap and boxes to step on; a runner; a quadruped on a heightfield hill; a
// wall climber with a sideways (+X) up vector; an idler with pelvis
// adjustment over uneven ground; a character turning in place.
#pragma once

#include "scenario.h"

namespace sim {

Scenario builtin_course();

}  // namespace sim

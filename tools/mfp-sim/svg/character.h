// One character's block of the picture: its title, a side view over the
// walk (or time) and a top view of its footprints, laid out one under the
// other and drawn layer by layer into a Panel.
#pragma once

#include <string>

#include "mfp.h"
#include "../run.h"
#include "../scenario.h"
#include "panel.h"

namespace sim {
namespace svg_detail {

// Lays out and draws character c's block from y = *cursor and advances
// *cursor past it; the plots' clip paths go to *defs. ground (may be nullptr:
// no terrain) is the scenario's, for the terrain profiles.
void draw_character(const Scenario &s, const RunRecord &r, int c, mfp_ground *ground, double *cursor, Panel *panel,
                    std::string *defs);

}  // namespace svg_detail
}  // namespace sim

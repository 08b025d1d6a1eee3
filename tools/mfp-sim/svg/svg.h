// A picture of a run (mfp-sim --svg FILE), readable at a glance.
//
// One block per character, stacked (a crowd shows its first few and says
// so):
// - a side view: height against the distance along the walk (or against
//   time when the root hardly moves along its heading: idle, turn in place,
//   climb), with the terrain profile under the path (vertical rays into the
//   scenario's own ground, with the character's layer mask), the FK ankle
//   paths (grey, dashed), the placed ankle paths (one colour per limb),
//   contacts (dots), plant starts (triangles) and the pelvis height;
// - a top view of the footprints: the placed ankles on grounded frames and a
//   foot outline where each plant starts.
// Segment names and boundaries (Scenario::segments) are marked on both.
//
// Every layer is one group for all panels, for tools and tests:
// axes, terrain, segments, fk-paths, pelvis, ik-paths, contacts, plants,
// footprints, labels, legend.
#pragma once

#include <string>

#include "../run.h"
#include "../scenario.h"

namespace sim {

// False with a message in *error (if not NULL) when the record does not
// match the scenario or the file cannot be written.
bool write_svg(const Scenario &s, const RunRecord &r, const char *path, std::string *error);

}  // namespace sim

// Scenario files: JSON (tools/mfp-sim/SCENARIO_FORMAT.md) into a
// sim::Scenario. Never throws, never aborts: every problem comes back as a
// message naming its JSON path, e.g.
//   $.characters[0].limbs[1].foot_length: must be > 0 (got -0.1)
// or, for text that is not JSON, its line and column.
#pragma once

#include <string>

#include "scenario.h"

namespace sim {

// Parses a scenario from JSON text. True and *out filled on success; false,
// *out untouched and *error set (when error is not null) on any problem.
bool load_scenario_json(const std::string &text, Scenario *out, std::string *error);

// Reads the file at path and loads it. The messages are load_scenario_json's
// (or "cannot open: ..."), without the path: the caller names the file. A
// scenario without a "name" is named after the file (its base name without
// ".json").
bool load_scenario_file(const char *path, Scenario *out, std::string *error);

}  // namespace sim

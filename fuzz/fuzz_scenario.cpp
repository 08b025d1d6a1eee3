// Fuzz target: the simulator's scenario loader (tools/mfp-sim/scenario_json.cpp). Any text gives
// a scenario or an error message; it never crashes or aborts (the simulator is built without
// exceptions, so a throwing JSON access would abort).
#include <cstdint>
#include <string>

#include "scenario_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *bytes, size_t size) {
    const std::string text(reinterpret_cast<const char *>(bytes), size);
    sim::Scenario scenario;
    std::string error;
    const bool ok = sim::load_scenario_json(text, &scenario, &error);
    if (!ok && error.empty()) __builtin_trap();  // a failure must say why
    return 0;
}

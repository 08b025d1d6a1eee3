// The golden-trace scenarios: each sets up ground and characters and says,
// frame by frame, what the game does (inputs, run-time calls, how it steps).
// Only the recorder runs them; a trace stores everything they produced.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "mfp.h"

namespace trace {

struct Call {
  int op;         // TRACE_OP_*
  int character;  // index
  int32_t limb = 0;
  int32_t value = 0;  // active flag, speed, weight or layer mask
  mfp_limb_def limb_def{};
  mfp_pelvis_def pelvis_def{};
};

struct CharacterSetup {
  uint32_t layer_mask = 0xFFFFFFFFu;
  mfp_pelvis_def pelvis{};
  std::vector<mfp_limb_def> limbs;
};

struct Scenario {
  const char *name;
  int frames = 0;
  bool hostile = false;  // the callback corrupts hits and sometimes fails
  mfp_ground *ground = nullptr;
  std::vector<CharacterSetup> characters;
  std::function<void(int frame, std::vector<mfp_frame_input> *inputs)> inputs;
  std::function<void(int frame, std::vector<Call> *calls)> calls;  // may be empty
  std::function<bool(int frame)> step_many;                         // may be empty: mfp_step each
  // Set by the scenario's own setup or inputs when a library call of theirs fails: the recording
  // is then refused. Shared, so that the inputs' closure can set it.
  std::shared_ptr<const char *> failure = std::make_shared<const char *>(nullptr);
};

// A scenario of the golden suite by name; build makes it anew (its ground included), so a
// scenario is only built when it is recorded.
struct GoldenScenario {
  const char *name;
  Scenario (*build)();
};

// Every scenario of the golden suite, in recording order.
std::vector<GoldenScenario> golden_scenarios();

// The tenth, "feet" (scenarios_feet.cpp): 2.0's limb settings, a grate and a moving platform.
GoldenScenario feet_scenario();

// The eleventh, "body" (scenarios_body.cpp): 2.0's pelvis settings, body alignment above all.
GoldenScenario body_scenario();

}  // namespace trace

// Playing a scenario through the C API, and what the run leaves behind for
// the summary, the pictures and the traces.
#pragma once

#include <stdint.h>

#include <string>
#include <vector>

#include "mfp.h"
#include "scenario.h"

namespace sim {

struct LimbFrame {
  mfp_vec3 fk;       // the animation's ankle
  mfp_vec3 ik;       // mfp's ankle
  mfp_vec3 contact;  // the last foot-ray contact
  mfp_fixed ik_weight = 0, plant_weight = 0;
  int32_t flags = 0;  // MFP_FLAG_*
  // |ankle - (ground + foot height)| along up, when measured: grounded, fully
  // placed and not halfway through a plant's blend.
  mfp_fixed ground_error = 0;
  bool measured = false;
};

struct CharacterFrame {
  mfp_vec3 root;
  mfp_vec3 pelvis_offset;
  LimbFrame limbs[MFP_LIMB_COUNT];
};

struct RunRecord {
  // frames[f][c]: character c after step f.
  std::vector<std::vector<CharacterFrame>> frames;
  std::vector<uint64_t> final_state_hash;     // per character
  std::vector<int32_t> rays_per_step;                    // per frame, all characters
  std::vector<std::vector<int32_t>> rays_per_character;  // [frame][character]
  std::vector<double> step_seconds;                      // per frame: wall time of mfp_step_many
  uint64_t output_hash = 0;  // XXH64 of every frame's output hashes (tools/trace), little-endian
};

struct RunOptions {
  int32_t frames = -1;           // -1: the scenario's
  const char *record_path = nullptr;  // write a golden trace (tools/trace format)
  bool progress = false;         // a progress bar on stderr
};

// Builds the ground and characters, steps every frame (all characters in
// one mfp_step_many), applies the events. False with a message on failure.
bool run_scenario(const Scenario &s, const RunOptions &options, RunRecord *out, std::string *error);

}  // namespace sim

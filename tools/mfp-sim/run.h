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
  mfp_vec3 fk{};                                  // the animation's ankle
  mfp_quat fk_rotation{0, 0, 0, MFP_FIXED_ONE};   // the animation's foot rotation
  mfp_vec3 ik{};                                  // mfp's ankle
  mfp_quat ik_rotation{0, 0, 0, MFP_FIXED_ONE};   // mfp's foot rotation
  mfp_vec3 contact{};                             // the last foot-ray contact
  mfp_vec3 up{0, MFP_FIXED_ONE, 0};               // the limb's up this frame, unit length
  mfp_fixed ik_weight = 0, plant_weight = 0;
  int32_t flags = 0;        // MFP_FLAG_*
  bool solve_leg = false;   // the limb's solve_leg this frame
  // How far the surface under the placed ankle has moved since frame 0: the
  // sum of its velocity times dt, frame by frame (zero on static ground).
  mfp_vec3 surface_shift{};

  // What a player would see (measures.h), in metres and m/s.
  bool sole_measured = false;  // grounded at full IK weight, with ground under the sole
  double sole_sink = 0, sole_gap = 0;
  double pop = 0;              // |change of ik along up - change of fk along up| / dt since the last frame
  bool stretched = false;      // solve_leg on, IK weight above 0, and MFP_FLAG_REACHED absent
  double skate = 0;            // a holding plant's drift over the surface since it began, normal to up
};

// The body against the ground under the limbs (body_tilt.h), in degrees:
// slopes along the spine (pitch) and across it (roll), in the frame of the
// limbs' mean up vector.
struct BodyTilt {
  bool measured = false;      // three limbs or more found ground under them, not in a line
  double ground_pitch = 0, ground_roll = 0;  // the ground plane fitted through the points under the limbs
  double body_pitch = 0, body_roll = 0;      // the plane body_rotation turns "level" (normal to up) onto
};

struct CharacterFrame {
  mfp_vec3 root;
  mfp_quat root_rotation{0, 0, 0, MFP_FIXED_ONE};  // the animation's
  mfp_vec3 pelvis_offset;
  mfp_quat body_rotation{0, 0, 0, MFP_FIXED_ONE};  // mfp's (mfp_frame_output.body_rotation)
  LimbFrame limbs[MFP_LIMB_COUNT];
  BodyTilt body;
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

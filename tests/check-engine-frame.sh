#!/bin/sh
# Runs one of docs/INTEGRATION.md's worked examples (an engine frame in C, C++, C# or Rust) and
# holds what it prints to the geometry of its scene, which every example shares:
#   - a floor at y = 0 and a step whose top is at y = 0.1 under the left foot (a crate lid under
#     the right foot is on a layer outside the character's mask, so it must not count);
#   - an idle pose authored on flat ground at the step's height: hips at y = 1.05 straight above
#     the ankles at y = 0.2, toes 8 cm below the ankles;
#   - foot_height 0.1 m, pelvis adjustment on with max_leg_length 0.85 m.
# So the placed left ankle rests foot_height above the step, the right one foot_height above the
# floor, and the pelvis comes down until the right leg (hip straight above ankle) is
# max_leg_length long. The ground under both feet is level, so each foot keeps its animated
# rotation and its toe stays 8 cm below its ankle. The skeleton the example moved must agree:
# its pelvis lowered by the offset, its solved ankles on the placed ones (mfp's leg solve and the
# two-bone solve reach within 1/1024 m), its toes carried along.
# Usage: check-engine-frame.sh NAME [--rollback] COMMAND [ARGUMENT...]
#   --rollback: the example also replays frames from a saved state and must find the same hash,
#   and steps a twin in two phases (mfp_step_begin / mfp_step_end) to the same hash.
set -e
name="$1"
shift
rollback=0
if [ "$1" = "--rollback" ]; then
  rollback=1
  shift
fi
out=$("$@") || { echo "check-engine-frame: $name failed:"; printf '%s\n' "$out"; exit 1; }

printf '%s\n' "$out" | awk -v name="$name" -v rollback="$rollback" '
  function abs(v) { return v < 0 ? -v : v }
  BEGIN {
    step_top = 0.1; floor_y = 0; foot_height = 0.1; hip = 1.05; max_leg = 0.85; toe_drop = 0.08
    left = step_top + foot_height
    right = floor_y + foot_height
    pelvis_offset = max_leg - (hip - right)
    # mfp works in Q16.16 (each input rounded by 1/131072 m); its placement is within 0.25 mm.
    want["placed:pelvis_offset_y"] = pelvis_offset; tol["placed:pelvis_offset_y"] = 0.00025
    want["placed:left_ankle_y"] = left;             tol["placed:left_ankle_y"] = 0.00025
    want["placed:right_ankle_y"] = right;           tol["placed:right_ankle_y"] = 0.00025
    # The skeleton adds the solve (reached within 1/1024 m) and the engine float maths.
    want["skeleton:pelvis_y"] = hip + pelvis_offset; tol["skeleton:pelvis_y"] = 0.001
    want["skeleton:left_ankle_y"] = left;            tol["skeleton:left_ankle_y"] = 0.001
    want["skeleton:right_ankle_y"] = right;          tol["skeleton:right_ankle_y"] = 0.001
    want["skeleton:left_toe_y"] = left - toe_drop;   tol["skeleton:left_toe_y"] = 0.001
    want["skeleton:right_toe_y"] = right - toe_drop; tol["skeleton:right_toe_y"] = 0.001
    if (rollback) {
      want["rollback:state_hash_equal"] = 1; tol["rollback:state_hash_equal"] = 0
      want["two_phases:state_hash_equal"] = 1; tol["two_phases:state_hash_equal"] = 0
    }
  }
  {
    for (i = 2; i <= NF; ++i) {
      split($i, kv, "=")
      got[$1 kv[1]] = kv[2]
      seen[$1 kv[1]] = 1
    }
  }
  END {
    bad = 0
    for (k in want) {
      if (!(k in seen)) { printf "check-engine-frame: %s printed no %s\n", name, k; bad = 1; continue }
      if (abs(got[k] - want[k]) > tol[k]) {
        printf "check-engine-frame: %s: %s is %s, the geometry says %.4f (within %s)\n", name, k, got[k], want[k], tol[k]
        bad = 1
      }
    }
    exit bad
  }' || { printf '%s\n' "$out"; exit 1; }
echo "check-engine-frame: $name: feet foot_height above the step and the floor, pelvis down to max_leg_length, skeleton on them$([ "$rollback" = 1 ] && echo ', rollback replays to the same hash, two phases reach it too')"

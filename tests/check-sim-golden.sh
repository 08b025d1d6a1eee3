#!/bin/sh
# Runs mfp-sim on its built-in course and compares the hash of every output
# value (little-endian bytes) and every character's final state hash with
# the checked-in golden. Every compiler, flag set and architecture must
# print the same. Then records the course's first 240 frames as a golden
# trace (--record) and replays it. A change to the golden is a deliberate,
# documented change of behaviour. Usage: SIM GOLDEN_FILE [REPLAYER]
sim="$1"
golden_file="$2"
replay="${3:-}"
# stderr (progress, where the program takes it for a terminal: emscripten's isatty) is shown
# only on failure.
errors=$(mktemp)
trap 'rm -f "$errors"' EXIT
out=$($RUN "$sim" 2> "$errors") || { cat "$errors"; echo "check-sim-golden: mfp-sim failed"; exit 1; }
# The lines that must match: every final state hash, and the output hash.
got=$(echo "$out" | sed -n -e '/^final state hashes:/p' -e '/output hash/p')
if [ "$got" != "$(cat "$golden_file")" ]; then
  echo "check-sim-golden: mfp-sim printed"
  echo "$got"
  echo "but the golden ($golden_file) says:"
  cat "$golden_file"
  exit 1
fi
if [ -n "$replay" ]; then
  trace=$(mktemp)
  $RUN "$sim" --quiet --frames 240 --record "$trace" || { echo "check-sim-golden: --record failed"; exit 1; }
  $RUN "$replay" "$trace" > /dev/null || { $RUN "$replay" "$trace"; echo "check-sim-golden: its recorded trace does not replay"; exit 1; }
  rm -f "$trace"
fi
echo "check-sim-golden: mfp-sim course output and final state hashes match the golden${replay:+; its --record trace replays}"

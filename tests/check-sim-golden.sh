#!/bin/sh
# Runs mfp-sim on its built-in course and compares the hash of every output
# value (little-endian bytes) with the checked-in golden one. Every compiler,
# flag set and architecture must print the same. A change to the golden is a
# deliberate, documented change of behaviour. Usage: SIM GOLDEN_FILE
sim="$1"
golden=$(cat "$2")
out=$($RUN "$sim" --every 0) || { echo "check-sim-golden: mfp-sim failed"; exit 1; }
hash=$(echo "$out" | sed -n 's/.*output hash \([0-9a-f]*\).*/\1/p')
if [ "$hash" != "$golden" ]; then
  echo "check-sim-golden: mfp-sim output hash $hash, golden $golden ($2)"
  exit 1
fi
echo "check-sim-golden: mfp-sim course output hash $hash matches the golden"

#!/bin/sh
# libfixmath built from source (Windows, WebAssembly) against the system's
# library: tests/fixmath_digest.c's lines (a digest of fix16_div, fix16_mul,
# fix16_sadd, fix16_ssub and fix16_smul over 20.8 M inputs each) must be the
# same. Usage: check-fixmath.sh NATIVE_DIGEST TARGET_DIGEST [RUNNER...]
# (the target's program runs under RUNNER: wine-run.sh, node-run.sh).
set -e
native="$1"
target="$2"
shift 2
want=$("$native") || { echo "check-fixmath: $native failed"; exit 1; }
got=$("$@" "$target") || { echo "check-fixmath: $target failed"; exit 1; }
if [ "$got" != "$want" ]; then
  echo "check-fixmath: libfixmath built from source differs from the system's"
  echo "system's:"; echo "$want"
  echo "built from source ($target):"; echo "$got"
  exit 1
fi
echo "check-fixmath: libfixmath from source equals the system's on $(echo "$want" | awk '{n += $3} END {print n}') inputs ($(echo "$want" | awk '{printf "%s%s", sep, $1; sep = ", "}'))"

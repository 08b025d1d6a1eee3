#!/bin/sh
# The determinism contract: no floating point anywhere in core/.
hits=$(grep -rnE '\b(float|double)\b' "$1" --include='*.h' --include='*.cpp' | grep -vE '^[^:]+:[0-9]+:\s*(//|/?\*)')
if [ -n "$hits" ]; then
  echo "check-no-float: floating point in $1:"
  echo "$hits"
  exit 1
fi
echo "check-no-float: no float or double in $1"

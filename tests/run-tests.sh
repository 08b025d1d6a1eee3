#!/bin/sh
# Runs every test binary given, under $RUN (qemu for cross builds), and fails
# if any failed. cmocka prints its summary on stderr; keep it with stdout.
failed=0
for t in "$@"; do
  echo "== $t"
  if ! $RUN "$t" 2>&1; then
    echo "FAILED: $t"
    failed=$((failed + 1))
  fi
done
if [ "$failed" -ne 0 ]; then
  echo "$failed test program(s) failed"
  exit 1
fi
echo "all $# test programs passed"

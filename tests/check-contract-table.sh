#!/bin/sh
# Checks that README.md's bad-input table (between the contract markers) is
# the one tests/test_contract.c checks cell by cell: test_contract --table
# prints it. Usage: check-contract-table.sh TEST_CONTRACT_BINARY
set -e
want=$($RUN "$1" --table)
got=$(sed -n '/^<!-- contract table: begin/,/^<!-- contract table: end/p' README.md | sed '1d;$d')
[ -n "$got" ] || { echo "check-contract-table: README.md has no contract table"; exit 1; }
if [ "$got" != "$want" ]; then
  echo "check-contract-table: README.md's table differs from test_contract's (make it: $1 --table):"
  printf '%s\n' "$want" > /tmp/contract-want.$$
  printf '%s\n' "$got" | diff - /tmp/contract-want.$$ || true
  rm -f /tmp/contract-want.$$
  exit 1
fi
echo "check-contract-table: README's bad-input table is the one test_contract checks ($(printf '%s\n' "$want" | tail -n +3 | wc -l) functions)"

#!/bin/sh
# Keeps the bad-input contract in one piece across its three homes:
# - README.md's bad-input table (between the contract markers) is the one
#   tests/test_contract.c checks cell by cell: test_contract --table prints it;
# - every function of mfp.h that returns mfp_status ends its comment with
#   "Returns: MFP_OK, ...", and that list is exactly MFP_OK, the statuses of
#   its row in the table, and MFP_ERR_NO_MEMORY where the function allocates
#   (which the table has no column for: tests/test_memory.c fails allocations).
# Usage: check-contract-table.sh TEST_CONTRACT_BINARY [HEADER]
#        check-contract-table.sh --self-test TEST_CONTRACT_BINARY: the check must
#        fail on copies of mfp.h with a status dropped, one added, a list missing.
set -e
if [ "$1" = "--self-test" ]; then
  dir=$(mktemp -d)
  trap 'rm -rf "$dir"' EXIT
  sed 's/Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_BUFFER_TOO_SMALL,/Returns: MFP_OK, MFP_ERR_NULL,/' capi/include/mfp.h > "$dir/dropped.h"
  sed 's/Returns: MFP_OK, MFP_ERR_NULL\. \*\/$/Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_RANGE. *\//' capi/include/mfp.h > "$dir/added.h"
  sed '/Returns: MFP_OK, MFP_ERR_NULL, MFP_ERR_STRUCT_SIZE, MFP_ERR_NO_MEMORY\./d' capi/include/mfp.h > "$dir/missing.h"
  for broken in dropped added missing; do
    if cmp -s capi/include/mfp.h "$dir/$broken.h" || "$0" "$2" "$dir/$broken.h" > "$dir/log" 2>&1; then
      echo "check-contract-table: the check passed a header with a Returns: list $broken"; exit 1
    fi
  done
  echo "check-contract-table: catches a status dropped from, added to or missing in mfp.h's Returns: lists"
  exit 0
fi
header=${2:-capi/include/mfp.h}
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

# "function STATUS..." per table row (a row may name several functions), statuses as in mfp.h.
table_statuses() {
  printf '%s\n' "$want" | tail -n +3 | awk -F'|' '{
    names = $2; gsub(/[` ]/, "", names)
    list = ""
    for (i = 3; i < NF; i++) {
      cell = $i; gsub(/ /, "", cell)
      if (cell == "OK") list = list " MFP_OK"
      else if (cell != "" && cell != "—") list = list " MFP_ERR_" cell
    }
    n = split(names, fn, ",")
    for (k = 1; k <= n; k++) print fn[k] list
  }'
}

# "function STATUS..." from each "Returns:" list before an mfp_status function (it may wrap).
header_statuses() {
  awk '
    /Returns:/ { collecting = 1; list = ""; sub(/.*Returns:/, "") }
    collecting {
      line = $0
      while (match(line, /MFP_(OK|ERR_[A-Z_]+)/)) { list = list " " substr(line, RSTART, RLENGTH); line = substr(line, RSTART + RLENGTH) }
      if ($0 ~ /\.[ ]*(\*\/)?[ ]*$/) { collecting = 0; have = 1 }
      next
    }
    /^MFP_API mfp_status mfp_/ {
      name = $0; sub(/^MFP_API mfp_status /, "", name); sub(/\(.*/, "", name)
      print name (have ? list : " MISSING")
      have = 0; list = ""
    }' "$header"
}

table=$(table_statuses)
problems=$(header_statuses | while read -r fn statuses; do
  case " $statuses " in *" MISSING "*) echo "  $fn: its comment in mfp.h has no \"Returns:\" list"; continue ;; esac
  row=$(printf '%s\n' "$table" | awk -v f="$fn" '$1 == f { $1 = ""; print }')
  if [ -z "$(printf '%s\n' "$table" | awk -v f="$fn" '$1 == f')" ]; then
    echo "  $fn: returns mfp_status but has no row in test_contract's table"; continue
  fi
  for s in MFP_OK $row; do
    case " $statuses " in *" $s "*) ;; *) echo "  $fn: the table has $s, mfp.h's Returns: list does not" ;; esac
  done
  for s in $statuses; do
    case " MFP_OK MFP_ERR_NO_MEMORY $row " in *" $s "*) ;; *) echo "  $fn: mfp.h lists $s, which no cell of its row returns" ;; esac
  done
done)
if [ -n "$problems" ]; then
  echo "check-contract-table: mfp.h's Returns: lists and test_contract's table disagree:"
  printf '%s\n' "$problems"
  exit 1
fi
echo "check-contract-table: README's bad-input table is the one test_contract checks ($(printf '%s\n' "$want" | tail -n +3 | wc -l) rows), and mfp.h's Returns: lists agree with it ($(header_statuses | wc -l) functions)"

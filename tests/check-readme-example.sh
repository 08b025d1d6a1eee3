#!/bin/sh
# Checks that README.md shows a binding's example file verbatim: the first
# ```LANG block must equal FILE (which the binding's suite compiles and runs).
# Usage: check-readme-example.sh LANG FILE
set -e
block=$(sed -n "/^\`\`\`$1\$/,/^\`\`\`\$/p" README.md | sed '1d;$d')
[ -n "$block" ] || { echo "check-readme-example: README.md has no $1 example"; exit 1; }
printf '%s\n' "$block" | cmp -s - "$2" || {
  echo "check-readme-example: README.md's $1 example differs from $2:"
  printf '%s\n' "$block" | diff - "$2" || true
  exit 1
}

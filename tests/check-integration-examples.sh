#!/bin/sh
# Checks that the code a document quotes is the code its examples run. A line
#   <!-- excerpt: FILE NAME -->
# must be followed by a fenced block equal, line for line, to the lines of FILE between the
# comment "excerpt: NAME" (/* ... */ or //) and the next "excerpt end", the markers left out and
# the start marker's indentation taken off every line. Every excerpt marked in a quoted file must
# be quoted, so none goes stale unseen.
# Usage: check-integration-examples.sh DOC
set -e
doc="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

# FILE NAME pairs, in order, and each one's quoted block into $tmp/quoted.N.
awk -v tmp="$tmp" '
  /^<!-- excerpt: [^ ]+ [^ ]+ -->$/ { n++; print $3, $4 > (tmp "/pairs"); printf "" > (tmp "/quoted." n); want = 1; next }
  want == 1 && /^```/ { want = 2; next }
  want == 1 { printf "check-integration-examples: line %d: an excerpt marker without its code block\n", NR; bad = 1; want = 0 }
  want == 2 && /^```$/ { want = 0; next }
  want == 2 { print > (tmp "/quoted." n) }
  END { if (want == 2) { print "check-integration-examples: a code block is not closed"; bad = 1 } exit bad }
' "$doc" || fail=1
[ -s "$tmp/pairs" ] || { echo "check-integration-examples: $doc quotes no excerpt"; exit 1; }

# The region NAME of FILE, dedented by its start marker's indentation.
region() {
  awk -v name="$2" '
    function marker(line, what) {
      sub(/^[ \t]+/, "", line)
      return line == "/* excerpt: " what " */" || line == "// excerpt: " what
    }
    function is_end(line) { sub(/^[ \t]+/, "", line); return line == "/* excerpt end */" || line == "// excerpt end" }
    inside && is_end($0) { inside = 0; found = 1; exit }
    inside { line = $0; if (substr(line, 1, length(indent)) == indent) line = substr(line, length(indent) + 1); print line }
    !inside && !found && marker($0, name) { inside = 1; match($0, /^[ \t]*/); indent = substr($0, 1, RLENGTH) }
    END { exit found ? 0 : 1 }
  ' "$1"
}

n=0
while read -r file name; do
  n=$((n + 1))
  if [ ! -f "$file" ]; then
    echo "check-integration-examples: $doc quotes $file, which does not exist"
    fail=1
    continue
  fi
  if ! region "$file" "$name" > "$tmp/source.$n"; then
    echo "check-integration-examples: $file has no complete excerpt \"$name\" (quoted by $doc)"
    fail=1
    continue
  fi
  if ! cmp -s "$tmp/quoted.$n" "$tmp/source.$n"; then
    echo "check-integration-examples: $doc's excerpt \"$name\" differs from $file:"
    diff "$tmp/quoted.$n" "$tmp/source.$n" || true
    fail=1
  fi
done < "$tmp/pairs"

# Every marked excerpt of a quoted file is quoted.
for file in $(cut -d' ' -f1 "$tmp/pairs" | sort -u); do
  [ -f "$file" ] || continue
  for name in $(sed -n -e 's|^[ \t]*/\* excerpt: \([^ ]*\) \*/$|\1|p' -e 's|^[ \t]*// excerpt: \([^ ]*\)$|\1|p' "$file"); do
    grep -qx "$file $name" "$tmp/pairs" || { echo "check-integration-examples: $file marks excerpt \"$name\", which $doc does not quote"; fail=1; }
  done
done

[ "$fail" = 0 ] || exit 1
echo "check-integration-examples: $doc's $n excerpts match $(cut -d' ' -f1 "$tmp/pairs" | sort -u | wc -l) example files"

#!/bin/sh
# Code and docs cite docs/*.md by section name, as (docs/DESIGN.md, "Planting"),
# never by number: every name cited must be a heading of that document, so a
# renamed section fails here instead of leaving dangling citations.
set -e
failed=0
# One line per cited name: "docs/X.md NAME" (a citation may name several: "A" and "B").
citations=$(git grep -h -o -E 'docs/[A-Z]+\.md[,:]? "[^"]+"( and "[^"]+")*' -- . ':!*.mfpt' |
  sed 's/[,:]\{0,1\} "/ "/; s/" and "/"\n"/g' | awk '/^docs\// { doc = $1; sub(/^[^ ]* /, ""); print doc " " $0; next } { print doc " " $0 }' || true)
checked=0
while IFS= read -r citation; do
  [ -n "$citation" ] || continue
  doc=${citation%% *}
  name=$(printf '%s' "$citation" | sed 's/^[^ ]* "\(.*\)"$/\1/')
  checked=$((checked + 1))
  if [ ! -f "$doc" ]; then
    echo "check-doc-citations: $doc does not exist (cited as: $citation)"; failed=1
  elif ! grep -q -x -F "## $name" "$doc" && ! grep -q -x -F "### $name" "$doc"; then
    echo "check-doc-citations: $doc has no section \"$name\" (cited as: $citation)"; failed=1
  fi
done <<CITED
$citations
CITED
if git grep -n -E '(DESIGN|API)(\.md)? ?§' -- . ':!*.mfpt' ':!*.png'; then
  echo "check-doc-citations: the lines above cite a section by number"; failed=1
fi
[ "$failed" = 0 ] || exit 1
echo "check-doc-citations: $checked citations name sections of docs/ that exist"

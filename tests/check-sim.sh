#!/bin/sh
# mfp-sim on its built-in course and on every example scenario: each must
# run and meet its bounds (--check: sole, pop, stretch, skate and body within
# each segment's bounds, gaps falling back to FK); the course's picture must be
# well-formed XML with every layer, and draw the backs of the characters with
# align_body (the second quadruped, 4, and the climber, 5; the climber's beside
# its wall). Usage: check-sim.sh SIM OUT_DIR
set -e
sim="$1"
out="$2"
mkdir -p "$out"
$RUN "$sim" --check --quiet --svg "$out/course.svg" --csv "$out/course.csv" > "$out/course.check" \
  || { cat "$out/course.check"; echo "check-sim: the built-in course is out of bounds"; exit 1; }
count=0
for f in examples/*.json; do
  [ -e "$f" ] || continue
  name=$(basename "$f" .json)
  $RUN "$sim" "$f" --check --quiet > "$out/$name.check" \
    || { cat "$out/$name.check"; echo "check-sim: $f is out of bounds"; exit 1; }
  count=$((count + 1))
done
# A bad scenario file: a message naming the JSON path, exit 1, no crash.
printf '{"frames": 10, "characters": [{"gait": {"kind": "walk", "sped": 1}}]}' > "$out/bad.json"
if $RUN "$sim" "$out/bad.json" > "$out/bad.out" 2>&1; then echo "check-sim: a bad file was accepted"; exit 1; fi
grep -q 'characters\[0\].gait.sped: unknown key' "$out/bad.out" \
  || { cat "$out/bad.out"; echo "check-sim: the bad file's message names no JSON path"; exit 1; }
xmllint --noout "$out/course.svg" || { echo "check-sim: the course's SVG is not well-formed"; exit 1; }
for layer in terrain fk-paths ik-paths contacts plants pelvis body footprints legend; do
  grep -q "id=\"$layer\"" "$out/course.svg" || { echo "check-sim: the SVG lacks layer $layer"; exit 1; }
done
# The body layer's groups: exactly the aligned characters'.
backs=$(sed -n '/^<g id="body"/,/^<g id="ik-paths"/p' "$out/course.svg" | sed -n 's/^<g clip-path="[^"]*" data-character="\([0-9]*\)">$/\1/p' | tr '\n' ' ')
[ "$backs" = "4 5 " ] || { echo "check-sim: the SVG draws backs for characters '$backs', not '4 5 '"; exit 1; }
# Over time (the climber, 5) each back is drawn beside the wall under it, and only there.
walls=$(sed -n '/^<g id="body"/,/^<g id="ik-paths"/p' "$out/course.svg" \
  | sed -n -e 's/^<g clip-path="[^"]*" data-character="\([0-9]*\)">$/\1/p' -e 's/^<g fill="[^"]*" stroke="none" data-surface="under the back">$/wall/p' \
  | grep -B1 '^wall$' | grep -v '^wall$' | tr '\n' ' ')
[ "$walls" = "5 " ] || { echo "check-sim: the SVG draws the wall under the backs of characters '$walls', not '5 '"; exit 1; }
rows=$(wc -l < "$out/course.csv")
[ "$rows" -gt 1000 ] || { echo "check-sim: the CSV has only $rows lines"; exit 1; }
echo "check-sim: the built-in course and $count examples within bounds; SVG well-formed with every layer, backs drawn for the aligned characters, the climber's beside its wall; CSV $rows lines; a bad file rejected by JSON path"

#!/bin/sh
# The build installs nothing by itself, and builds where Debian's packages are not:
#  1. make's plans (make -n) for the library, a test program and the simulator, natively and for
#     Windows, run no installer (install-deps.sh, apt-get, dpkg);
#  2. install-deps.sh on a machine without dpkg installs nothing, says what mfp needs, exits 0;
#  3. a missing libfixmath source is named before anything compiles;
#  4. with FIXMATH_SRC, a native libmfp.a holds fix16.o itself: the replayer links without
#     -llibfixmath and replays every golden trace;
#  5. the fetched libfixmath tarball passes tools/fetch-debian-source.sh's check against its .dsc,
#     and a copy with one byte changed fails it.
# Usage: check-build-hygiene.sh MAKE FIXMATH_SRC
set -e
make_cmd="$1"
fixmath_src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "check-build-hygiene: $*"; exit 1; }

for plan in "all" "$tmp/plan/tests/test_convert $tmp/plan/mfp-sim" \
            "CROSS=x86_64-w64-mingw32- FIXMATH_SRC=$fixmath_src CMOCKA_SRC=$tmp/cmocka all"; do
  # shellcheck disable=SC2086 # plan is a list of make arguments
  $make_cmd --no-print-directory -n -B BUILD_DIR="$tmp/plan" $plan > "$tmp/plan.log" 2>&1 ||
    { cat "$tmp/plan.log"; fail "make -n $plan failed"; }
  if grep -nE 'install-deps|apt-get|dpkg ' "$tmp/plan.log"; then
    fail "make $plan would install something (above)"
  fi
done

MFP_DPKG_QUERY=/nonexistent/dpkg-query tools/install-deps.sh > "$tmp/no-dpkg.log" 2>&1 ||
  { cat "$tmp/no-dpkg.log"; fail "install-deps.sh failed on a machine without dpkg"; }
grep -q 'nothing installed' "$tmp/no-dpkg.log" && grep -q 'libfixmath' "$tmp/no-dpkg.log" ||
  { cat "$tmp/no-dpkg.log"; fail "install-deps.sh without dpkg does not say what mfp needs"; }

if $make_cmd --no-print-directory -s BUILD_DIR="$tmp/missing" FIXMATH_SRC=/nonexistent all > "$tmp/missing.log" 2>&1; then
  fail "a build with FIXMATH_SRC=/nonexistent succeeded"
fi
grep -q 'FIXMATH_SRC=/nonexistent holds no libfixmath/fix16.c' "$tmp/missing.log" ||
  { cat "$tmp/missing.log"; fail "a missing libfixmath source is not named"; }
[ -z "$(find "$tmp/missing" -name '*.o' 2>/dev/null)" ] || fail "objects were compiled before the missing source was named"

$make_cmd --no-print-directory -s BUILD_DIR="$tmp/source" FIXMATH_SRC="$fixmath_src" OPT=-O1 \
  "$tmp/source/mfp-replay" > "$tmp/source.log" 2>&1 || { cat "$tmp/source.log"; fail "the FIXMATH_SRC build failed"; }
nm "$tmp/source/libmfp.a" | grep -q ' T fix16_div$' || fail "libmfp.a built with FIXMATH_SRC holds no fix16_div"
"$tmp/source/mfp-replay" tests/golden/traces/*.mfpt > "$tmp/replay.log" 2>&1 ||
  { cat "$tmp/replay.log"; fail "the FIXMATH_SRC build's replayer disagrees with the golden traces"; }
download=$(ls -d "$(dirname "$fixmath_src")"/download/libfixmath-* | head -n 1)
dsc=$(ls "$download"/*.dsc)
orig=$(ls "$download"/*.orig.tar.* | grep -v '\.asc$')
tools/fetch-debian-source.sh --verify "$dsc" "$orig" || fail "the fetched $(basename "$orig") fails its own check"
cp "$orig" "$tmp/$(basename "$orig")"
printf 'x' | dd of="$tmp/$(basename "$orig")" bs=1 seek=4096 conv=notrunc 2> /dev/null
if tools/fetch-debian-source.sh --verify "$dsc" "$tmp/$(basename "$orig")" 2> "$tmp/verify.log"; then
  fail "a tarball with a changed byte passes the check against $(basename "$dsc")"
fi

echo "check-build-hygiene: make plans no install (library, tests, simulator, Windows); without dpkg install-deps says what is needed; a missing libfixmath is named; FIXMATH_SRC gives a self-contained libmfp.a whose replayer links no -llibfixmath: $(grep 'traces match' "$tmp/replay.log"); a changed byte in libfixmath's tarball fails its .dsc check"

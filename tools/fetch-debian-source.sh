#!/bin/sh
# Fetches a library's upstream source through Debian's archive, for the
# platforms that have no package of it (Windows, WebAssembly):
#
#   fetch-debian-source.sh SOURCE BINARY DEST     e.g. libfixmath libfixmath-dev build/deps
#   fetch-debian-source.sh --verify DSC ORIG      the checksum check alone
#
# The version is the one of the installed BINARY package (the system library
# the tests compare the new build with), else apt's candidate. apt-get source
# checks every file against the archive's signed index; the upstream tarball
# (.orig.tar.*) is then checked again here against the SHA-256 its .dsc
# lists, and unpacked into DEST/SOURCE (its top folder stripped). Debian's
# own changes are not applied: libfixmath's are missing from the archive, and
# cmocka (the test harness) needs none. Needs deb-src entries in apt's
# sources (make deps-windows / deps-wasm add them). Idempotent: a source
# already unpacked at that version is kept.
set -e

# The SHA-256 the .dsc lists for ORIG (by file name) must be ORIG's own.
verify() {
  dsc="$1"
  orig="$2"
  name=$(basename "$orig")
  want=$(awk -v name="$name" '/^Checksums-Sha256:/ {inside = 1; next} /^[^ ]/ {inside = 0}
    inside && $3 == name {print $1}' "$dsc")
  [ -n "$want" ] || { echo "fetch-debian-source: $dsc lists no SHA-256 for $name" >&2; return 1; }
  got=$(sha256sum "$orig" | cut -d' ' -f1)
  [ "$got" = "$want" ] || { echo "fetch-debian-source: $name has SHA-256 $got, but $dsc says $want" >&2; return 1; }
}

if [ "$1" = --verify ]; then
  verify "$2" "$3"
  exit
fi

source="$1"
binary="$2"
dest="$3"
# One fetch into DEST at a time (deps-windows and deps-wasm may run at once under make -j).
mkdir -p "$dest"
if [ -z "${MFP_FETCH_LOCKED:-}" ] && command -v flock > /dev/null 2>&1; then
  MFP_FETCH_LOCKED=1 exec flock "$dest/.fetch.lock" "$0" "$@"
fi
# One line per installed architecture (cross builds add foreign ones): they are one version.
version=$(dpkg-query -W -f='${source:Version}\n' "$binary" 2>/dev/null | head -n 1 || true)
[ -n "$version" ] || version=$(apt-cache showsrc "$source" 2>/dev/null | sed -n 's/^Version: //p' | head -n 1)
[ -n "$version" ] || { echo "fetch-debian-source: apt knows no source package $source (deb-src entries missing? make deps-windows adds them)" >&2; exit 1; }

stamp="$dest/$source/.debian-source"
[ -f "$stamp" ] && [ "$(cat "$stamp")" = "$source $version" ] && exit 0

download="$dest/download/$source-$version"
rm -rf "$download"
mkdir -p "$download"
# A Debian part the archive no longer has makes apt-get fail after the
# upstream tarball arrived (libfixmath's debian.tar.xz: 404); what counts is
# the .dsc and the tarball, checked below.
(cd "$download" && apt-get source --download-only -qq "$source=$version" > apt.log 2>&1) || true
dsc=$(ls "$download"/*.dsc 2>/dev/null | head -n 1)
orig=$(ls "$download"/*.orig.tar.* 2>/dev/null | grep -v '\.asc$' | head -n 1)
if [ -z "$dsc" ] || [ -z "$orig" ]; then
  cat "$download/apt.log" >&2
  echo "fetch-debian-source: apt-get source $source=$version brought no .dsc and .orig tarball" >&2
  exit 1
fi
verify "$dsc" "$orig"

rm -rf "$dest/$source" "$dest/$source.partial"
mkdir -p "$dest/$source.partial"
tar -xf "$orig" -C "$dest/$source.partial" --strip-components=1
mv "$dest/$source.partial" "$dest/$source"
echo "$source $version" > "$stamp"
echo "fetch-debian-source: $source $version ($(basename "$orig"), SHA-256 as its .dsc says) in $dest/$source"

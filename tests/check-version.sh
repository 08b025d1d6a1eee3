#!/bin/sh
# The version has one home, mfp.h (MFP_VERSION_MAJOR/MINOR/PATCH). The Makefile
# and CMakeLists.txt read it from there (libmfp.so's name, mfp.pc, the CMake
# package); everything that must state it itself is checked against it here:
# CHANGELOG.md's newest entry, the Rust crate (Cargo.toml and Cargo.lock) and
# the Unity package (package.json). Usage: check-version.sh [INSTALLED_MFP_PC]
set -e
part() { sed -n "s/^#define MFP_VERSION_$1 \([0-9]*\)\$/\1/p" capi/include/mfp.h; }
version="$(part MAJOR).$(part MINOR).$(part PATCH)"
case "$version" in
  [0-9]*.[0-9]*.[0-9]*) ;;
  *) echo "check-version: mfp.h's MFP_VERSION_* do not read as a version ('$version')"; exit 1 ;;
esac

failed=0
expect() {  # what, the version it states
  if [ "$2" != "$version" ]; then
    echo "check-version: $1 says '$2', mfp.h says $version"
    failed=1
  fi
}
expect "CHANGELOG.md's newest entry" "$(sed -n 's/^## \([0-9][0-9.]*\).*/\1/p' CHANGELOG.md | head -n 1)"
expect "bindings/rust/Cargo.toml" "$(sed -n '/^\[package\]/,/^\[/s/^version = "\(.*\)"$/\1/p' bindings/rust/Cargo.toml)"
expect "bindings/rust/Cargo.lock" "$(sed -n '/^name = "mfp"$/{n;s/^version = "\(.*\)"$/\1/p;}' bindings/rust/Cargo.lock)"
expect "bindings/csharp/package.json" "$(sed -n 's/^  "version": "\(.*\)",$/\1/p' bindings/csharp/package.json)"
if [ -n "$1" ]; then
  expect "$1" "$(sed -n 's/^Version: //p' "$1")"
fi
[ "$failed" = 0 ] || exit 1
echo "check-version: $version in mfp.h, CHANGELOG.md, Cargo.toml, Cargo.lock, package.json${1:+ and the installed mfp.pc}"

#!/bin/sh
# Installs the Debian packages mfp needs, if any are missing. Idempotent and
# silent when everything is already there. The only script that installs:
# make deps (and deps-cross, deps-windows, deps-wasm) call it, a build never.
#
#   install-deps.sh                the host's packages
#   install-deps.sh CROSS          and a Linux cross toolchain (aarch64-linux-gnu-, ...)
#   install-deps.sh windows        and mingw-w64 + wine (x86_64-w64-mingw32- works too)
#   install-deps.sh wasm           and emscripten + node
#
# windows and wasm also add deb-src entries to apt's sources, so that
# tools/fetch-debian-source.sh can fetch libfixmath's and cmocka's source
# (neither has a package for those platforms). On a machine without dpkg
# nothing is installed: the script says what mfp needs, and exits 0, so that
# make still builds what it can.
set -e

packages="g++ make libfixmath-dev libcmocka-dev libglm-dev nlohmann-json3-dev clang libclang-rt-14-dev libxxhash-dev libxml2-utils pkg-config mono-mcs mono-runtime libnunit-cil-dev nunit-console valgrind libbenchmark-dev cmake"

# A cross prefix (aarch64-linux-gnu-) needs its compiler and libfixmath for
# that architecture.
# One run at a time: make test's platform targets (deps-cross, deps-windows,
# deps-wasm) may start at once under -j, and apt and dpkg take one at a time.
if [ -z "${MFP_DEPS_LOCKED:-}" ] && command -v flock > /dev/null 2>&1; then
  MFP_DEPS_LOCKED=1 exec flock "${TMPDIR:-/tmp}/mfp-install-deps.lock" "$0" "$@"
fi

cross="${1:-}"
sources=""
case "$cross" in
  windows|x86_64-w64-mingw32-)
    # wine64 is headless by itself (tools/wine-run.sh unsets DISPLAY); dpkg-dev
    # for apt-get source (tools/fetch-debian-source.sh).
    packages="$packages g++-mingw-w64-x86-64-posix wine64 xz-utils dpkg-dev"
    sources=yes
    cross="" ;;
  wasm)
    packages="$packages emscripten nodejs xz-utils dpkg-dev"
    sources=yes
    cross="" ;;
esac
if [ -n "$cross" ]; then
  triplet="${cross%-}"
  case "$triplet" in
    aarch64-linux-gnu) arch=arm64 ;;
    arm-linux-gnueabihf) arch=armhf ;;
    i686-linux-gnu) arch=i386 ;;
    powerpc64le-linux-gnu) arch=ppc64el ;;
    s390x-linux-gnu) arch=s390x ;;
    *) echo "install-deps: unknown cross prefix '$cross'" >&2; exit 1 ;;
  esac
  # xxhash is used header-only (XXH_INLINE_ALL), so the host's header serves.
  packages="$packages g++-$triplet libfixmath-dev:$arch qemu-user"
  # cmocka for s390x has a version skew on the Debian mirror:
  # there only the library, mfp-sim and the demo build, not the tests.
  [ "$arch" = s390x ] || packages="$packages libcmocka-dev:$arch"
fi

# MFP_DPKG_QUERY: the dpkg-query to use (tests/check-build-hygiene.sh names a
# missing one, to see this machine as one without dpkg).
dpkg_query="${MFP_DPKG_QUERY:-dpkg-query}"
if ! command -v "$dpkg_query" > /dev/null 2>&1; then
  echo "install-deps: no dpkg here (not Debian): nothing installed. mfp needs:"
  echo "  the library: a C++17 compiler and libfixmath (or FIXMATH_SRC=<its source>, see README)"
  echo "  make test:   cmocka, GLM, nlohmann-json, xxhash, clang with libFuzzer, valgrind,"
  echo "               Google Benchmark, mono, NUnit 2.6 (nunit-console), cargo, xmllint,"
  echo "               pkg-config, cmake"
  echo "  Debian's names: $packages"
  exit 0
fi

# deb-src entries mirroring the deb ones (Debian's sources.list and deb822
# .sources formats), for apt-get source.
add_source_entries() {
  list=/etc/apt/sources.list.d/mfp-deb-src.sources
  if grep -rqsE '^(deb-src |Types:.*deb-src)' /etc/apt/sources.list /etc/apt/sources.list.d/; then
    return 1
  fi
  echo "install-deps: adding deb-src entries ($list) for the sources of libfixmath and cmocka"
  {
    for f in /etc/apt/sources.list.d/*.sources; do
      # Debian's archive only (a third-party repository may have no sources).
      [ -f "$f" ] && [ "$f" != "$list" ] && grep -q '^URIs:.*/debian' "$f" &&
        sed -e 's/^Types:.*/Types: deb-src/' "$f" && echo
    done
  } | $sudo tee "$list.new" > /dev/null
  [ -f /etc/apt/sources.list ] && sed -n 's|^deb \(.*/debian.*\)$|deb-src \1|p' /etc/apt/sources.list | \
    $sudo tee /etc/apt/sources.list.d/mfp-deb-src.list > /dev/null
  $sudo mv "$list.new" "$list"
  return 0
}

# A package counts as present when it is installed for the native
# architecture (or is architecture-independent); "name:arch" asks for that
# architecture. With foreign architectures added, dpkg lists one line each.
native=$(dpkg --print-architecture)
missing=""
for p in $packages; do
  case "$p" in
    *:*) want="${p#*:}" ;;
    *) want="$native" ;;
  esac
  if ! "$dpkg_query" -W -f='${db:Status-Status} ${Architecture}\n' "$p" 2>/dev/null |
       grep -qE "^installed ($want|all)\$"; then
    missing="$missing $p"
  fi
done
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
update=""
[ -n "$sources" ] && add_source_entries && update=yes
[ -z "$missing" ] && [ -z "$update" ] && exit 0
if [ -z "$missing" ]; then
  $sudo apt-get update -qq
  exit 0
fi

echo "install-deps: installing$missing"
if [ -n "$cross" ] && ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
  $sudo dpkg --add-architecture "$arch"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends $missing >/dev/null

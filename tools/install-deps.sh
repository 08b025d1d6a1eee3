#!/bin/sh
# Installs the Debian packages mfp needs, if any are missing. Idempotent and
# silent when everything is already there. Usage: install-deps.sh [CROSS]
set -e

packages="libfixmath-dev libcmocka-dev libglm-dev nlohmann-json3-dev clang libclang-rt-14-dev libxxhash-dev libxml2-utils pkg-config mono-mcs mono-runtime valgrind libbenchmark-dev"

# A cross prefix (aarch64-linux-gnu-) needs its compiler and libfixmath for
# that architecture.
cross="${1:-}"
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
  # cmocka for s390x has a version skew on the Debian mirror (DESIGN §4):
  # there only the library, mfp-sim and the demo build, not the tests.
  [ "$arch" = s390x ] || packages="$packages libcmocka-dev:$arch"
fi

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
  if ! dpkg-query -W -f='${db:Status-Status} ${Architecture}\n' "$p" 2>/dev/null |
       grep -qE "^installed ($want|all)\$"; then
    missing="$missing $p"
  fi
done
[ -z "$missing" ] && exit 0

echo "install-deps: installing$missing"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
if [ -n "$cross" ] && ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
  $sudo dpkg --add-architecture "$arch"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends $missing >/dev/null

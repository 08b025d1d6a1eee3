#!/bin/sh
# Runs a cross-built program under qemu-user: qemu-run.sh TRIPLET PROGRAM ARGS...
# The loader and libraries come from the cross toolchain's /usr/<triplet>;
# its lib folder also goes first on the guest's library path, because the
# loader would otherwise pick up a multiarch libc of another build (that
# crashes on ppc64el). A caller's LD_LIBRARY_PATH is kept in front.
triplet="$1"
shift
case "$triplet" in
  i686-linux-gnu) qemu=qemu-i386 ;;
  aarch64-linux-gnu) qemu=qemu-aarch64 ;;
  arm-linux-gnueabihf) qemu=qemu-arm ;;
  powerpc64le-linux-gnu) qemu=qemu-ppc64le ;;
  s390x-linux-gnu) qemu=qemu-s390x ;;
  *) echo "qemu-run: unknown triplet '$triplet'" >&2; exit 2 ;;
esac
path="/usr/$triplet/lib"
[ -n "${LD_LIBRARY_PATH:-}" ] && path="$LD_LIBRARY_PATH:$path"
exec "$qemu" -L "/usr/$triplet" -E "LD_LIBRARY_PATH=$path" "$@"

#!/bin/sh
# The shared library exports mfp_* and nothing else (mfp.h: MFP_API).
set -e
lib="$1"
nm="${NM:-nm}"
bad=$($nm -D --defined-only "$lib" | awk '{print $NF}' | grep -v '^mfp_' | grep -v '^MFP_1$' || true)
if [ -n "$bad" ]; then
  echo "check-exports: $lib exports symbols outside mfp_*:"
  echo "$bad"
  exit 1
fi
soname=$(${CROSS}readelf -d "$lib" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
[ "$soname" = libmfp.so.1 ] || { echo "check-exports: SONAME is '$soname', not libmfp.so.1"; exit 1; }
count=$($nm -D --defined-only "$lib" | grep -c ' T mfp_')
echo "check-exports: $count mfp_* functions, nothing else exported, SONAME $soname"

#!/bin/sh
# The shared library exports exactly mfp.h's MFP_API functions and nothing else, each with the
# symbol version MFP_<MFP_VERSION_MAJOR> (capi/mfp.map). Its SONAME is libmfp.so.<MFP_VERSION_MAJOR>.
# Usage: check-exports.sh LIBRARY
set -e
. tests/list-checks.sh
lib="$1"
nm="${NM:-nm}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

$nm -D --defined-only --with-symbol-versions "$lib" | awk '{print $NF}' > "$tmp/exported"
bad=$(grep -v '^mfp_[a-z0-9_]*@@MFP_[0-9.]*$' "$tmp/exported" | grep -v '^MFP_[0-9.]*$' || true)
if [ -n "$bad" ]; then
  echo "check-exports: $lib exports symbols outside mfp_*, or without a version:"
  echo "$bad"
  exit 1
fi

major=$(sed -n 's/^#define MFP_VERSION_MAJOR \([0-9]*\)$/\1/p' capi/include/mfp.h)
mfp_api_functions | sed "s/\$/@@MFP_$major/" | LC_ALL=C sort > "$tmp/expected"
if lists_differ "check-exports: $lib's exports differ from mfp.h's MFP_API functions and mfp.map's versions (< expected, > exported):" \
  "$(cat "$tmp/expected")" "$(grep '^mfp_' "$tmp/exported" | LC_ALL=C sort)"; then
  exit 1
fi

soname=$(${CROSS}readelf -d "$lib" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
[ "$soname" = "libmfp.so.$major" ] || { echo "check-exports: SONAME is '$soname', not libmfp.so.$major"; exit 1; }
echo "check-exports: exactly mfp.h's $(wc -l < "$tmp/expected") functions exported (at MFP_$major), nothing else, SONAME $soname"

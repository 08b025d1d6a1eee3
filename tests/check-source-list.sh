#!/bin/sh
# capi/library-sources.txt, the one list the Makefile and CMakeLists.txt build the library from,
# names exactly the .cpp files under core/ and capi/src/: a new file left off it (or a listed
# file gone) fails here rather than in one build system only.
set -e
. tests/list-checks.sh
listed=$(sed -e '/^[[:space:]]*$/d' -e '/^#/d' capi/library-sources.txt | LC_ALL=C sort)
on_disk=$(find core capi/src -name '*.cpp' | LC_ALL=C sort)
if lists_differ "check-source-list: capi/library-sources.txt (<) differs from the .cpp files on disk (>):" \
  "$listed" "$on_disk"; then
  exit 1
fi
echo "check-source-list: capi/library-sources.txt names exactly the library's $(echo "$listed" | wc -l) sources"

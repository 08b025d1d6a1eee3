#!/bin/sh
# capi/library-sources.txt, the one list the Makefile and CMakeLists.txt build the library from,
# names exactly the .cpp files under core/ and capi/src/: a new file left off it (or a listed
# file gone) fails here rather than in one build system only.
set -e
listed=$(sed -e '/^[[:space:]]*$/d' -e '/^#/d' capi/library-sources.txt | sort)
on_disk=$(find core capi/src -name '*.cpp' | sort)
if [ "$listed" != "$on_disk" ]; then
  echo "check-source-list: capi/library-sources.txt (<) differs from the .cpp files on disk (>):"
  printf '%s\n' "$listed" > /tmp/check-source-list.$$
  printf '%s\n' "$on_disk" | diff /tmp/check-source-list.$$ - || true
  rm -f /tmp/check-source-list.$$
  exit 1
fi
echo "check-source-list: capi/library-sources.txt names exactly the library's $(echo "$listed" | wc -l) sources"

#!/bin/sh
# clang for mingw-w64 (clang++ --target=x86_64-w64-mingw32, on mingw-w64's headers) compiles every
# library source as mfp.dll's build does (MFP_EXPORTS, MFP_DLL: MFP_API is dllexport) with
# -Wall -Wextra -Werror and no -Wno- flag. gcc's mingw build is make windows itself.
# Usage: check-mingw-clang.sh FIXMATH_SRC HOST_HEADERS (the folder with xxhash.h)
set -e
fixmath_src="$1"
host_headers="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# libstdc++'s include folders from mingw-w64's g++ (clang finds mingw-w64's C headers itself, and
# has its own intrinsics).
includes=$(x86_64-w64-mingw32-g++ -x c++ -E -v - < /dev/null 2>&1 |
  sed -n '/^#include <...> search starts here:/,/^End of search list/p' | grep '/c++' | sed 's/^ */-isystem /')
[ -n "$includes" ] || { echo "check-mingw-clang: found no libstdc++ headers of x86_64-w64-mingw32-g++"; exit 1; }
count=0
for source in $(sed -e '/^[[:space:]]*$/d' -e '/^#/d' capi/library-sources.txt); do
  # shellcheck disable=SC2086 # includes is a list of flags
  clang++ --target=x86_64-w64-mingw32 -nostdinc++ $includes -std=c++17 -Wall -Wextra -Werror \
    -fno-exceptions -fno-rtti -fvisibility=hidden -DMFP_EXPORTS -DMFP_DLL -Icore -Icapi/include \
    -I"$fixmath_src" -I"$host_headers" -c "$source" -o "$tmp/object.o" 2> "$tmp/errors" ||
    { cat "$tmp/errors"; echo "check-mingw-clang: clang for mingw-w64 fails on $source"; exit 1; }
  count=$((count + 1))
done
echo "check-mingw-clang: clang++ --target=x86_64-w64-mingw32 compiles all $count library sources for mfp.dll with -Werror, no -Wno- flag"

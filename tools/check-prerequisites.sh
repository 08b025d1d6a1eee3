#!/bin/sh
# Says what the library's build is missing, before the first compiler error
# would: the C++ compiler itself, and libfixmath's header, from the system
# (Debian: libfixmath-dev, which make deps installs) or from FIXMATH_SRC.
# Quiet when everything is there.
# Environment: CXX, FIXMATH_SRC.
cxx="${CXX:-c++}"
compiler=${cxx%% *}
if ! command -v "$compiler" > /dev/null 2>&1; then
  echo "mfp: no C++ compiler '$compiler' here (on Debian, make deps installs g++; or set CXX)." >&2
  exit 1
fi
if [ -n "${FIXMATH_SRC:-}" ]; then
  [ -f "$FIXMATH_SRC/libfixmath/fix16.c" ] && exit 0
  echo "mfp: FIXMATH_SRC=$FIXMATH_SRC holds no libfixmath/fix16.c." >&2
  echo "     make deps-windows / make deps-wasm fetch it there; or point FIXMATH_SRC at libfixmath's source." >&2
  exit 1
fi
echo '#include <libfixmath/fix16.h>' | $cxx -x c++ -E - > /dev/null 2>&1 && exit 0
echo "mfp: $cxx finds no <libfixmath/fix16.h>. The library needs libfixmath:" >&2
echo "     on Debian, make deps (package libfixmath-dev);" >&2
echo "     elsewhere, FIXMATH_SRC=<libfixmath's source, the folder holding libfixmath/fix16.c> builds it in." >&2
exit 1

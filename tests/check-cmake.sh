#!/bin/sh
# The CMake build (CMakeLists.txt) as its consumers use it. Natively: mfp configured, built and
# installed static, then shared, into temporary prefixes; a C-only project finds each with
# find_package(mfp CONFIG) and builds the golden-trace replayer (tools/trace/replay.c) against
# mfp::mfp, which must replay every golden trace and catch every corrupted copy; then the same
# replayer in a project that builds mfp through add_subdirectory.
#
#   check-cmake.sh                      native (gcc or whatever CMake finds)
#   check-cmake.sh --toolchain windows  mingw-w64 (tests/cmake/mingw-toolchain.cmake): static and
#                                       shared; mfp.dll exports exactly mfp.h's MFP_API functions
#                                       and imports only system DLLs (tests/check-dll.sh); replays
#                                       under wine
#   check-cmake.sh --toolchain wasm     emscripten (emcmake), static; replays under node
#
# Environment: CMAKE_EXTRA (more arguments for every configure step), MFP_LIBFIXMATH_SOURCE_DIR
# (libfixmath's source tree, compiled into mfp: required by --toolchain, optional natively,
# where the system's libfixmath is the default).
set -e
cd "$(dirname "$0")/.."
root=$(pwd)

toolchain=native
case "$1" in
  "") ;;
  --toolchain)
    toolchain="$2"
    case "$toolchain" in windows|wasm) ;; *) echo "check-cmake: unknown toolchain '$toolchain' (windows, wasm)" >&2; exit 2 ;; esac ;;
  *) echo "usage: check-cmake.sh [--toolchain windows|wasm]" >&2; exit 2 ;;
esac

tmp=$(mktemp -d)
# wine leaves its server running a few seconds after a program ends: stop this prefix's first.
cleanup() {
  if [ -d "$tmp/wineprefix" ]; then
    WINEPREFIX="$tmp/wineprefix" "$(command -v wineserver || echo /usr/lib/wine/wineserver)" -k 2> /dev/null || true
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT

fixmath_src="${MFP_LIBFIXMATH_SOURCE_DIR:-}"
if [ "$toolchain" != native ] && [ -z "$fixmath_src" ]; then
  echo "check-cmake: --toolchain $toolchain needs MFP_LIBFIXMATH_SOURCE_DIR (libfixmath's source;" \
       "make deps-$toolchain fetches it into build/deps/src/libfixmath)" >&2
  exit 2
fi
if [ -n "$fixmath_src" ]; then
  [ -f "$fixmath_src/libfixmath/fix16.c" ] ||
    { echo "check-cmake: MFP_LIBFIXMATH_SOURCE_DIR=$fixmath_src holds no libfixmath/fix16.c" >&2; exit 2; }
  fixmath_src=$(cd "$fixmath_src" && pwd)
fi

# Relative paths: wine and node (NODERAWFS) open them from this folder as they are.
traces=$(ls tests/golden/traces/*.mfpt)
# shellcheck disable=SC2086 # counting words
trace_count=$(echo $traces | wc -w | tr -d ' ')
version_part() { sed -n "s/^#define MFP_VERSION_$1 \([0-9]*\)\$/\1/p" capi/include/mfp.h; }
version="$(version_part MAJOR).$(version_part MINOR).$(version_part PATCH)"

# Per toolchain: how to configure, what to pass, how to run a program, what the replayer is called.
configure="cmake"
cross_args=""
exe_flags=""
runner=""
replay_name=replay
case "$toolchain" in
  windows)
    command -v x86_64-w64-mingw32-g++ > /dev/null || { echo "check-cmake: no x86_64-w64-mingw32-g++ (mingw-w64)" >&2; exit 2; }
    cross_args="-DCMAKE_TOOLCHAIN_FILE=$root/tests/cmake/mingw-toolchain.cmake"
    # Self-contained programs (libgcc, libstdc++, winpthread linked in), as the Makefile's.
    exe_flags="-static"
    replay_name=replay.exe
    runner="tools/wine-run.sh $tmp/wineprefix" ;;
  wasm)
    command -v emcmake > /dev/null || { echo "check-cmake: no emcmake (emscripten)" >&2; exit 2; }
    [ -n "${NODE_PATH:-}" ] || [ ! -d /usr/share/nodejs ] || export NODE_PATH=/usr/share/nodejs
    configure="emcmake cmake"
    # The host's files (NODERAWFS), the module compiled synchronously, the exit status kept.
    exe_flags="-sNODERAWFS=1 -sWASM_ASYNC_COMPILATION=0 -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1"
    replay_name=replay.js
    runner="tools/node-run.sh" ;;
esac

# run WHAT COMMAND...: the command's output goes to a log, shown only when it fails.
run() {
  what="$1"
  shift
  "$@" > "$tmp/log" 2>&1 || { cat "$tmp/log"; echo "check-cmake: FAILED ($toolchain): $what"; exit 1; }
}

fail() {
  echo "check-cmake: FAILED ($toolchain): $*"
  exit 1
}

# configure WHAT SOURCE BUILD ARGS...
configure() {
  what="$1" source="$2" build="$3"
  shift 3
  # shellcheck disable=SC2086 # configure, cross_args and CMAKE_EXTRA are word lists
  run "$what: configure" $configure -S "$source" -B "$build" $cross_args "$@" ${CMAKE_EXTRA:-}
}

# configure_mfp WHAT SOURCE BUILD ARGS...: configure with mfp's options (-Werror on its
# sources, and the libfixmath source tree if given).
configure_mfp() {
  what="$1" source="$2" build="$3"
  shift 3
  if [ -n "$fixmath_src" ]; then
    configure "$what" "$source" "$build" -DMFP_WARNINGS_AS_ERRORS=ON "-DMFP_LIBFIXMATH_SOURCE_DIR=$fixmath_src" "$@"
  else
    configure "$what" "$source" "$build" -DMFP_WARNINGS_AS_ERRORS=ON "$@"
  fi
}

# build_mfp NAME SHARED: configures, builds and installs mfp into $tmp/NAME/prefix.
build_mfp() {
  name="$1" shared="$2"
  dir="$tmp/$name"
  configure_mfp "$name mfp" "$root" "$dir/build" -DBUILD_SHARED_LIBS="$shared" -DCMAKE_INSTALL_PREFIX="$dir/prefix"
  run "$name mfp: build" cmake --build "$dir/build" -j 2
  run "$name mfp: install" cmake --install "$dir/build"
  for f in include/mfp.h include/mfp.hpp include/mfp/context.hpp include/mfp/glm.hpp \
           lib/cmake/mfp/mfpConfig.cmake lib/cmake/mfp/mfpConfigVersion.cmake lib/cmake/mfp/mfpTargets.cmake; do
    [ -f "$dir/prefix/$f" ] || fail "$name: $f was not installed"
  done
}

# build_consumer NAME: the find_package consumer against $tmp/NAME/prefix, in $tmp/NAME/consumer.
build_consumer() {
  name="$1"
  dir="$tmp/$name"
  # Natively the way a consumer would point at the prefix; a cross toolchain re-roots
  # CMAKE_PREFIX_PATH under its sysroot, so there the package's folder itself.
  if [ "$toolchain" = native ]; then
    where="-DCMAKE_PREFIX_PATH=$dir/prefix"
  else
    where="-Dmfp_DIR=$dir/prefix/lib/cmake/mfp"
  fi
  configure "$name consumer" "$root/tests/cmake/consumer" "$dir/consumer" "$where" \
    -DMFP_SOURCE_ROOT="$root" -DCMAKE_EXE_LINKER_FLAGS="$exe_flags"
  run "$name consumer: build" cmake --build "$dir/consumer" -j 2
  [ -f "$dir/consumer/$replay_name" ] || fail "$name consumer: no $replay_name"
}

# replay NAME COMMAND...: every golden trace replayed, every corruption caught.
replay() {
  name="$1"
  shift
  # shellcheck disable=SC2086 # traces is a word list (names without spaces)
  if ! { "$@" $traces > "$tmp/replay.log" 2>&1 && "$@" --corrupt $traces >> "$tmp/replay.log" 2>&1; }; then
    cat "$tmp/replay.log"
    fail "$name: the replayer disagrees with the golden traces"
  fi
  matched=$(grep 'traces match' "$tmp/replay.log")
  case "$matched" in
    "$trace_count of $trace_count traces match"*) ;;
    *) cat "$tmp/replay.log"; fail "$name: '$matched', expected all $trace_count traces" ;;
  esac
}

start=$(date +%s)
case "$toolchain" in
native)
  build_mfp static OFF
  [ -f "$tmp/static/prefix/lib/libmfp.a" ] || fail "static: lib/libmfp.a was not installed"
  build_consumer static
  replay static "$tmp/static/consumer/replay"

  build_mfp shared ON
  lib="$tmp/shared/prefix/lib"
  for f in "libmfp.so.$version" "libmfp.so.${version%%.*}" libmfp.so; do
    [ -e "$lib/$f" ] || fail "shared: lib/$f was not installed"
  done
  exports=$(tests/check-exports.sh "$lib/libmfp.so.$version") || { echo "$exports"; fail "shared: exports"; }
  build_consumer shared
  readelf -d "$tmp/shared/consumer/replay" | grep -q "NEEDED.*\\[libmfp\\.so\\.${version%%.*}\\]" ||
    fail "shared: the consumer does not link libmfp.so.${version%%.*}"
  replay shared env LD_LIBRARY_PATH="$lib" "$tmp/shared/consumer/replay"

  configure_mfp "add_subdirectory" "$root/tests/cmake/subdirectory" "$tmp/subdirectory" -DMFP_SOURCE_ROOT="$root"
  run "add_subdirectory: build" cmake --build "$tmp/subdirectory" -j 2
  replay add_subdirectory "$tmp/subdirectory/replay"

  fixmath="system libfixmath"
  [ -z "$fixmath_src" ] || fixmath="fix16.c compiled in"
  echo "check-cmake: static and shared mfp $version installed and found by find_package from C, and built" \
       "through add_subdirectory ($fixmath): each replayer $matched, every corruption caught;" \
       "${exports#check-exports: } ($(($(date +%s) - start)) s)"
  ;;

windows)
  objdump=x86_64-w64-mingw32-objdump
  # system_dlls FILE [ALSO]: FILE imports only Windows' own DLLs (and ALSO).
  system_dlls() {
    imports=$($objdump -p "$1" | sed -n 's/^[[:space:]]*DLL Name: //p' | tr '\n' ' ' | sed 's/ $//')
    bad=$(echo "$imports" | tr ' ' '\n' | grep -viE "^\$|^(kernel32|msvcrt|ucrtbase|api-ms-win-.*)\.dll\$${2:+|^$2\$}" || true)
    [ -z "$bad" ] || fail "$(basename "$1") imports non-system DLLs: $(echo "$bad" | tr '\n' ' ')"
  }

  build_mfp static OFF
  [ -f "$tmp/static/prefix/lib/libmfp.a" ] || fail "static: lib/libmfp.a was not installed"
  build_consumer static
  system_dlls "$tmp/static/consumer/replay.exe"

  build_mfp shared ON
  dll="$tmp/shared/prefix/bin/mfp.dll"
  [ -f "$dll" ] || fail "shared: bin/mfp.dll was not installed"
  [ -f "$tmp/shared/prefix/lib/libmfp.dll.a" ] || fail "shared: lib/libmfp.dll.a was not installed"
  # The DLL's export table against every function mfp.h marks MFP_API, and its imports.
  dll_check=$(tests/check-dll.sh "$dll" "$objdump") || { echo "$dll_check"; fail "shared: mfp.dll"; }
  build_consumer shared
  system_dlls "$tmp/shared/consumer/replay.exe" mfp.dll
  summary="static and shared mfp $version installed, find_package consumers built; ${dll_check#check-dll: }"

  # shellcheck disable=SC2086 # runner is a command and its arguments
  replay static $runner "$tmp/static/consumer/replay.exe"
  cp "$dll" "$tmp/shared/consumer/"
  replay shared $runner "$tmp/shared/consumer/replay.exe"
  summary="$summary; under wine each replayer $matched, every corruption caught"
  echo "check-cmake: windows: $summary ($(($(date +%s) - start)) s)"
  ;;

wasm)
  build_mfp static OFF
  [ -f "$tmp/static/prefix/lib/libmfp.a" ] || fail "static: lib/libmfp.a was not installed"
  build_consumer static
  summary="static mfp $version installed, find_package consumer built"
  replay static $runner "$tmp/static/consumer/replay.js"
  summary="$summary; under node the replayer $matched, every corruption caught"
  echo "check-cmake: wasm: $summary ($(($(date +%s) - start)) s)"
  ;;
esac

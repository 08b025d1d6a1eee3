#!/bin/sh
# Installs into a staging directory and builds README's C example against
# the installed header, pkg-config file and libraries (shared and static),
# then runs both; then README's C++ example against the installed C++
# binding headers. The installed mfp.pc carries mfp.h's version
# (tests/check-version.sh). Usage: check-install.sh MAKE BUILD_DIR
set -e
make_cmd="$1"
build="$2"
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
prefix=/opt/mfp-check

$make_cmd --no-print-directory -s install BUILD_DIR="$build" PREFIX="$prefix" DESTDIR="$stage" >/dev/null
root="$stage$prefix"
[ -e "$root/lib/pkgconfig/mfp.pc" ] || { echo "check-install: lib/pkgconfig/mfp.pc was not installed"; exit 1; }
tests/check-version.sh "$root/lib/pkgconfig/mfp.pc"
version=$(sed -n 's/^Version: //p' "$root/lib/pkgconfig/mfp.pc")
for f in include/mfp.h include/mfp.hpp include/mfp/context.hpp include/mfp/glm.hpp lib/libmfp.a \
  "lib/libmfp.so.$version" "lib/libmfp.so.${version%%.*}" lib/libmfp.so; do
  [ -e "$root/$f" ] || { echo "check-install: $f was not installed"; exit 1; }
done

# The first ```c block of README.md is the minimal usage example.
sed -n '/^```c$/,/^```$/p' README.md | sed '1d;$d' > "$stage/example.c"
[ -s "$stage/example.c" ] || { echo "check-install: README.md has no C example"; exit 1; }

export PKG_CONFIG_SYSROOT_DIR="$stage" PKG_CONFIG_PATH="$root/lib/pkgconfig" PKG_CONFIG_LIBDIR="$root/lib/pkgconfig"
cc="${CC:-cc}"
$cc -std=c99 -Wall -Wextra -Werror $(pkg-config --cflags mfp) "$stage/example.c" -o "$stage/example-shared" \
  $(pkg-config --libs mfp)
# Static: the archive plus its private dependencies.
$cc -std=c99 -Wall -Wextra -Werror $(pkg-config --cflags mfp) "$stage/example.c" -o "$stage/example-static" \
  "$root/lib/libmfp.a" $(pkg-config --libs-only-l --static mfp | sed 's/-lmfp//')

LD_LIBRARY_PATH="$root/lib" $RUN "$stage/example-shared" > "$stage/out-shared"
$RUN "$stage/example-static" > "$stage/out-static"
cmp -s "$stage/out-shared" "$stage/out-static" || { echo "check-install: shared and static examples differ"; exit 1; }
grep -q "placed" "$stage/out-shared" || { echo "check-install: the example printed no placement"; exit 1; }

# The first ```cpp block: the C++ binding, from the installed headers.
sed -n '/^```cpp$/,/^```$/p' README.md | sed '1d;$d' > "$stage/example.cpp"
[ -s "$stage/example.cpp" ] || { echo "check-install: README.md has no C++ example"; exit 1; }
cxx="${CXX:-c++}"
$cxx -std=c++17 -Wall -Wextra -Werror $(pkg-config --cflags mfp) "$stage/example.cpp" -o "$stage/example-cpp" \
  $(pkg-config --libs mfp)
LD_LIBRARY_PATH="$root/lib" $RUN "$stage/example-cpp" > "$stage/out-cpp"
cmp -s "$stage/out-shared" "$stage/out-cpp" || { echo "check-install: the C++ example printed something else: $(cat "$stage/out-cpp")"; exit 1; }
echo "check-install: installed, README's C example built (shared + static via pkg-config) and ran: $(cat "$stage/out-shared"); its C++ example too"

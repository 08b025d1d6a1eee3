#!/bin/sh
# The Unity package tarball that make unity-package writes: it holds package/package.json and
# the three native plugins, each with a .meta enabling it for exactly its own platform (and the
# Editor on its OS for the desktop ones), the plugins are the libraries just built (the Linux
# one exporting the two-phase and the 2.0 moving-ground functions), and assembling it again gives
# the same bytes.
# Usage: check-unity-tarball.sh TARBALL LINUX_SO WINDOWS_DLL WEBGL_A
set -e
tarball="$1" linux="$2" windows="$3" webgl="$4"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
tar -C "$tmp" -xzf "$tarball"
plugins="$tmp/package/Runtime/Plugins"
failed=0
[ -f "$tmp/package/package.json" ] || { echo "check-unity-tarball: no package/package.json"; failed=1; }
check_plugin() {  # file in the package, the built library, the platform it must enable, editor: 1/0
  if ! cmp -s "$plugins/$1" "$2"; then echo "check-unity-tarball: $1 is not $2"; failed=1; return; fi
  meta="$plugins/$1.meta"
  enabled=$(grep -c 'enabled: 1' "$meta" || true)
  want=$((1 + $4))
  grep -A2 -- "- first:" "$meta" | grep -q -x "      $3" || { echo "check-unity-tarball: $1.meta names no $3"; failed=1; }
  awk -v p="      $3" '$0 == p { getline; getline; if ($0 != "      enabled: 1") exit 1 }' "$meta" ||
    { echo "check-unity-tarball: $1.meta does not enable $3"; failed=1; }
  [ "$enabled" = "$want" ] || { echo "check-unity-tarball: $1.meta enables $enabled platforms, not $want"; failed=1; }
}
check_plugin Linux/x86_64/libmfp.so "$linux" "Standalone: Linux64" 1
check_plugin Windows/x86_64/mfp.dll "$windows" "Standalone: Win64" 1
check_plugin WebGL/libmfp.a "$webgl" "WebGL: WebGL" 0
for symbol in mfp_step_begin mfp_ground_set_velocity; do
  nm -D --defined-only "$plugins/Linux/x86_64/libmfp.so" | grep -q " $symbol" ||
    { echo "check-unity-tarball: the Linux plugin lacks $symbol"; failed=1; }
done
tools/unity-package.sh "$tmp/again" "$linux" "$windows" "$webgl" > /dev/null
cmp -s "$tarball" "$tmp/again/$(basename "$tarball")" || { echo "check-unity-tarball: assembled again, the tarball differs"; failed=1; }
[ "$failed" = 0 ] || exit 1
echo "check-unity-tarball: $(basename "$tarball") holds the three plugins just built, each enabled for its platform only, and assembles to the same bytes again"

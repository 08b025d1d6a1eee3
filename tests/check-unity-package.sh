#!/bin/sh
# The Unity package (bindings/csharp) installs from a git URL or a tarball as it is in the
# repository:
# - every asset has the deterministic .meta file tools/unity-meta.sh writes, and no .meta is stale;
# - every script Unity compiles (outside the ~ folders, which Unity skips) is under an asmdef;
# - its LICENSE.md is the repository's LICENSE, and package.json names that license;
# - every sample package.json lists exists and has its own asmdef.
set -e
package=bindings/csharp
tools/unity-meta.sh --check "$package"
failed=0
for script in $(cd "$package" && find . -mindepth 1 \( -name '.*' -o -name '*~' \) -prune -o -name '*.cs' -print); do
  dir=$(dirname "$script")
  while [ "$dir" != "." ] && ! ls "$package/$dir"/*.asmdef > /dev/null 2>&1; do dir=$(dirname "$dir"); done
  if ! ls "$package/$dir"/*.asmdef > /dev/null 2>&1; then
    echo "check-unity-package: $package/${script#./} is under no asmdef"; failed=1
  fi
done
cmp -s LICENSE "$package/LICENSE.md" || { echo "check-unity-package: $package/LICENSE.md is not the repository's LICENSE"; failed=1; }
grep -q '"license": "MIT"' "$package/package.json" || { echo "check-unity-package: package.json does not name the MIT license"; failed=1; }
for sample in $(sed -n 's/^ *"path": "\(Samples~[^"]*\)",*$/\1/p' "$package/package.json"); do
  ls "$package/$sample"/*.asmdef > /dev/null 2>&1 || { echo "check-unity-package: sample $sample has no asmdef"; failed=1; }
done
[ "$failed" = 0 ] || exit 1
echo "check-unity-package: every script under an asmdef, LICENSE.md the repository's, every sample with its asmdef"

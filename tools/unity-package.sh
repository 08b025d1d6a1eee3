#!/bin/sh
# Assembles the Unity package with its native plugins, and packs it as a tarball the Package
# Manager installs ("Add package from tarball"):
#
#   unity-package.sh OUT_DIR LINUX_SO WINDOWS_DLL WEBGL_A
#
# OUT_DIR/com.mfp.footplacement/ is bindings/csharp (its build files left out) with
# Runtime/Plugins/Linux/x86_64/libmfp.so, Runtime/Plugins/Windows/x86_64/mfp.dll and
# Runtime/Plugins/WebGL/libmfp.a, each with a PluginImporter .meta that enables it for its one
# platform (and, for the desktop libraries, for the Editor on that OS), and
# OUT_DIR/com.mfp.footplacement-VERSION.tgz is that folder as "package/": sorted, owned by 0:0,
# dated 1970, so the same inputs give the same bytes.
set -e
out="${1:?usage: unity-package.sh OUT_DIR LINUX_SO WINDOWS_DLL WEBGL_A}"
linux="${2:?}" windows="${3:?}" webgl="${4:?}"
case "$out" in /*) ;; *) out="$(pwd)/$out" ;; esac
for f in "$linux" "$windows" "$webgl"; do [ -f "$f" ] || { echo "unity-package: $f is not built"; exit 1; }; done
version=$(sed -n 's/^  "version": "\(.*\)",$/\1/p' bindings/csharp/package.json)
stage="$out/com.mfp.footplacement"
rm -rf "$stage"
mkdir -p "$stage"
(cd bindings/csharp && find . -mindepth 1 -maxdepth 1 ! -name '*.mk' -exec cp -R {} "$stage/" \;)

# The plugin at Runtime/Plugins/$1 (a file), enabled for Unity platform $2 ("Standalone: Linux64",
# "Standalone: Win64", "WebGL: WebGL"), with CPU $3 and, when $4 is given, for the Editor on OS $4.
plugin() {
  path="Runtime/Plugins/$1" platform="$2" cpu="$3" editor_os="$4"
  mkdir -p "$stage/$(dirname "$path")"
  cp "$5" "$stage/$path"
  {
    printf 'fileFormatVersion: 2\nguid: %s\n' "$(printf 'mfp:%s' "$path" | md5sum | cut -c1-32)"
    printf 'PluginImporter:\n  externalObjects: {}\n  serializedVersion: 2\n  iconMap: {}\n  executionOrder: {}\n'
    printf '  defineConstraints: []\n  isPreloaded: 0\n  isOverridable: 0\n  isExplicitlyReferenced: 0\n'
    printf '  validateReferences: 1\n  platformData:\n'
    printf '  - first:\n      Any: \n    second:\n      enabled: 0\n      settings: {}\n'
    if [ -n "$editor_os" ]; then
      printf '  - first:\n      Editor: Editor\n    second:\n      enabled: 1\n      settings:\n'
      printf '        CPU: %s\n        DefaultValueInitialized: true\n        OS: %s\n' "$cpu" "$editor_os"
    else
      printf '  - first:\n      Editor: Editor\n    second:\n      enabled: 0\n      settings: {}\n'
    fi
    printf '  - first:\n      %s\n    second:\n      enabled: 1\n' "$platform"
    if [ -n "$cpu" ]; then printf '      settings:\n        CPU: %s\n' "$cpu"; else printf '      settings: {}\n'; fi
    printf '  userData: \n  assetBundleName: \n  assetBundleVariant: \n'
  } > "$stage/$path.meta"
}
plugin Linux/x86_64/libmfp.so "Standalone: Linux64" x86_64 Linux "$linux"
plugin Windows/x86_64/mfp.dll "Standalone: Win64" x86_64 Windows "$windows"
plugin WebGL/libmfp.a "WebGL: WebGL" "" "" "$webgl"
# The plugin folders are assets too: tools/unity-meta.sh writes their .meta files (and keeps the
# plugins' own, which it would write otherwise: so they are set aside and put back).
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for p in Linux/x86_64/libmfp.so Windows/x86_64/mfp.dll WebGL/libmfp.a; do mv "$stage/Runtime/Plugins/$p.meta" "$work/$(echo "$p" | tr / _).meta"; done
tools/unity-meta.sh "$stage" > /dev/null
for p in Linux/x86_64/libmfp.so Windows/x86_64/mfp.dll WebGL/libmfp.a; do mv "$work/$(echo "$p" | tr / _).meta" "$stage/Runtime/Plugins/$p.meta"; done

tarball="$out/com.mfp.footplacement-$version.tgz"
cp -R "$stage" "$work/package"
tar -C "$work" --sort=name --mtime='UTC 1970-01-01' --owner=0 --group=0 --numeric-owner -cf - package | gzip -n > "$tarball"
echo "unity-package: $tarball ($(tar -tzf "$tarball" | grep -c -v '/$') files; plugins for Linux x86-64, Windows x86-64 and WebGL)"

#!/bin/sh
# Writes (or with --check, verifies) the Unity .meta file of every asset of a Unity package
# folder, deterministically: each GUID is the MD5 of "mfp:" and the asset's path inside the
# package, so the same package always gets the same GUIDs, on every machine, and a GUID changes
# only when its asset moves. Unity reads a package from a git URL or a tarball read-only, so the
# .meta files must be in it.
#
#   unity-meta.sh PACKAGE_DIR           write every missing or outdated .meta, remove stale ones
#   unity-meta.sh --check PACKAGE_DIR   fail, naming them, if any is missing, different or stale
#
# Assets are every file and folder below PACKAGE_DIR except what Unity itself skips (names
# starting with "." and folders ending with "~", such as Tests~ and Samples~), the .meta files,
# and the build's own files (*.mk). The importer follows the extension: folders and unknown
# files DefaultImporter, .cs MonoImporter, .asmdef AssemblyDefinitionImporter, .json .md .txt
# TextScriptImporter. Native plugins are not written here: their import settings are per
# platform (make unity-package).
set -e
check=0
if [ "$1" = "--check" ]; then
  check=1
  shift
fi
package="${1:?usage: unity-meta.sh [--check] PACKAGE_DIR}"
[ -f "$package/package.json" ] || { echo "unity-meta: $package has no package.json"; exit 2; }

# The .meta text of the asset at package-relative path $1 (a folder when $2 is "folder"), as
# Unity writes it (its trailing spaces included).
meta_of() {
  printf 'fileFormatVersion: 2\nguid: %s\n' "$(printf 'mfp:%s' "$1" | md5sum | cut -c1-32)"
  importer=DefaultImporter
  if [ "$2" = folder ]; then
    printf 'folderAsset: yes\n'
  else
    case "$1" in
      *.cs) importer=MonoImporter ;;
      *.asmdef) importer=AssemblyDefinitionImporter ;;
      *.json | *.md | *.txt) importer=TextScriptImporter ;;
    esac
  fi
  printf '%s:\n  externalObjects: {}\n' "$importer"
  [ "$importer" = MonoImporter ] &&
    printf '  serializedVersion: 2\n  defaultReferences: []\n  executionOrder: 0\n  icon: {instanceID: 0}\n'
  printf '  userData: \n  assetBundleName: \n  assetBundleVariant: \n'
}

problems=$(mktemp)
trap 'rm -f "$problems"' EXIT
cd "$package"
# Every asset, as "kind path", in a fixed order.
assets=$(find . -mindepth 1 \( -name '.*' -o -name '*~' \) -prune -o \( -name '*.meta' -o -name '*.mk' \) -prune -o \
  \( -type d -printf 'folder %P\n' \) -o \( -type f -printf 'file %P\n' \) | LC_ALL=C sort -k2)
printf '%s\n' "$assets" | while read -r kind path; do
  [ -n "$path" ] || continue
  want=$(meta_of "$path" "$kind")
  if [ "$check" = 1 ]; then
    if [ ! -f "$path.meta" ]; then echo "  missing: $path.meta" >> "$problems"
    elif [ "$(cat "$path.meta")" != "$want" ]; then echo "  differs: $path.meta" >> "$problems"; fi
  elif [ ! -f "$path.meta" ] || [ "$(cat "$path.meta")" != "$want" ]; then
    printf '%s\n' "$want" > "$path.meta"
  fi
done
# A .meta whose asset is gone (or is no asset) is stale.
find . -mindepth 1 \( -name '.*' -o -name '*~' \) -prune -o -name '*.meta' -type f -printf '%P\n' | LC_ALL=C sort | while read -r meta; do
  asset=${meta%.meta}
  if ! printf '%s\n' "$assets" | grep -q -x -F -e "file $asset" -e "folder $asset"; then
    if [ "$check" = 1 ]; then echo "  stale: $meta" >> "$problems"; else rm -f "$meta"; fi
  fi
done
if [ -s "$problems" ]; then
  echo "unity-meta: $package's .meta files are not the ones tools/unity-meta.sh writes (run it on the folder):"
  cat "$problems"
  exit 1
fi
count=$(printf '%s\n' "$assets" | grep -c . || true)
if [ "$check" = 1 ]; then
  echo "unity-meta: every one of $package's $count assets has its deterministic .meta, and no .meta is stale"
fi

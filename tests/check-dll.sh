#!/bin/sh
# mfp.dll exports exactly the functions that mfp.h declares with MFP_API, and
# imports only DLLs that every Windows has (libgcc, libstdc++ and winpthread
# are linked in). Usage: check-dll.sh DLL [OBJDUMP]
set -e
dll="$1"
objdump="${2:-x86_64-w64-mingw32-objdump}"
dump=$($objdump -p "$dll")
exports=$(echo "$dump" | sed -n '/\[Ordinal\/Name Pointer\] Table/,/^$/p' | sed '1d' | awk 'NF {print $NF}' | sort)
declared=$(sed -n 's/^MFP_API .*[ *]\(mfp_[a-z0-9_]*\)(.*/\1/p' capi/include/mfp.h | sort)
[ -n "$declared" ] || { echo "check-dll: found no MFP_API function in capi/include/mfp.h"; exit 1; }
if [ "$exports" != "$declared" ]; then
  echo "check-dll: $dll's exports differ from mfp.h's MFP_API functions (< exported, > declared):"
  printf '%s\n' "$exports" > /tmp/check-dll-exports.$$
  printf '%s\n' "$declared" | diff /tmp/check-dll-exports.$$ - || true
  rm -f /tmp/check-dll-exports.$$
  exit 1
fi
imports=$(echo "$dump" | sed -n 's/^[[:space:]]*DLL Name: //p' | sort -u)
for name in $imports; do
  case $(echo "$name" | tr 'A-Z' 'a-z') in
    kernel32.dll|msvcrt.dll|ucrtbase.dll|api-ms-win-*) ;;
    *) echo "check-dll: $dll needs $name, which Windows does not ship"; exit 1 ;;
  esac
done
echo "check-dll: $dll exports exactly mfp.h's $(echo "$declared" | wc -l) functions, imports only $(echo $imports | sed 's/ /, /g')"

#!/bin/sh
# mfp.dll exports exactly the functions that mfp.h declares with MFP_API, and
# imports only DLLs that every Windows has (libgcc, libstdc++ and winpthread
# are linked in). Usage: check-dll.sh DLL [OBJDUMP]
set -e
. tests/list-checks.sh
dll="$1"
objdump="${2:-x86_64-w64-mingw32-objdump}"
dump=$($objdump -p "$dll")
exports=$(echo "$dump" | sed -n '/\[Ordinal\/Name Pointer\] Table/,/^$/p' | sed '1d' | awk 'NF {print $NF}' | LC_ALL=C sort)
declared=$(mfp_api_functions)
[ -n "$declared" ] || { echo "check-dll: found no MFP_API function in capi/include/mfp.h"; exit 1; }
if lists_differ "check-dll: $dll's exports differ from mfp.h's MFP_API functions (< exported, > declared):" \
  "$exports" "$declared"; then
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

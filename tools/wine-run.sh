#!/bin/sh
# Runs a Windows program under wine, headless: wine-run.sh PREFIX PROGRAM ARGS...
# PREFIX is a private WINEPREFIX (made on first use, under a lock, in about
# 6 s), so nothing touches the user's own. Windows programs write text-mode
# output (CR LF): the CRs are dropped from stdout and stderr, which stay
# separate, and the program's exit status is wine-run's.
# wine-run.sh --stop PREFIX stops that prefix's wineserver (it lingers a few
# seconds after the last program), at the end of a test run.
if [ "$1" = --stop ]; then
  WINEPREFIX="$2" "$(command -v wineserver || echo /usr/lib/wine/wineserver)" -k 2> /dev/null || true
  exit 0
fi
prefix="$1"
shift
wine=$(command -v wine64 || command -v wine || echo /usr/lib/wine/wine64)
[ -x "$wine" ] || { echo "wine-run: no wine (make deps-windows installs wine64)" >&2; exit 2; }
export WINEPREFIX="$prefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
unset DISPLAY
mkdir -p "$(dirname "$prefix")"
if [ ! -f "$prefix/system.reg" ]; then
  # The first start builds the prefix; later ones wait for it.
  flock "$prefix.lock" sh -c '[ -f "$WINEPREFIX/system.reg" ] || "$1" cmd /c exit > /dev/null 2>&1' sh "$wine"
fi
status=$(mktemp)
trap 'rm -f "$status"' EXIT
{ { "$wine" "$@"; echo $? > "$status"; } 2>&1 1>&3 | tr -d '\r' 1>&2; } 3>&1 | tr -d '\r'
exit "$(cat "$status")"

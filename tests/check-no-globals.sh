#!/bin/sh
# No global mutable state (docs/DESIGN.md, "No global state": separate contexts may run on separate
# threads at once), checked on the BUILT library:
#
#  1. libmfp.a, our own objects: no writable data at all. No symbol of nm
#     type b B d D g G s S C (or u v V in a writable section), no non-empty
#     writable section (.data, .bss, .tdata, .tbss, ... any SHF_WRITE section
#     per readelf -S). Allowed: .data.rel.ro* (constant tables of pointers,
#     read-only once relocated; the compiler puts only const objects there).
#  2. libmfp.a must not call a libfixmath function that lives in a
#     libfixmath object with writable data (its trig and exp caches): linking
#     it would pull those caches in. The list comes from the libfixmath
#     archive itself (found through $CC -print-file-name).
#  3. libmfp.so (libfixmath linked in): every writable data symbol must be on
#     the toolchain allowlist below, anything with "cache" in its name or
#     coming from libfixmath's cached objects fails; .data + .bss together
#     stay within a small budget (what crtbegin/crtend bring) and there is no
#     thread-local data (.tdata/.tbss).
#
# Usage: check-no-globals.sh libmfp.a libmfp.so.2.0.0
# Environment: NM (default ${CROSS}nm), CROSS (for ${CROSS}readelf),
# CC (default ${CROSS}gcc, to find liblibfixmath.a), FIXMATH_A (its path).
set -eu

static="$1"
shared="$2"
cross="${CROSS:-}"
nm="${NM:-${cross}nm}"
readelf="${cross}readelf"
cc="${CC:-${cross}gcc}"

# Writable bytes that the shared library may hold in .data + .bss: the
# allowlisted toolchain objects below, alignment padding and the constant
# pool entry noted for libmfp.a (x86-64: 8 + 8, aarch64 and s390x: 32 + 8,
# i686: 4 + 4). libfixmath's caches are 32 KiB
# (exp) and 80 KiB (sin, atan).
budget=256

# Toolchain symbols allowed in the shared library's writable sections, by
# exact name. None is state of mfp or libfixmath.
allow='
completed.0
__dso_handle
__TMC_END__
_DYNAMIC
_GLOBAL_OFFSET_TABLE_
__frame_dummy_init_array_entry
__do_global_dtors_aux_fini_array_entry
__bss_start
_edata
_end
'
# completed.0: crtstuff.c (crtbeginS.o), set once by __do_global_dtors_aux
#   so the destructors run only once at unload.
# __dso_handle: crtbeginS.o, identifies this DSO to __cxa_atexit.
# __TMC_END__: crtendS.o, end marker of the (empty) transactional-memory
#   clone table.
# _DYNAMIC, _GLOBAL_OFFSET_TABLE_: made by the linker (.dynamic, .got.plt).
# __frame_dummy_init_array_entry, __do_global_dtors_aux_fini_array_entry:
#   crtbeginS.o's .init_array / .fini_array entries (pointers, relro).
# __bss_start, _edata, _end: linker-defined section boundaries (no storage).

fail=0
say() { echo "check-no-globals: $*"; }
bad() { say "FAIL: $*"; fail=1; }

[ -f "$static" ] || { say "no such file: $static"; exit 1; }
[ -f "$shared" ] || { say "no such file: $shared"; exit 1; }

# nm -f sysv rows as "object|name|class|section" (object: the archive member,
# or the file itself).
sysv_rows() {
  LC_ALL=C "$nm" -f sysv --defined-only "$1" 2>/dev/null | awk -v file="$1" '
    /^Symbols from / { obj = $3; sub(/:$/, "", obj); if (match(obj, /\[.*\]/)) obj = substr(obj, RSTART + 1, RLENGTH - 2); next }
    index($0, "|") {
      n = split($0, f, "|")
      name = f[1]; cls = f[3]; sec = f[7]
      gsub(/ /, "", name); gsub(/ /, "", cls); gsub(/ /, "", sec)
      print (obj == "" ? file : obj) "|" name "|" cls "|" sec
    }'
}

# Keeps the rows whose symbol is writable data (see the header).
writable_rows() {
  awk -F'|' '
    function datasec(s) { return s ~ /^(\.data|\.bss|\.tdata|\.tbss|\.sdata|\.sbss|\.ldata|\.lbss|\.gnu\.linkonce\.[bdst])/ || s == "*COM*" || s == "COMMON" }
    $4 ~ /^\.data\.rel\.ro/ { next }
    $3 ~ /^[bBdDgGsSC]$/ || ($3 ~ /^[uvV]$/ && datasec($4)) { print }'
}

# readelf -SW rows as "object|section|size(hex)|flags".
section_rows() {
  LC_ALL=C "$readelf" -SW "$1" 2>/dev/null | awk -v file="$1" '
    /^File: / { obj = $2; if (match(obj, /\(.*\)/)) obj = substr(obj, RSTART + 1, RLENGTH - 2); next }
    /^ *\[ *[0-9]+\]/ {
      line = $0; sub(/^ *\[ *[0-9]+\] */, "", line)
      n = split(line, f, " ")
      flags = (n >= 10) ? f[7] : ""
      print (obj == "" ? file : obj) "|" f[1] "|" f[5] "|" flags
    }'
}

# ---------------------------------------------------- libfixmath's caches
fixmath_a="${FIXMATH_A:-$($cc -print-file-name=liblibfixmath.a 2>/dev/null || true)}"
if [ -n "$fixmath_a" ] && [ -f "$fixmath_a" ]; then
  fixmath_state=$(sysv_rows "$fixmath_a" | writable_rows)
  stateful_objs=$(echo "$fixmath_state" | awk -F'|' 'NF { print $1 }' | sort -u)
  stateful_fns=$(sysv_rows "$fixmath_a" | awk -F'|' -v objs="$(echo $stateful_objs)" '
    BEGIN { n = split(objs, o, " "); for (i = 1; i <= n; ++i) s[o[i]] = 1 }
    ($1 in s) && $3 == "T" { print $2 }' | sort -u)
  fixmath_vars=$(echo "$fixmath_state" | awk -F'|' 'NF { print $2 }' | sort -u)
  say "libfixmath ($fixmath_a): writable data in $(echo $stateful_objs) ($(echo $fixmath_vars))"
else
  # Debian's libfixmath 0~20220222: fix16_trig.c and fix16_exp.c keep caches.
  stateful_fns='fix16_sin fix16_cos fix16_tan fix16_asin fix16_acos fix16_atan fix16_atan2 fix16_sin_parabola
fix16_exp fix16_log fix16_log2 fix16_slog2'
  fixmath_vars=''
  say "liblibfixmath.a not found (CC=$cc), using the known list of cached functions"
fi

# ------------------------------------------------ 1. libmfp.a: no data
found=$(sysv_rows "$static" | writable_rows)
if [ -n "$found" ]; then
  bad "writable data symbols in $static (object|symbol|nm type|section):"
  echo "$found" | sed 's/^/  /'
fi
relro=$(sysv_rows "$static" | awk -F'|' '$4 ~ /^\.data\.rel\.ro/ { print $1 ":" $2 }')
[ -z "$relro" ] || say "allowed in $static, constant after relocation (.data.rel.ro): $(echo $relro)"

# Every non-empty writable section, with whether any symbol is defined in
# it. Variables written in the source always have a symbol (local ones too:
# _ZL7counter, counter.0), so a section with symbols fails. A section with
# none holds only compiler-made constants: GCC on aarch64 and s390x puts a
# constant-pool entry that needs relocations (e.g. an aggregate of function
# pointers returned by value, .LC0) in .data. It is reported, not failed.
sections=$(section_rows "$static" | awk -F'|' '$4 ~ /W/ && $2 !~ /^\.data\.rel\.ro/ && $3 !~ /^0+$/ { print $1 "|" $2 "|" $3 }')
if [ -n "$sections" ]; then
  homes=$(sysv_rows "$static" | awk -F'|' '{ print $1 "|" $4 }' | sort -u)
  while IFS='|' read -r obj sec hex; do
    [ -n "$obj" ] || continue
    if echo "$homes" | grep -qxF -- "$obj|$sec"; then
      bad "$static: $obj has a non-empty writable section $sec (0x$hex bytes) holding symbols"
    else
      say "note: $static: $obj $sec holds 0x$hex bytes with no symbol (a compiler-made constant, not state)"
    fi
  done <<EOF
$sections
EOF
fi
objects=$(section_rows "$static" | awk -F'|' '{ print $1 }' | sort -u | wc -l)

# ----------------------------- 2. libmfp.a: no cached libfixmath function
undefined=$(LC_ALL=C "$nm" -A --undefined-only "$static" | awk '{ o = $1; sub(/:$/, "", o); sub(/.*:/, "", o); print $NF "|" o }')
calls=$(echo "$undefined" | awk -F'|' -v fns="$(echo $stateful_fns)" '
  BEGIN { n = split(fns, f, " "); for (i = 1; i <= n; ++i) s[f[i]] = 1 }
  ($1 in s) { print $1 " (called from " $2 ")" }' | sort -u)
if [ -n "$calls" ]; then
  bad "$static calls libfixmath functions that keep global caches (docs/DESIGN.md, 'What libfixmath provides'):"
  echo "$calls" | sed 's/^/  /'
fi
fixmath_used=$(echo "$undefined" | awk -F'|' '$1 ~ /^fix16_|^fract32_|^uint32_log2$/ { print $1 }' | sort -u)

# --------------------------------------------- 3. libmfp.so: allowlist only
shared_rows=$(sysv_rows "$shared")
if [ -z "$shared_rows" ]; then
  say "warning: $shared has no symbol table (stripped?); only its sections are checked"
fi
shared_found=$(echo "$shared_rows" | writable_rows)
allowed=''
while IFS='|' read -r _obj name cls sec; do
  [ -n "$name" ] || continue
  case "$name" in
    *cache* | *Cache* | *CACHE*)
      bad "$shared holds '$name' ($cls, $sec): a cached libfixmath function got linked"
      continue ;;
  esac
  if [ -n "$fixmath_vars" ] && echo "$fixmath_vars" | grep -qx -- "$name"; then
    bad "$shared holds libfixmath's '$name' ($cls, $sec): a cached libfixmath function got linked"
  elif echo "$allow" | grep -qx -- "$name"; then
    allowed="$allowed $name($cls,$sec)"
  else
    case "$name" in
      _ZN3mfp* | _ZZN3mfp* | _ZGVZN3mfp* | _ZL* | _ZZ* | mfp_* | fix16* | _fix16* | fract32* ) owner="mfp or libfixmath" ;;
      *) owner="not on the toolchain allowlist" ;;
    esac
    bad "$shared holds writable '$name' (nm type $cls, $sec): $owner"
  fi
done <<EOF
$shared_found
EOF

tls=$(section_rows "$shared" | awk -F'|' '$2 ~ /^\.t(data|bss)/ && $3 !~ /^0+$/ { print $2 " " $3 }')
[ -z "$tls" ] || bad "$shared has thread-local data: $tls"
bytes=$(section_rows "$shared" | awk -F'|' '
  $4 ~ /W/ && $2 ~ /^\.(data|bss|sdata|sbss|ldata|lbss)/ && $2 !~ /^\.data\.rel\.ro/ {
    v = 0; h = tolower($3)
    for (i = 1; i <= length(h); ++i) v = v * 16 + index("0123456789abcdef", substr(h, i, 1)) - 1
    sum += v; desc = desc " " $2 "=" v
  }
  END { printf "%d%s\n", sum, desc }')
total=${bytes%% *}
detail=${bytes#* }
[ "$total" = "$bytes" ] && detail=""
if [ "$total" -gt "$budget" ]; then
  bad "$shared has $total bytes of .data/.bss ($detail), more than the toolchain's $budget"
fi

if [ "$fail" -ne 0 ]; then
  say "FAILED: mfp must keep no global mutable state (docs/DESIGN.md, 'No global state'); see above"
  exit 1
fi
say "$static: $objects objects, no writable variables; libfixmath used: $(echo $fixmath_used), none of its cached functions"
say "$shared: writable data only toolchain's:$allowed; .data+.bss $total bytes ($detail), budget $budget"

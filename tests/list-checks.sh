# Sourced by the checks that hold a list to what mfp.h or the tree says (check-exports.sh,
# check-dll.sh, check-source-list.sh).

# The names of mfp.h's MFP_API functions, sorted.
mfp_api_functions() {
  sed -n 's/^MFP_API [^(]*[ *]\(mfp_[a-z0-9_]*\)(.*/\1/p' capi/include/mfp.h | LC_ALL=C sort
}

# lists_differ MESSAGE LEFT RIGHT: when the two newline-separated lists differ, prints MESSAGE and
# their diff (< LEFT, > RIGHT) and succeeds; when they are equal, fails.
lists_differ() {
  [ "$2" = "$3" ] && return 1
  echo "$1"
  lists_differ_tmp=$(mktemp)
  printf '%s\n' "$2" > "$lists_differ_tmp"
  printf '%s\n' "$3" | diff "$lists_differ_tmp" - || true
  rm -f "$lists_differ_tmp"
  return 0
}

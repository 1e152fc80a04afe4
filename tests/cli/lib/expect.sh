# Sourced by the command-line tests (tests/cli/*.sh; this folder is not run
# as a test itself). Needs $exe, the traction executable.
#   fail MESSAGE: print it and exit 1.
#   expect RC NEEDLE ARGS...: run traction ARGS (60 s at most); its exit code
#   must be RC and its output (stdout and stderr) must contain NEEDLE.
#   $expected counts the command lines checked.
expected=0
fail() { echo "FAIL: $*" >&2; exit 1; }
expect() {
  local rc=$1 needle=$2
  shift 2
  local out got
  out="$(timeout 60 "$exe" "$@" 2>&1)"
  got=$?
  [ "$got" = "$rc" ] || fail "traction $* exited $got, expected $rc:"$'\n'"$out"
  grep -qF -- "$needle" <<<"$out" || fail "expected '$needle' from traction $*:"$'\n'"$out"
  expected=$((expected + 1))
}

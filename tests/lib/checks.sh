# Sourced by the script tests (`. "$(dirname "$0")/../lib/checks.sh"`): a scratch folder $tmp removed at exit,
# pass/fail counters, check NAME COMMAND... (the command's output is shown only when it fails) and finish LABEL,
# the summary line and the script's exit status.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
check() {
  local name=$1
  shift
  if "$@" >"$tmp/log" 2>&1; then pass; else fail "$name"; cat "$tmp/log"; fi
}
finish() {
  echo "$1: $passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}

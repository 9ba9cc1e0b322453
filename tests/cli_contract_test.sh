#!/usr/bin/env bash
# The fcomb command line keeps its contract: 0 ok, 1 check failed, 2 bad usage or input, with a one-line
# message; JSON outputs parse; outputs appear whole or not at all.
set -u
fcomb=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0

expect() {  # expect CODE DESCRIPTION -- ARGS...
  local want=$1 what=$2
  shift 3
  "$fcomb" "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, want $want"; cat "$tmp/err"; failures=$((failures + 1)); return
  fi
  if [ "$want" -eq 2 ] && [ "$(wc -l <"$tmp/err")" -ne 1 ]; then
    echo "FAIL: $what: want a one-line error, got:"; cat "$tmp/err"; failures=$((failures + 1)); return
  fi
  passes=$((passes + 1))
}

expect 0 "coeffs n=80" -- coeffs --n 80
expect 0 "coeffs paper fit" -- coeffs --n 36 --source paper_fit --json "$tmp/c.json"
python3 -m json.tool "$tmp/c.json" >/dev/null || { echo "FAIL: coeffs JSON does not parse"; failures=$((failures + 1)); }
grep -q '"u_connect"' "$tmp/c.json" || { echo "FAIL: coeffs JSON lacks u_connect"; failures=$((failures + 1)); }
expect 2 "no subcommand" --
expect 2 "unknown option" -- coeffs --n 80 --bogus
expect 2 "missing value" -- coeffs --n
expect 2 "non-numeric n" -- coeffs --n abc
expect 2 "n = 0" -- coeffs --n 0
expect 2 "n < 0" -- coeffs --n -5
expect 2 "n NaN" -- coeffs --n nan
expect 2 "n inf" -- coeffs --n inf
expect 2 "n too large" -- coeffs --n 10001
expect 2 "fit outside range" -- coeffs --n 300 --source paper_fit
expect 2 "F_KUB has no fit" -- coeffs --n 80 --model f_kub --source paper_fit
expect 2 "bad source" -- coeffs --n 80 --source guess
expect 2 "bad model" -- coeffs --n 80 --model f_cube
expect 2 "model without coefficients" -- coeffs --n 80 --model schlick
expect 2 "unwritable json" -- coeffs --n 80 --json /proc/fcomb/c.json
expect 2 "analyze bad n-max" -- analyze --n-max 5 --out "$tmp/a"
[ ! -e "$tmp/a" ] || { echo "FAIL: a rejected analyze wrote output"; failures=$((failures + 1)); }
expect 0 "help" -- --help

# No temporary files left behind by successful writes.
if ls "$tmp"/*.tmp* >/dev/null 2>&1; then echo "FAIL: temporary files left"; failures=$((failures + 1)); fi

echo "cli_contract: $passes passed, $failures failed"
[ "$failures" -eq 0 ]

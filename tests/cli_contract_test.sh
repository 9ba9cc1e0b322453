#!/usr/bin/env bash
# The fcomb command line keeps its contract: 0 ok, 1 check failed, 2 bad usage or input, with a one-line
# message; JSON outputs parse; outputs appear whole or not at all.
set -u
fcomb=$1
fcomb_core=${2:-}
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
# The minimax F_COMB's fitted coefficients, in the text and the JSON (not null): the peak quadratic q(0) = 1, the
# falloff cubic, u_junction < u_tail, the measured error in (0.0018, 0.0052] and the jumps it implies.
expect 0 "coeffs minimax" -- coeffs --n 80 --model f_comb_minimax --json "$tmp/m.json"
for word in "a1 =" "b3 =" "u_junction =" "u_tail =" "max |F - c^n| =" "junction jump ="; do
  grep -qF "$word" "$tmp/out" || { echo "FAIL: coeffs minimax text lacks '$word'"; failures=$((failures + 1)); }
done
python3 - "$tmp/m.json" <<'PY' || failures=$((failures + 1))
import json, sys
m = json.load(open(sys.argv[1]))["models"]["f_comb_minimax"]
ok = (m is not None and m["q"]["q0"] == 1.0 and m["q"]["a1"] < 0 and len(m["u_form"]) == 4
      and 0 < m["u_junction"] < m["u_tail"] <= 80 and 0.0018 < m["max_error"] <= 0.0052
      and 0 < m["junction_jump"] <= 2 * m["max_error"] + 1e-9 and m["tail_jump"] >= 0)
if not ok:
    print("FAIL: coeffs minimax JSON:", m)
sys.exit(0 if ok else 1)
PY
python3 - "$tmp/c.json" <<'PY' || failures=$((failures + 1))
import json, sys
models = json.load(open(sys.argv[1]))["models"]
nulls = [k for k, v in models.items() if v is None]
if nulls:
    print("FAIL: coeffs JSON has null for", nulls)
sys.exit(1 if nulls else 0)
PY
expect 0 "coeffs all models" -- coeffs --n 3 --json "$tmp/all.json"
python3 - "$tmp/all.json" <<'PY' || failures=$((failures + 1))
import json, sys
models = json.load(open(sys.argv[1]))["models"]
if models.get("f_comb_minimax") is None or any(v is None for v in models.values()):
    print("FAIL: coeffs --n 3 JSON has a null model:", models)
    sys.exit(1)
PY
expect 2 "minimax has no paper source" -- coeffs --n 80 --model f_comb_minimax --source paper_fit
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
# Empty values are not numbers (CLI11 alone reads "" as 0), in every numeric option.
expect 2 "n empty" -- coeffs --n ""
expect 2 "analyze n-max empty" -- analyze --n-max "" --out "$tmp/a"
expect 2 "exposure empty" -- render "$tmp/none.gltf" --out "$tmp/none.png" --exposure ""
grep -q -- "--exposure" "$tmp/err" || { echo "FAIL: --exposure '' is not the error:"; cat "$tmp/err"; failures=$((failures + 1)); }
expect 2 "bench invocations empty" -- bench --invocations ""
# The version: the package's (CMakeLists.txt project()), the commit and the default device's driver.
for exe in "$fcomb" $fcomb_core; do
  name=$(basename "$exe")
  "$exe" --version >"$tmp/out" 2>"$tmp/err" || { echo "FAIL: $name --version exits $?"; failures=$((failures + 1)); }
  grep -qE "^$name 0\.1\.0 \(commit ([0-9a-f]+|unknown)\)$" "$tmp/out" ||
    { echo "FAIL: $name --version says:"; cat "$tmp/out"; failures=$((failures + 1)); }
  "$exe" version --json >"$tmp/v.json" 2>"$tmp/err" || { echo "FAIL: $name version --json exits $?"; failures=$((failures + 1)); }
  python3 - "$tmp/v.json" "$name" <<'PY2' || failures=$((failures + 1))
import json, sys
v = json.load(open(sys.argv[1]))
ok = (v["version"] == "0.1.0" and v["executable"] == sys.argv[2] and v["commit"]
      and "driver" in v and (v["driver"] is None or v["driver"]["driver_info"] is not None))
if not ok:
    print("FAIL: version --json:", v)
sys.exit(0 if ok else 1)
PY2
done
expect 0 "version" -- version

# No temporary files left behind by successful writes.
if find "$tmp" -name '.fcomb-*' | grep -q .; then echo "FAIL: temporary files left"; failures=$((failures + 1)); fi

echo "cli_contract: $passes passed, $failures failed"
[ "$failures" -eq 0 ]

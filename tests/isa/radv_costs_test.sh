#!/usr/bin/env bash
# The error budget per GPU target (issue 27 item 5): `radv_isa.py costs` turns the committed RADV/ACO counts of one
# family into a --costs file, and `fcomb render --max-error` then picks what that GPU's predicted costs favour. At
# E = 0.002 the Teapot's n = 80 body gets the fast pow on lavapipe (the embedded bench.json: cheaper than pow) and
# exact pow on navi21 (predicted: the fast pow's lobe costs 1.57x pow's there), its n = 256 spout the spherical
# Gaussian on both. A costs file the tool did not make right (ratios missing, renamed or inverted) changes those.
# usage: radv_costs_test.sh FCOMB PYTHON ROOT
set -u
fcomb=$1
python=$2
root=$3
. "$(dirname "$0")/../lib/checks.sh"
check "navi21 costs from the committed counts" "$python" "$root/tools/radv_isa.py" costs "$root/report/data/radv_isa.json" \
  --family navi21 --out "$tmp/navi21.json"
cat >"$tmp/models.py" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print(" ".join(sorted({"n=%g:%s" % (m["n"], m["model"]) for m in d["shading"]["materials"]})))
PY
expect_models() {  # label, expected "n=80:MODEL n=256:MODEL", render arguments...
  local label=$1 want=$2
  shift 2
  if ! "$fcomb" render "$root/assets/teapot.gltf" --width 32 --height 32 --max-error 0.002 --out "$tmp/t.png" \
    --json "$tmp/t.json" "$@" >"$tmp/log" 2>&1; then
    fail "$label: render failed: $(tail -1 "$tmp/log")"
    return
  fi
  got=$("$python" "$tmp/models.py" "$tmp/t.json")
  if [ "$got" = "$want" ]; then pass; else fail "$label: picked '$got', expected '$want'"; fi
}
expect_models "lavapipe (embedded costs)" "n=256:spherical_gaussian n=80:fast_pow"
expect_models "navi21 (predicted costs)" "n=256:spherical_gaussian n=80:blinn_phong" --costs "$tmp/navi21.json"
check "a family the file lacks is refused" test "$("$python" "$root/tools/radv_isa.py" costs \
  "$root/report/data/radv_isa.json" --family navi99 --out "$tmp/x.json" >/dev/null 2>&1; echo $?)" = 2
# Prediction beside a measurement (device-check's step on an AMD GPU), here the committed lavapipe benchmark.
check "prediction beside a benchmark" "$python" "$root/tools/radv_isa.py" costs "$root/report/data/radv_isa.json" \
  --family navi21 --out "$tmp/navi21b.json" --measured "$root/report/data/bench.json"
"$python" "$root/tools/radv_isa.py" costs "$root/report/data/radv_isa.json" --family navi21 --out "$tmp/navi21b.json" \
  --measured "$root/report/data/bench.json" >"$tmp/pred.md" 2>&1
if grep -qE '^\| fast_pow \| 1\.57 \| [0-9.]+ \| [0-9.]+ \|$' "$tmp/pred.md"; then pass; else
  fail "the prediction table lacks fast_pow's row: $(head -5 "$tmp/pred.md")"; fi
finish "radv costs"

#!/usr/bin/env bash
# ctest radv_isa: every model compiled by RADV/ACO on null hardware (tools/radv_isa.py run, docs/gpu-isa.md), its
# counts compared with the committed report/data/radv_isa.json of the same Mesa version and family (more than 10 %
# moved fails; a Mesa version or family the file lacks is said and not compared). Skipped (77, with the reason)
# where there is no RADV driver or no null device. Then the comparison itself is shown to work on this machine's
# fresh counts: an edited copy with one count moved 20 % fails it, one moved 5 % passes.
set -u
python=$1
tool=$2
fcomb=$3
committed=$4
. "$(dirname "$0")/../lib/checks.sh"

"$python" "$tool" run "$fcomb" --json "$tmp/fresh.json" --against "$committed" >"$tmp/run.log" 2>&1
rc=$?
if [ "$rc" -eq 77 ]; then
  tail -1 "$tmp/run.log"
  exit 77
fi
grep -E "not compared|check failed|error" "$tmp/run.log"
if [ "$rc" -eq 0 ]; then pass; else fail "counts as committed (radv_isa.py run ... --against $committed: exit $rc)"; fi

# An edited copy of the fresh counts: navi21's F_COMB kernel with its VALU count scaled by $2.
edit() {
  "$python" - "$tmp/fresh.json" "$1" "$2" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
run = next(r for r in data["runs"] if r["family"] == "navi21")
p = run["pipelines"]["kernel/f_comb"]
p["valu"] = round(p["valu"] * float(sys.argv[3]))
json.dump(data, open(sys.argv[2], "w"))
PY
}
edit "$tmp/moved20.json" 1.2
edit "$tmp/moved5.json" 1.05
"$python" "$tool" compare "$tmp/fresh.json" "$tmp/moved20.json" >"$tmp/cmp.log" 2>&1
rc=$?
if [ "$rc" -eq 1 ] && grep -q "kernel/f_comb valu" "$tmp/cmp.log"; then pass; else
  fail "a 20 % move of kernel/f_comb's VALU count is caught (exit $rc)"; cat "$tmp/cmp.log"; fi
check "a 5 % move passes (within 10 %)" "$python" "$tool" compare "$tmp/fresh.json" "$tmp/moved5.json"
finish "radv_isa"

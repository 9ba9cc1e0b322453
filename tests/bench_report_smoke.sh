#!/usr/bin/env bash
# `fcomb bench --quick` with validation and `fcomb report --quick` run and write well-formed output.
set -u
fcomb=$1
python=$2
. "$(dirname "$0")/lib/checks.sh"
check "bench --quick --validation" "$fcomb" bench --quick --validation --json "$tmp/bench.json"
check "bench JSON has every section" "$python" -c "
import json, sys
j = json.load(open('$tmp/bench.json'))
assert j['validation_messages'] == 0
names = {k['name'] for k in j['throughput'][0]['kernels']}
assert {'empty', 'blinn_phong', 'f_comb', 'f_comb_branch', 'f_kub'} <= names, names
assert all(k['time_ns']['count'] == 3 and k['time_ns']['median'] > 0 for k in j['throughput'][0]['kernels'])
assert {f['scene'] for f in j['fragment']} == {'fullscreen', 'teapot'}
parts = {'clear', 'flat', 'no_specular', 'pow', 'pow_rgba16f', 'pow_msaa4', 'readback_copy', 'host_read'}
for scene in ('fullscreen', 'teapot'):
    rows = {f['part']: f for f in j['fragment_breakdown'] if f['scene'] == scene}
    assert set(rows) == parts, (scene, set(rows))
    assert all(r['ms']['count'] == 2 and r['ratio_to_pow']['count'] == 2 for r in rows.values()), rows  # --quick: 2
assert j['scaling'] and j['render_scaling'] and j['op_counts']['f_comb']['total'] > 0 and j['host_cost']
"
check "bench rejects a bad kernel" bash -c "'$fcomb' bench --quick --kernel nope 2>/dev/null; test \$? -eq 2"
check "report from the bench run" "$fcomb" report --quick --out "$tmp/report" --bench "$tmp/bench.json"
check "report page and plots" test -s "$tmp/report/README.md" -a -s "$tmp/report/report.json" -a -s "$tmp/report/pareto_32-100.png"
check "report says what the fragment passes are made of" grep -q "What the passes are made of (" "$tmp/report/README.md"
check "report lists the physically based models' cost" grep -q "^| Cook-Torrance (Beckmann) | [0-9]" "$tmp/report/README.md"
check "report rejects a missing input" bash -c "'$fcomb' report --out '$tmp/r2' --bench /nonexistent.json 2>/dev/null; test \$? -eq 2"
data="$(cd "$(dirname "$0")/.." && pwd)/report/data"
python3 -c "
import json, sys
j = json.load(open('$data/conform.json')); j['passed'] = False
json.dump(j, open('$tmp/failed_conform.json', 'w'))
json.dump({'passed': True, 'results': 'not a list'}, open('$tmp/bogus_conform.json', 'w'))
"
check "report of a failed conformance is exit 1 (and still writes the page)" bash -c "'$fcomb' report --out '$tmp/r3' --analyze '$data/analyze' --bench '$data/bench.json' --conform '$tmp/failed_conform.json' >/dev/null 2>&1; test \$? -eq 1 && test -s '$tmp/r3/README.md'"
check "report of a wrongly shaped conform.json is exit 2, one line, no traceback" bash -c "'$fcomb' report --out '$tmp/r4' --analyze '$data/analyze' --bench '$data/bench.json' --conform '$tmp/bogus_conform.json' 2>'$tmp/r4.err' >/dev/null; test \$? -eq 2 && ! grep -q Traceback '$tmp/r4/data/report.log' '$tmp/r4.err'"
finish "bench/report smoke"

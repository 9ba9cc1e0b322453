#!/usr/bin/env bash
# `fcomb render --max-error`: builds only the pipelines the budget picks, and rejects bad combinations.
set -u
fcomb=$1
scene=$2
. "$(dirname "$0")/lib/checks.sh"
"$fcomb" render "$scene" --out "$tmp/a.png" --width 96 --height 64 --max-error 0.3 --shininess 80 --json "$tmp/a.json" \
  --validation 2>"$tmp/err" && pass || { fail "render --max-error 0.3"; cat "$tmp/err"; }
python3 -c "
import json
j = json.load(open('$tmp/a.json'))
s = json.dumps(j['shading'])
# 0.3 admits Schlick (0.20) and F_KV (0.28), the cheapest two (which of them is cheaper is the benchmark's call)
assert ('f_kv' in s or 'schlick' in s) and 'blinn_phong' not in s, s
" && pass || fail "0.3 at n = 80 should pick Schlick or F_KV only"
"$fcomb" render "$scene" --out "$tmp/b.png" --width 96 --height 64 --max-error 1e-6 --shininess 80 --json "$tmp/b.json" \
  2>/dev/null && python3 -c "
import json; s = json.dumps(json.load(open('$tmp/b.json'))['shading']); assert 'blinn_phong' in s, s
" && pass || fail "1e-6 should pick exact pow"
for args in "--max-error 0" "--max-error -1" "--max-error nan" "--max-error 0.01 --model f_kv" "--costs $tmp/none.json"; do
  # shellcheck disable=SC2086
  "$fcomb" render "$scene" --out "$tmp/c.png" --width 32 --height 32 $args 2>"$tmp/err"
  rc=$?
  if [ "$rc" -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && [ ! -e "$tmp/c.png" ]; then pass; else fail "'$args': exit $rc"; cat "$tmp/err"; fi
done
finish "render budget"

#!/usr/bin/env bash
# The README's render tables (Fig. 8 and beyond the paper) are made from report/data/render/; a fresh render of
# the same sets must give those numbers within the tolerance tools/readme_tables.py states (compare render).
set -u
fcomb=$1 python=$2
root="$(cd "$(dirname "$0")/.." && pwd)"
. "$(dirname "$0")/lib/checks.sh"
check "render the Fig. 8 and beyond sets" "$root/tools/render_metrics.sh" "$fcomb" "$tmp/out"
for f in fig8/teapot fig8/robot beyond/teapot; do
  check "$f metrics as committed" "$python" "$root/tools/readme_tables.py" compare render \
    "$tmp/out/${f}_metrics.json" "$root/report/data/render/${f}_metrics.json"
done
finish render_metrics

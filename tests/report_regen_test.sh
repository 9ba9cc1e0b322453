#!/usr/bin/env bash
# The committed report (report/README.md and report/report.json) is what `fcomb report` makes from the committed
# data under report/data/ (analyze, bench and conform reused, so nothing is re-measured): every number on the
# report page is generated from committed data, and an edit by hand, or data committed without its report, fails.
set -u
fcomb=$1
root=$2
. "$(dirname "$0")/lib/checks.sh"
data="$root/report/data"
check "report from the committed data" "$fcomb" report --out "$tmp/report" --analyze "$data/analyze" \
  --bench "$data/bench.json" --conform "$data/conform.json"
check "report/README.md is what the committed data gives (regenerate: fcomb report --bench report/data/bench.json --conform report/data/conform.json --analyze ...)" \
  diff -u "$root/report/README.md" "$tmp/report/README.md"
check "report/report.json is what the committed data gives" diff -u "$root/report/report.json" "$tmp/report/report.json"
finish "report regeneration"

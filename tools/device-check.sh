#!/usr/bin/env bash
# The GPU check in one bounded run: on the first Vulkan device that is not a CPU, list the devices, run the
# conformance harness with the validation layers on, run the compute benchmark, and (where the full `fcomb` and the
# set-up's Python are at hand) make the speed-against-error report from those two files. Everything lands in one
# folder named after the device: OUT/<device-slug>/{devices.txt,devices.json,conform.json,bench.json,report/}; on an
# AMD GPU under RADV also prediction.md, the RADV/ACO prediction (tools/radv_isa.py costs) beside the measurement.
#
# It needs only build/fcomb-core (no image, glTF or window library: a bare machine with a Vulkan loader and a
# driver runs it); the report step needs build/fcomb and .venv and is skipped with a note when they are missing
# (make the report later with the printed command).
#
# Usage: tools/device-check.sh [--out DIR] [--build DIR] [--allow-cpu] [--quick] [--no-validation] [--budget S]
#   --out DIR        where the device folder goes (default report/devices)
#   --build DIR      the build folder holding fcomb-core (default build)
#   --allow-cpu      accept a CPU device (lavapipe) when no GPU is present: how the script is tested
#   --quick          smoke-sized runs (conform --cosines 256 --shininess 16, bench --quick)
#   --no-validation  run conform without the validation layers (a machine without them installed)
#   --budget S       the whole run's limit in seconds (default 470, under 8 minutes)
# Exit: 0 every step passed; 1 a check failed (conformance, validation messages, a step over its time);
#       2 bad usage, no usable device, or a missing binary.
set -uo pipefail

out=report/devices
build=build
allow_cpu=0
quick=0
validation=1
budget=470

die() {
  echo "device-check: error: $*" >&2
  exit 2
}
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) [[ $# -ge 2 ]] || die "--out needs a folder"; out=$2; shift 2 ;;
    --build) [[ $# -ge 2 ]] || die "--build needs a folder"; build=$2; shift 2 ;;
    --allow-cpu) allow_cpu=1; shift ;;
    --quick) quick=1; shift ;;
    --no-validation) validation=0; shift ;;
    --budget)
      [[ $# -ge 2 && $2 =~ ^[0-9]+$ && $2 -ge 10 && $2 -le 3600 ]] || die "--budget needs whole seconds in [10, 3600]"
      budget=$2; shift 2 ;;
    -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done

core=$build/fcomb-core
[[ -x $core ]] || die "$core not found: build it first (cmake --build $build --target fcomb-core)"
command -v timeout >/dev/null || die "timeout (coreutils) is needed to bound the run"
deadline=$((SECONDS + budget))

# Runs one step with what is left of the budget; a step past it is a failed check (exit 1), not a hang.
step() {
  local name=$1
  shift
  local left=$((deadline - SECONDS))
  if ((left <= 0)); then
    echo "device-check: $name not run: the ${budget} s budget is spent" >&2
    return 1
  fi
  echo "device-check: $name ..." >&2
  timeout --kill-after=10 "$left" "$@"
  local rc=$?
  if ((rc == 124 || rc == 137)); then
    echo "device-check: $name stopped: over the ${budget} s budget" >&2
    return 1
  fi
  return $rc
}

listing=$(step devices "$core" devices) || die "no Vulkan device could be listed (is a Vulkan driver installed?)"
# One line per device: "#<index> '<name>' <type>, Vulkan <version>, ...".
pick=$(grep -v "' cpu," <<<"$listing" | head -n 1)
if [[ -z $pick ]]; then
  ((allow_cpu)) || die "no non-CPU Vulkan device (found: $(tr '\n' ';' <<<"$listing")); --allow-cpu accepts a CPU one"
  pick=$(head -n 1 <<<"$listing")
fi
index=$(sed -E 's/^#([0-9]+) .*/\1/' <<<"$pick")
name=$(sed -E "s/^#[0-9]+ '([^']*)'.*/\1/" <<<"$pick")
[[ $index =~ ^[0-9]+$ ]] || die "cannot read the device line '$pick'"
slug=$(tr '[:upper:]' '[:lower:]' <<<"$name" | sed -E 's/[^a-z0-9]+/-/g; s/^-+//; s/-+$//' | cut -c1-60)
[[ -n $slug ]] || slug=device-$index
dir=$out/$slug
mkdir -p "$dir" || die "cannot make $dir"
echo "device-check: device #$index '$name' -> $dir" >&2
printf '%s\n' "$listing" >"$dir/devices.txt"

status=0
step devices-json "$core" devices --json "$dir/devices.json" >/dev/null || status=1

conform_args=(conform --device "#$index" --json "$dir/conform.json")
((validation)) && conform_args+=(--validation)
((quick)) && conform_args+=(--cosines 256 --shininess 16)
step conform "$core" "${conform_args[@]}" >"$dir/conform.txt"
rc=$?
((rc == 2)) && die "conform refused its input or device (see above)"
((rc != 0)) && status=1

bench_args=(bench --device "#$index" --json "$dir/bench.json")
((validation)) && bench_args+=(--validation)
((quick)) && bench_args+=(--quick)
step bench "$core" "${bench_args[@]}" >"$dir/bench.txt"
rc=$?
((rc == 2)) && die "bench refused its input or device (see above)"
((rc != 0)) && status=1

report_cmd="$build/fcomb report --conform $dir/conform.json --bench $dir/bench.json --out $dir/report"
if [[ -x $build/fcomb && -x .venv/bin/python && -f $dir/conform.json && -f $dir/bench.json ]]; then
  report_args=(report --conform "$dir/conform.json" --bench "$dir/bench.json" --out "$dir/report")
  # The analyze part is host arithmetic, the same on every device: the committed one is reused where present.
  [[ -d report/data/analyze ]] && report_args+=(--analyze report/data/analyze)
  step report "$build/fcomb" "${report_args[@]}" >"$dir/report.txt" || status=1
else
  echo "device-check: report not made here (needs $build/fcomb and .venv); on a set-up machine run: $report_cmd" >&2
fi

# On an AMD GPU under RADV ("... (RADV NAVI21)"), the RADV/ACO prediction of the committed counts beside this
# measurement (docs/gpu-isa.md): a comparison, not a check, so it never fails the run.
family=$(sed -nE 's/.*\(RADV ([A-Z0-9]+)\).*/\1/p' <<<"$name" | tr '[:upper:]' '[:lower:]')
if [[ -n $family && -f $dir/bench.json && -f report/data/radv_isa.json ]] && command -v python3 >/dev/null; then
  python3 tools/radv_isa.py costs report/data/radv_isa.json --family "$family" --out "$dir/predicted_costs.json" \
    --measured "$dir/bench.json" >"$dir/prediction.md" 2>&1 ||
    echo "device-check: no RADV prediction for $family (see $dir/prediction.md)" >&2
elif [[ -z $family ]]; then
  echo "device-check: not an AMD GPU under RADV: no ISA prediction to compare" >&2
fi

((status == 0)) && echo "device-check: passed on '$name' ($dir)" >&2 || echo "device-check: FAILED on '$name' ($dir)" >&2
exit $status

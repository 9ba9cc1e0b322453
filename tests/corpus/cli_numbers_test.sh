#!/usr/bin/env bash
# Bad numbers and bad options on every subcommand (render, compare, conform, bench, coeffs, analyze, devices,
# report), beyond tests/cli_contract_test.sh and tests/render/render_cli_test.sh: unknown options, missing values,
# non-numeric, n <= 0, NaN, inf, overflow, resolution 0 or 100000x100000, sample counts the device lacks, an unknown
# --device. Each must exit 2 with exactly one stderr line ("fcomb: error: ...", matching the case's pattern), write
# nothing, and fail before any large allocation: every run is under ulimit -v 4 GiB (skipped with --no-vm-limit
# for ASan builds) and timeout 60 s. A 100000x100000 RGBA32F target alone would be 149 GiB.
#
#   cli_numbers_test.sh FCOMB MAKE_CORPUS_PY [--no-vm-limit]
set -u
fcomb=$1
make_corpus=$2
vm_limit_kb=$((4 * 1024 * 1024))
[ "${3:-}" = "--no-vm-limit" ] && vm_limit_kb=""
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$make_corpus" "$tmp/corpus" >/dev/null || { echo "FAIL: make_corpus.py"; exit 1; }
scene=$tmp/corpus/scenes/valid_quad.gltf
out=$tmp/out
mkdir -p "$out"
failures=0
passes=0
fail() {
  echo "FAIL: $*"; failures=$((failures + 1))
}

expect() {  # expect CODE PATTERN DESCRIPTION -- ARGS...
  local want=$1 pattern=$2 what=$3
  shift 4
  (
    if [ -n "$vm_limit_kb" ]; then ulimit -v "$vm_limit_kb" || exit 99; fi
    exec timeout 60 "$fcomb" "$@"
  ) >"$tmp/stdout" 2>"$tmp/stderr"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    fail "$what: exit $got, want $want"; sed 's/^/    stderr: /' "$tmp/stderr" | tail -5; rm -rf "${out:?}"/*; return
  fi
  if [ "$want" -eq 2 ]; then
    local lines
    lines=$(wc -l <"$tmp/stderr")
    if [ "$lines" -ne 1 ]; then
      fail "$what: want exactly one stderr line, got $lines:"; sed 's/^/    stderr: /' "$tmp/stderr" | head -5
      rm -rf "${out:?}"/*; return
    fi
    if ! grep -q '^fcomb: error: ' "$tmp/stderr"; then
      fail "$what: not an 'fcomb: error:' line: $(cat "$tmp/stderr")"; rm -rf "${out:?}"/*; return
    fi
    if [ -n "$pattern" ] && ! grep -Eiq -- "$pattern" "$tmp/stderr"; then
      fail "$what: message does not name the problem (want /$pattern/): $(cat "$tmp/stderr")"; rm -rf "${out:?}"/*; return
    fi
  fi
  if [ -n "$(ls -A "$out")" ]; then
    if [ "$want" -eq 0 ]; then rm -rf "${out:?}"/*; else fail "$what: left files: $(ls -A "$out" | tr '\n' ' ')"; rm -rf "${out:?}"/*; return; fi
  fi
  echo "ok   $what: $(head -c 300 "$tmp/stderr" | tail -1)"
  passes=$((passes + 1))
}

r=(render "$scene" --out "$out/x.png")
small=(--width 16 --height 16)

# ---- render: the machinery works, then every bad value -------------------------------------------------------
expect 0 "" "render 1x1, 1 sample" -- "${r[@]}" --width 1 --height 1 --samples 1
expect 2 "bogus|extra|not expected|unknown|following" "render unknown option" -- "${r[@]}" --bogus 3
expect 2 "width|argument|expected|missing" "render --width without value" -- "${r[@]}" --width
expect 2 "out|required|expected" "render --out without value" -- render "$scene" --out
expect 2 "width|abc|convert|number|valid" "render --width abc" -- "${r[@]}" --width abc
expect 2 "width|-1|convert|number|valid|range" "render --width -1" -- "${r[@]}" --width -1
expect 2 "width|nan|convert|number|valid" "render --width nan" -- "${r[@]}" --width nan
expect 2 "width|convert|number|valid|range" "render --width 1.5" -- "${r[@]}" --width 1.5
expect 2 "size|width|outside" "render --width 0" -- "${r[@]}" --width 0 --height 16
expect 2 "size|height|outside" "render --height 0" -- "${r[@]}" --width 16 --height 0
expect 2 "size|outside|100000" "render 100000x100000" -- "${r[@]}" --width 100000 --height 100000
expect 2 "size|outside|16385" "render 16385x1" -- "${r[@]}" --width 16385 --height 1
expect 2 "width|convert|number|valid|range|size|outside" "render --width 2^32" -- "${r[@]}" --width 4294967296
expect 2 "width|convert|number|valid|range" "render --width 10^20" -- "${r[@]}" --width 100000000000000000000
expect 2 "MiB|memory|heap|samples|size" "render 16384x16384 (allowed size, GiBs of targets)" -- \
  "${r[@]}" --width 16384 --height 16384
expect 2 "samples 3|supported" "render --samples 3" -- "${r[@]}" "${small[@]}" --samples 3
expect 2 "samples 8|supported" "render --samples 8 (lavapipe: 1, 4)" -- "${r[@]}" "${small[@]}" --samples 8
expect 2 "samples 0|supported" "render --samples 0" -- "${r[@]}" "${small[@]}" --samples 0
expect 2 "samples|supported|convert|valid|range" "render --samples 128" -- "${r[@]}" "${small[@]}" --samples 128
expect 2 "samples|convert|number|valid|range" "render --samples -4" -- "${r[@]}" "${small[@]}" --samples -4
expect 2 "samples|convert|number|valid" "render --samples four" -- "${r[@]}" "${small[@]}" --samples four
expect 2 "shininess|\[1, 10000\]|n must|finite" "render --shininess nan" -- "${r[@]}" "${small[@]}" --shininess nan
expect 2 "shininess|\[1, 10000\]|n must|finite" "render --shininess inf" -- "${r[@]}" "${small[@]}" --shininess inf
expect 2 "shininess|\[1, 10000\]|n must" "render --shininess 0" -- "${r[@]}" "${small[@]}" --shininess 0
expect 2 "shininess|\[1, 10000\]|n must" "render --shininess -80" -- "${r[@]}" "${small[@]}" --shininess -80
expect 2 "shininess|\[1, 10000\]|n must" "render --shininess 1e308" -- "${r[@]}" "${small[@]}" --shininess 1e308
expect 2 "shininess|convert|number|valid" "render --shininess 1e999" -- "${r[@]}" "${small[@]}" --shininess 1e999
expect 2 "shininess|convert|number|valid" "render --shininess 80x" -- "${r[@]}" "${small[@]}" --shininess 80x
expect 2 "fov" "render --fov 0" -- "${r[@]}" "${small[@]}" --fov 0
expect 2 "fov" "render --fov 180" -- "${r[@]}" "${small[@]}" --fov 180
expect 2 "fov" "render --fov nan" -- "${r[@]}" "${small[@]}" --fov nan
expect 2 "fov" "render --fov -30" -- "${r[@]}" "${small[@]}" --fov -30
expect 2 "intensity" "render --light-intensity nan" -- "${r[@]}" "${small[@]}" --light-intensity nan
expect 2 "intensity" "render --light-intensity -1" -- "${r[@]}" "${small[@]}" --light-intensity -1
expect 2 "intensity" "render --light-intensity inf" -- "${r[@]}" "${small[@]}" --light-intensity inf
expect 2 "ambient" "render --ambient nan" -- "${r[@]}" "${small[@]}" --ambient nan
expect 2 "ambient" "render --ambient -0.5" -- "${r[@]}" "${small[@]}" --ambient -0.5
expect 2 "ambient" "render --ambient inf" -- "${r[@]}" "${small[@]}" --ambient inf
# Finite in double but not in float (or beyond what the shading products keep finite): bad input up front, not
# a failed non-finite check after the render.
expect 2 "ambient" "render --ambient 1e39" -- "${r[@]}" "${small[@]}" --ambient 1e39
expect 2 "radiance" "render --light-intensity 1e39" -- "${r[@]}" "${small[@]}" --light-intensity 1e39
expect 2 "radiance" "render --light-intensity 1e10" -- "${r[@]}" "${small[@]}" --light-intensity 1e10
expect 0 "" "render --light-intensity 1e8" -- "${r[@]}" "${small[@]}" --light-intensity 1e8
# Exposure in stops within [-20, 20] and a known tone map; the display transform is host-side, so these fail
# before the device is opened.
expect 0 "" "render --exposure -20 --tonemap none" -- "${r[@]}" "${small[@]}" --exposure -20 --tonemap none
expect 0 "" "render --exposure 20 --tonemap pbr-neutral" -- "${r[@]}" "${small[@]}" --exposure 20 --tonemap pbr-neutral
expect 2 "exposure" "render --exposure nan" -- "${r[@]}" "${small[@]}" --exposure nan
expect 2 "exposure" "render --exposure inf" -- "${r[@]}" "${small[@]}" --exposure inf
expect 2 "exposure" "render --exposure -inf" -- "${r[@]}" "${small[@]}" --exposure -inf
expect 2 "exposure" "render --exposure 20.5" -- "${r[@]}" "${small[@]}" --exposure 20.5
expect 2 "exposure" "render --exposure -21" -- "${r[@]}" "${small[@]}" --exposure -21
expect 2 "exposure|convert|number|valid" "render --exposure 1e999" -- "${r[@]}" "${small[@]}" --exposure 1e999
expect 2 "exposure|convert|number|valid" "render --exposure bright" -- "${r[@]}" "${small[@]}" --exposure bright
expect 2 "exposure|argument|expected|missing" "render --exposure without value" -- "${r[@]}" "${small[@]}" --exposure
expect 2 "tonemap.*aces" "render --tonemap aces" -- "${r[@]}" "${small[@]}" --tonemap aces
expect 2 "tonemap" "render --tonemap ''" -- "${r[@]}" "${small[@]}" --tonemap ''
expect 2 "tonemap" "render --tonemap PBR-Neutral (names are exact)" -- "${r[@]}" "${small[@]}" --tonemap PBR-Neutral
expect 2 "light-dir" "render --light-dir nan,0,1" -- "${r[@]}" "${small[@]}" --light-dir nan,0,1
expect 2 "light-dir" "render --light-dir 1,2,3,4" -- "${r[@]}" "${small[@]}" --light-dir 1,2,3,4
expect 2 "light-dir" "render --light-dir 1e999,0,0" -- "${r[@]}" "${small[@]}" --light-dir 1e999,0,0
expect 2 "light-dir" "render --light-dir ,," -- "${r[@]}" "${small[@]}" --light-dir ,,
expect 2 "camera-eye" "render --camera-eye inf,0,0" -- "${r[@]}" "${small[@]}" --camera-eye inf,0,0
expect 2 "camera-target" "render --camera-target 0,0" -- "${r[@]}" "${small[@]}" --camera-target 0,0
expect 2 "camera|eye|target|coincide|same|direction|degenerate" "render --camera-eye = --camera-target" -- \
  "${r[@]}" "${small[@]}" --camera-eye 1,2,3 --camera-target 1,2,3
expect 2 "source|nope" "render --source nope" -- "${r[@]}" "${small[@]}" --source nope
expect 2 "device|nope|match" "render --device nope" -- "${r[@]}" "${small[@]}" --device nope
expect 2 "device|#99|index|match" "render --device #99" -- "${r[@]}" "${small[@]}" --device '#99'
expect 2 "device|#-1|index|match" "render --device #-1" -- "${r[@]}" "${small[@]}" --device '#-1'
expect 2 "json|write|directory|cannot|No such" "render --json unwritable" -- "${r[@]}" "${small[@]}" \
  --json /proc/fcomb/x.json

# ---- compare -----------------------------------------------------------------------------------------------------
c=(compare "$scene" --out "$out/cmp" "${small[@]}")
expect 2 "heatmap-scale" "compare --heatmap-scale 0" -- "${c[@]}" --heatmap-scale 0
expect 2 "heatmap-scale" "compare --heatmap-scale -1" -- "${c[@]}" --heatmap-scale -1
expect 2 "heatmap-scale" "compare --heatmap-scale nan" -- "${c[@]}" --heatmap-scale nan
expect 2 "heatmap-scale" "compare --heatmap-scale inf" -- "${c[@]}" --heatmap-scale inf
expect 0 "" "compare --models f_comb,,f_kv (empty entries are skipped)" -- "${c[@]}" --models f_comb,,f_kv
expect 2 "models|is not one of|empty|argument|expected" "compare --models ''" -- "${c[@]}" --models ''
expect 2 "size|outside" "compare --width 0" -- compare "$scene" --out "$out/cmp" --width 0 --height 16
expect 2 "size|outside" "compare 100000x100000" -- compare "$scene" --out "$out/cmp" --width 100000 --height 100000
expect 2 "samples 8|supported" "compare --samples 8" -- "${c[@]}" --samples 8
expect 2 "device|nope|match" "compare --device nope" -- "${c[@]}" --device nope
# The last output failing must take the images already encoded with it (staged outputs, nothing left in $out).
expect 2 "json|write|directory|cannot|No such" "compare --json unwritable" -- "${c[@]}" --json /proc/fcomb/x.json
expect 2 "bogus|extra|not expected|unknown|following" "compare unknown option" -- "${c[@]}" --bogus
expect 2 "shininess|\[1, 10000\]|n must" "compare --shininess nan" -- "${c[@]}" --shininess nan
expect 2 "exposure" "compare --exposure nan" -- "${c[@]}" --exposure nan
expect 2 "exposure" "compare --exposure 1000" -- "${c[@]}" --exposure 1000
expect 2 "tonemap" "compare --tonemap filmic" -- "${c[@]}" --tonemap filmic

# ---- conform -----------------------------------------------------------------------------------------------------
expect 2 "cosines|2\^26" "conform --cosines 0" -- conform --cosines 0
expect 2 "cosines|2\^26" "conform --cosines 1" -- conform --cosines 1
expect 2 "cosines|convert|number|valid|range" "conform --cosines -5" -- conform --cosines -5
expect 2 "cosines|convert|number|valid" "conform --cosines abc" -- conform --cosines abc
expect 2 "cosines|convert|number|valid" "conform --cosines nan" -- conform --cosines nan
expect 2 "cosines|2\^26" "conform --cosines 10^12" -- conform --cosines 1000000000000
expect 2 "cosines|2\^26|convert|range|valid" "conform --cosines 2^64-1" -- conform --cosines 18446744073709551615
expect 2 "cosines|2\^26" "conform --cosines 65536 --shininess 65536" -- conform --cosines 65536 --shininess 65536
expect 2 "shininess|2\^26" "conform --shininess 0" -- conform --shininess 0
expect 2 "worst|convert|number|valid|range" "conform --worst -1" -- conform --worst -1 --variant f_kv --cosines 64 --shininess 4
expect 2 "variant|nope" "conform --variant nope" -- conform --variant nope
expect 2 "source|nope" "conform --source nope" -- conform --source nope
expect 2 "device|nope|match" "conform --device nope" -- conform --device nope
expect 2 "cosines|argument|expected|missing" "conform --cosines without value" -- conform --cosines
expect 2 "bogus|extra|not expected|unknown|following" "conform unknown option" -- conform --bogus

# ---- bench -------------------------------------------------------------------------------------------------------
expect 2 "--n|\[1, 10000\]|n must|shininess" "bench --n 0" -- bench --n 0
expect 2 "--n|\[1, 10000\]|n must|shininess" "bench --n -80" -- bench --n -80
expect 2 "--n|\[1, 10000\]|n must|shininess|finite" "bench --n nan" -- bench --n nan
expect 2 "--n|\[1, 10000\]|n must|shininess|finite" "bench --n inf" -- bench --n inf
expect 2 "--n|\[1, 10000\]|n must|shininess" "bench --n 10001" -- bench --n 10001
expect 2 "n|convert|number|valid" "bench --n eighty" -- bench --n eighty
expect 2 "invocations" "bench --invocations 0" -- bench --invocations 0
expect 2 "invocations" "bench --invocations 63" -- bench --invocations 63
expect 2 "invocations" "bench --invocations 2^24+1" -- bench --invocations 16777217
expect 2 "invocations|convert|number|valid|range" "bench --invocations -1" -- bench --invocations -1
expect 2 "invocations|convert|number|valid|range" "bench --invocations 2^40" -- bench --invocations 1099511627776
expect 2 "repetitions" "bench --repetitions 0" -- bench --repetitions 0
expect 2 "repetitions" "bench --repetitions 1001" -- bench --repetitions 1001
expect 2 "kernel|nope" "bench --kernel nope" -- bench --kernel nope
expect 2 "distribution|nope" "bench --distribution nope" -- bench --distribution nope
expect 2 "device|nope|match" "bench --device nope" -- bench --device nope --quick
expect 2 "bogus|extra|not expected|unknown|following" "bench unknown option" -- bench --bogus

# ---- coeffs, analyze, devices, report ------------------------------------------------------------------------------
expect 2 "n|\[1, 10000\]|n must|shininess" "coeffs --n 1e-320 (denormal)" -- coeffs --n 1e-320
expect 2 "n|convert|number|valid" "coeffs --n 1e999" -- coeffs --n 1e999
expect 2 "n|\[1, 10000\]|n must|shininess|finite" "coeffs --n -inf" -- coeffs --n -inf
expect 2 "n|convert|number|valid" "coeffs --n 80abc" -- coeffs --n 80abc
expect 2 "n|convert|number|valid|expected|argument" "coeffs --n ''" -- coeffs --n ''
expect 2 "n|required" "coeffs without --n" -- coeffs
expect 2 "connect-source|nope" "coeffs --connect-source nope" -- coeffs --n 80 --connect-source nope
expect 0 "" "coeffs --n 0x50 (CLI11 reads hex: 80)" -- coeffs --n 0x50
expect 2 "n-max|\[256, 10000\]|n must" "analyze --n-max 0" -- analyze --n-max 0 --out "$out/a"
expect 2 "n-max|\[256, 10000\]|n must|finite" "analyze --n-max nan" -- analyze --n-max nan --out "$out/a"
expect 2 "n-max|\[256, 10000\]|n must" "analyze --n-max 1e9" -- analyze --n-max 1e9 --out "$out/a"
expect 2 "threads|convert|number|valid|range" "analyze --threads -1" -- analyze --threads -1 --out "$out/a"
expect 2 "threads|convert|number|valid" "analyze --threads many" -- analyze --threads many --out "$out/a"
expect 2 "bogus|extra|not expected|unknown|following" "devices unknown option" -- devices --bogus
expect 2 "device|nope|match" "report --device nope" -- report --device nope --quick --out "$out/rep"

# ---- no Vulkan driver at all: the loader is pointed at a manifest that does not exist --------------------------
for sub in "devices" "conform --cosines 64 --shininess 4" "bench --quick" "render $scene --out $out/x.png"; do
  # shellcheck disable=SC2086  # $sub is split into its words on purpose
  VK_DRIVER_FILES=/nonexistent/icd.json VK_ICD_FILENAMES=/nonexistent/icd.json \
    expect 2 "no Vulkan driver" "$sub with no Vulkan driver" -- $sub
done

echo "cli_numbers: $passes passed, $failures failed"
[ "$failures" -eq 0 ]

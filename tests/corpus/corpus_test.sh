#!/usr/bin/env bash
# fcomb render on every scene of the malformed-scene corpus (tests/corpus/make_corpus.py, generated fresh into a
# temporary folder): malformed scenes exit 2 with exactly one stderr line that matches the case's pattern and
# leave no file behind; odd-but-valid scenes render (exit 0) and write the image. Every run is bounded in time
# (timeout 30 s) and in address space (ulimit -v 4 GiB; skipped with --no-vm-limit, for ASan builds, whose shadow
# memory reserves terabytes of address space -- ASan's own allocator limits then apply).
#
#   corpus_test.sh FCOMB MAKE_CORPUS_PY [--no-vm-limit] [--validation] [--only REGEX]
set -u
fcomb=$1
make_corpus=$2
shift 2
vm_limit_kb=$((4 * 1024 * 1024))
validation=()
only=""
while [ $# -gt 0 ]; do
  case $1 in
    --no-vm-limit) vm_limit_kb="" ;;
    --validation) validation=(--validation) ;;
    --only) only=$2; shift ;;
    *) echo "corpus_test: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$make_corpus" "$tmp/corpus" >/dev/null || { echo "FAIL: make_corpus.py"; exit 1; }

failures=0
passes=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

run_one() {  # run_one SCENE OUTDIR: fcomb render under the time and memory bounds; sets $rc
  (
    if [ -n "$vm_limit_kb" ]; then ulimit -v "$vm_limit_kb" || exit 99; fi
    exec timeout 30 "$fcomb" render "$1" --out "$2/x.png" --width 64 --height 64 "${validation[@]}"
  ) >"$tmp/stdout" 2>"$tmp/stderr"
  rc=$?
}

while IFS=$'\t' read -r file expect pattern what; do
  case $file in ''|'#'*) continue ;; esac
  if [ -n "$only" ] && ! [[ $file =~ $only ]]; then continue; fi
  out=$tmp/out/$file
  mkdir -p "$out"
  start=$(date +%s%N)
  run_one "$tmp/corpus/scenes/$file" "$out"
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  label="$file ($what)"
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then fail "$label: timed out after 30 s"; continue; fi
  if [ "$rc" -eq 99 ]; then fail "$label: could not set ulimit -v"; continue; fi
  if [ "$rc" -ne "$expect" ]; then
    fail "$label: exit $rc, want $expect"; sed 's/^/    stderr: /' "$tmp/stderr" | head -5; continue
  fi
  if [ "$expect" -eq 2 ]; then
    lines=$(wc -l <"$tmp/stderr")
    if [ "$lines" -ne 1 ]; then
      fail "$label: want exactly one stderr line, got $lines:"; sed 's/^/    stderr: /' "$tmp/stderr" | head -5; continue
    fi
    if ! grep -Eiq -- "$pattern" "$tmp/stderr"; then
      fail "$label: message does not name the problem (want /$pattern/): $(cat "$tmp/stderr")"; continue
    fi
    if ! grep -q '^fcomb: error: ' "$tmp/stderr"; then fail "$label: not an 'fcomb: error:' line"; continue; fi
    if [ -n "$(ls -A "$out")" ]; then fail "$label: rejected, but left files: $(ls -A "$out" | tr '\n' ' ')"; continue; fi
    echo "ok   $file: $(cat "$tmp/stderr") [${ms} ms]"
  else
    if [ ! -s "$out/x.png" ]; then fail "$label: exit 0 but no image"; continue; fi
    if [ "$(ls -A "$out")" != "x.png" ]; then fail "$label: stray files: $(ls -A "$out" | tr '\n' ' ')"; continue; fi
    echo "ok   $file: rendered [${ms} ms]$(grep -c 'warning' "$tmp/stderr" | sed 's/^0$//; s/^\(.\+\)$/, \1 warning(s)/')"
  fi
  passes=$((passes + 1))
done <"$tmp/corpus/manifest.tsv"

echo "corpus: $passes passed, $failures failed"
[ "$passes" -gt 0 ] && [ "$failures" -eq 0 ]

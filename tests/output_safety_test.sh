#!/usr/bin/env bash
# What every subcommand promises about its outputs, end to end (README "Reliability"): a full disk or a failed
# write is exit 2 and leaves the old file; no output replaces a folder, a device node or one of the run's inputs;
# two outputs naming one file are refused; every output is checked before the work; FIFOs and standard streams are
# written, not renamed over; a file size limit is a write error; SIGINT and SIGTERM leave no temporaries, created
# folders or scratch folders; results on stdout are checked too.
set -u
fcomb=$1
assets=$2
. "$(dirname "$0")/lib/checks.sh"

exit_is() {  # exit_is CODE COMMAND...: runs it, true when it exits CODE with a one-line error (for code 2)
  local want=$1
  shift
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  [ "$got" -eq "$want" ] || { echo "exit $got, want $want"; cat "$tmp/err"; return 1; }
  [ "$want" -ne 2 ] || [ "$(wc -l <"$tmp/err")" -eq 1 ] || { echo "not one line:"; cat "$tmp/err"; return 1; }
}
one_line_escaped() {  # the message quotes the bad bytes as \xNN: valid UTF-8, one line
  "$@" >"$tmp/out" 2>"$tmp/err"
  [ $? -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q 'xFF' "$tmp/err" && iconv -f UTF-8 -t UTF-8 "$tmp/err" >/dev/null
}
no_process() { ! grep -aqs -- "$1" /proc/[0-9]*/cmdline; }  # no process whose command line matches the pattern
no_temporaries() { ! find "$1" -name '.fcomb-*' | grep -q .; }

cp "$assets/sphere.gltf" "$assets/sphere.bin" "$tmp/"
scene=$tmp/sphere.gltf
data="$(cd "$(dirname "$0")/.." && pwd)/report/data"
sum_before=$(cat "$tmp/sphere.gltf" "$tmp/sphere.bin" | md5sum)
render=(render "$scene" --width 64 --height 48 --samples 1)

check "stdout results on a full device are exit 2" exit_is 2 bash -c "'$fcomb' coeffs --n 80 > /dev/full"
check "the scene as --json is refused" exit_is 2 "$fcomb" "${render[@]}" --out "$tmp/a.png" --json "$scene"
check "the scene's buffer as --out is refused" exit_is 2 "$fcomb" "${render[@]}" --out "$tmp/sphere.bin"
check "inputs unchanged" test "$(cat "$tmp/sphere.gltf" "$tmp/sphere.bin" | md5sum)" = "$sum_before"
check "--out and --json naming one file are refused" exit_is 2 "$fcomb" "${render[@]}" --out "$tmp/x.png" --json "$tmp/x.png"
check "nothing written for them" test ! -e "$tmp/x.png"
check "a device node is refused" exit_is 2 "$fcomb" "${render[@]}" --out "$tmp/d.png" --json /dev/null
check "/dev/null is still a device" test -c /dev/null
mkdir "$tmp/folder.png"
check "a folder as --out is refused" exit_is 2 "$fcomb" "${render[@]}" --out "$tmp/folder.png"
check "the folder stays" test -d "$tmp/folder.png"
check "--json /dev/stdout is written" bash -c "'$fcomb' ${render[*]} --out '$tmp/s.png' --json /dev/stdout | python3 -m json.tool >/dev/null"
check "/dev/stdout is still a link" test -L /dev/stdout
mkfifo "$tmp/fifo"
(cat "$tmp/fifo" >"$tmp/from_fifo") &
check "a FIFO as --json is written" exit_is 0 "$fcomb" coeffs --n 80 --json "$tmp/fifo"
wait
check "the FIFO carried the JSON" python3 -m json.tool "$tmp/from_fifo"
check "the FIFO is still a FIFO" test -p "$tmp/fifo"
long=$(printf 'n%.0s' $(seq 1 250)).png
check "a 254-character output name works" exit_is 0 "$fcomb" "${render[@]}" --out "$tmp/$long"

# A full disk, with a file size limit standing in for it: the PNG's write fails, the old image stays.
echo "old image" >"$tmp/keep.png"
# SIGXFSZ is not ignored here: fcomb ignores it itself, so the limit shows as EFBIG and a one-line error, not
# as a process killed by the signal (exit 153) with its temporaries left.
mkdir "$tmp/xfsz"
check "a write the disk refuses is exit 2" exit_is 2 bash -c "ulimit -f 1; exec '$fcomb' render '$scene' --width 256 --height 256 --samples 1 --out '$tmp/keep.png'"
check "said as a write error" grep -q "File too large" "$tmp/err"
check "the old image stays" grep -q "old image" "$tmp/keep.png"
check "export-brdf on a full disk is exit 2" exit_is 2 bash -c "ulimit -f 1; exec '$fcomb' export-brdf --out '$tmp/brdf' --model all"
check "and leaves no part of the set" test ! -e "$tmp/brdf"
check "analyze on a full disk is exit 2" exit_is 2 bash -c "ulimit -f 1; exec '$fcomb' analyze --quiet --n-max 256 --out '$tmp/xfsz/an' >/dev/null"
check "and leaves none of its files" test ! -e "$tmp/xfsz/an"
check "no temporaries after the full disks" no_temporaries "$tmp"

check "analyze with an unwritable --json is exit 2" exit_is 2 "$fcomb" analyze --quiet --out "$tmp/an" --json /proc/fcomb/a.json
check "and writes none of its seven files" test ! -e "$tmp/an"
check "analyze --threads 100000 is exit 2" exit_is 2 "$fcomb" analyze --quiet --threads 100000 --out "$tmp/an"

"$fcomb" analyze --quiet --out "$tmp/killed" >/dev/null 2>&1 &
pid=$!
sleep 1
kill -TERM "$pid"
wait "$pid"
check "SIGTERM ends the run by the signal" test $? -eq 143
check "SIGTERM leaves no temporaries" no_temporaries "$tmp"
# SIGINT (a shell's background job ignores it: env --default-signal gives it back) ends the run by the signal,
# as a failure would: the folders it created, its temporaries and its scratch folder go, its children end.
wait_for() {  # wait_for SECONDS COMMAND...: polls until COMMAND succeeds
  local i
  for ((i = 0; i < $1 * 10; i++)); do "${@:2}" && return 0; sleep 0.1; done
  return 1
}
env --default-signal=INT "$fcomb" render "$scene" --width 2048 --height 2048 --samples 4 \
  --out "$tmp/int/a/b/x.png" --json "$tmp/int/c/x.json" >/dev/null 2>&1 &
pid=$!
wait_for 20 test -d "$tmp/int/a/b"  # staged: the scene, the device and a 2048² render are still ahead
kill -INT "$pid"
wait "$pid"
check "SIGINT ends a render by the signal (130)" test $? -eq 130
check "and removes the folders it created" test ! -e "$tmp/int"
mkdir "$tmp/scratch"
for sig in INT TERM; do
  TMPDIR=$tmp/scratch env --default-signal=INT "$fcomb" report --out "$tmp/rep_$sig/sub" \
    --conform "$data/conform.json" --bench "$data/bench.json" >/dev/null 2>&1 &
  pid=$!
  wait_for 20 bash -c "ls '$tmp/scratch' | grep -q fcomb-report"  # analyze and tools/report.py still ahead
  sleep 0.2
  kill -"$sig" "$pid"
  wait "$pid"
  check "SIG$sig ends a report by the signal" test $? -eq $((128 + $(kill -l "$sig")))
  check "SIG$sig leaves no scratch folder" test -z "$(ls -A "$tmp/scratch")"
  check "SIG$sig leaves no --out folder" test ! -e "$tmp/rep_$sig"
  check "SIG$sig ends the report's child run" no_process "$tmp/scratch/[f]comb-report"
done
check "invalid UTF-8 in a message is escaped" one_line_escaped "$fcomb" render "$tmp/$(printf 'bad\xff\nname').gltf" --out "$tmp/u.png"
cp "$data/bench.json" "$tmp/costs.json"
costs_before=$(md5sum <"$tmp/costs.json")
check "--costs as --json is refused" exit_is 2 "$fcomb" "${render[@]}" --out "$tmp/c.png" --max-error 0.01 \
  --costs "$tmp/costs.json" --json "$tmp/costs.json"
check "--costs as --out is refused" exit_is 2 "$fcomb" "${render[@]}" --out "$tmp/costs.json" --max-error 0.01 \
  --costs "$tmp/costs.json"
check "the costs file is unchanged" test "$(md5sum <"$tmp/costs.json")" = "$costs_before"
check "bench refuses a --json that is one of its scenes' files" exit_is 2 "$fcomb" bench --quick --no-scaling \
  --kernel f_comb --assets "$tmp" --json "$tmp/sphere.bin"
check "and runs nothing first" test ! -s "$tmp/out"
check "the scene is unchanged" test "$(cat "$tmp/sphere.gltf" "$tmp/sphere.bin" | md5sum)" = "$sum_before"
# An unwritable --json is found before the work: nothing is printed (or measured) first.
for cmd in "coeffs --n 80" "devices" "conform --variant f_kv --cosines 256 --shininess 8" \
  "bench --quick --no-scaling --no-fragment --kernel f_comb" "isa --no-fragments --kernel f_comb"; do
  # shellcheck disable=SC2086
  check "$cmd with an unwritable --json is exit 2" exit_is 2 "$fcomb" $cmd --json /proc/fcomb/x.json
  check "$cmd with an unwritable --json prints nothing first" test ! -s "$tmp/out"
done
# compare: an image name that is one of the scene's files is refused before the renders (one line, no progress).
mkdir "$tmp/cmp"
sed 's/"sphere.bin"/"sphere_f_kv.png"/' "$assets/sphere.gltf" >"$tmp/cmp/sphere.gltf"
cp "$assets/sphere.bin" "$tmp/cmp/sphere_f_kv.png"
check "compare refuses an output that is a scene file, before rendering" exit_is 2 "$fcomb" compare \
  "$tmp/cmp/sphere.gltf" --out "$tmp/cmp" --models f_kv --width 32 --height 24 --samples 1
check "the scene file is unchanged" cmp "$assets/sphere.bin" "$tmp/cmp/sphere_f_kv.png"
mkdir "$tmp/costs_folder"
check "--costs naming a folder is exit 2" exit_is 2 "$fcomb" "${render[@]}" --out "$tmp/c.png" --max-error 0.01 --costs "$tmp/costs_folder"
mkfifo "$tmp/costs_fifo"
check "--costs naming a FIFO is exit 2, not a hang" exit_is 2 timeout 20 "$fcomb" "${render[@]}" --out "$tmp/c.png" --max-error 0.01 --costs "$tmp/costs_fifo"
# fcomb report: the page, the joined JSON, the plots and the data appear together or not at all.
mkdir "$tmp/rep"
echo "old page" >"$tmp/rep/README.md"
echo '{"passed": true, "variants": "not a list"}' >"$tmp/bogus_conform.json"
check "report with a bogus input is exit 2" bash -c "'$fcomb' report --out '$tmp/rep' --analyze '$data/analyze' \
  --bench '$data/bench.json' --conform '$tmp/bogus_conform.json' >/dev/null 2>&1; test \$? -eq 2"
check "and leaves the old report as it was, nothing added" \
  bash -c "test \"\$(ls -A '$tmp/rep')\" = README.md && grep -qx 'old page' '$tmp/rep/README.md'"
check "report from the committed data" exit_is 0 "$fcomb" report --out "$tmp/rep" --analyze "$data/analyze" \
  --bench "$data/bench.json" --conform "$data/conform.json"
check "writes the page, the JSON, the plots and the data together" test -s "$tmp/rep/README.md" -a \
  -s "$tmp/rep/report.json" -a -s "$tmp/rep/pareto_32-100.png" -a -s "$tmp/rep/data/conform.json" -a \
  -s "$tmp/rep/data/analyze/analyze.json" -a -s "$tmp/rep/data/catalogue.json"
check "report refuses an --out that is a file" bash -c "'$fcomb' report --out '$tmp/rep/README.md' \
  --analyze '$data/analyze' --bench '$data/bench.json' --conform '$data/conform.json' >/dev/null 2>&1; test \$? -eq 2"
check "no temporaries after everything" no_temporaries "$tmp"
finish output_safety

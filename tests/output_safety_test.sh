#!/usr/bin/env bash
# What every subcommand promises about its outputs, end to end (README "Reliability"): a full disk or a failed
# write is exit 2 and leaves the old file; no output replaces a folder, a device node or one of the run's inputs;
# two outputs naming one file are refused; FIFOs and standard streams are written, not renamed over; SIGTERM
# leaves no temporaries; results on stdout are checked too.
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
no_temporaries() { ! find "$1" -name '.fcomb-*' | grep -q .; }

cp "$assets/sphere.gltf" "$assets/sphere.bin" "$tmp/"
scene=$tmp/sphere.gltf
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
check "a write the disk refuses is exit 2" exit_is 2 bash -c "ulimit -f 1; trap '' XFSZ; exec '$fcomb' ${render[*]} --width 256 --height 256 --out '$tmp/keep.png'"
check "the old image stays" grep -q "old image" "$tmp/keep.png"
check "export-brdf on a full disk is exit 2" exit_is 2 bash -c "ulimit -f 1; trap '' XFSZ; exec '$fcomb' export-brdf --out '$tmp/brdf' --model all"
check "and leaves no part of the set" test ! -e "$tmp/brdf"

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
check "invalid UTF-8 in a message is escaped" one_line_escaped "$fcomb" render "$tmp/$(printf 'bad\xff\nname').gltf" --out "$tmp/u.png"
mkdir "$tmp/costs_folder"
check "--costs naming a folder is exit 2" exit_is 2 "$fcomb" "${render[@]}" --out "$tmp/c.png" --max-error 0.01 --costs "$tmp/costs_folder"
mkfifo "$tmp/costs_fifo"
check "--costs naming a FIFO is exit 2, not a hang" exit_is 2 timeout 20 "$fcomb" "${render[@]}" --out "$tmp/c.png" --max-error 0.01 --costs "$tmp/costs_fifo"
# fcomb report: the page, the joined JSON, the plots and the data appear together or not at all.
data="$(cd "$(dirname "$0")/.." && pwd)/report/data"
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

#!/usr/bin/env bash
# fcomb view end to end under Xvfb, on lavapipe with --validation (any validation message fails the viewer: exit 1):
#   1. --screenshot (the presented image read back from the swapchain) equals `fcomb render`'s PNG of the same scene,
#      options and size, with and without the overlay (outside its band);
#   1b. textured scenes: the window equals render's PNG;
#   2. a real screenshot of the window taken from the X server (xwd -id) equals the same PNG outside the overlay band;
#   3. real X input (xdotool): Right switches the model (window title, log and image follow, and the window then
#      equals `fcomb render --model <that model>`), Up multiplies n by 1.25 (equals `render --shininess 100`), a
#      resize rebuilds the swapchain (equals `render` at the new size), a mouse drag orbits (the image changes), R
#      resets (equals `render` with the command line's options again), Q quits with exit 0;
#   4. no display, bad options: exit 2 with one line `fcomb: error: ...`.
# Tolerance: 0 8-bit codes. The viewer encodes the renderer's float image with the PNG writer's own to_srgb8 and the
# bytes then only move (staging copy, swapchain image, X PutImage into a 24-bit TrueColor visual): nothing rounds.
# xvfb-run, xwd and xdotool missing is a failure, not a skip: tools/setup.sh installs them.
set -u
fcomb=$1
image_diff=$2
scene=$3
make_scenes=$4  # fcomb_make_test_scenes: writes textured.gltf
cube=$5         # the shared glTF sample Cube; absent: only the generated textured scene is viewed
for tool in xvfb-run xwd xdotool; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool is not installed (tools/setup.sh installs it)"; exit 1; }
done
if [ -z "${FCOMB_VIEW_UNDER_XVFB:-}" ]; then
  # A private server on a free display, 24-bit TrueColor (xvfb-run's default screen is 8-bit).
  exec xvfb-run -a -s "-screen 0 1280x1024x24 -nolisten tcp" env FCOMB_VIEW_UNDER_XVFB=1 "$0" "$@"
fi

tmp=$(mktemp -d)
viewer_pid=
cleanup() {
  [ -n "$viewer_pid" ] && kill "$viewer_pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
failures=0
passes=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { passes=$((passes + 1)); }
band=40   # view/overlay.hpp kOverlayBandHeight
W=320
H=240
common=(--width $W --height $H --shininess 80 --validation)

expect() {  # expect CODE DESCRIPTION -- ARGS...
  local want=$1 what=$2
  shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    fail "$what: exit $got, want $want"; cat "$tmp/err"; return 1
  fi
  if [ "$want" -eq 2 ] && { [ "$(wc -l <"$tmp/err")" -ne 1 ] || ! grep -q '^fcomb: error: ' "$tmp/err"; }; then
    fail "$what: want a one-line 'fcomb: error:', got:"; cat "$tmp/err"; return 1
  fi
  pass
}

same() {  # same A B ROWS_EXCLUDED DESCRIPTION
  if "$image_diff" "$1" "$2" --exclude-top "$3" --max-diff 0; then pass; else fail "$4"; fi
}

# --- 1. swapchain read-back against the offscreen render -------------------------------------------------------
expect 0 "render reference" -- "$fcomb" render "$scene" --out "$tmp/ref.png" "${common[@]}"
expect 0 "view --frames 3 --no-overlay --screenshot" -- "$fcomb" view "$scene" "${common[@]}" --frames 3 \
  --no-overlay --screenshot "$tmp/shot.png" --json "$tmp/view.json" && cat "$tmp/err"
same "$tmp/shot.png" "$tmp/ref.png" 0 "swapchain read-back (no overlay) differs from fcomb render"
python3 -c "
import json
j = json.load(open('$tmp/view.json'))
assert j['frames'] == 3 and j['extent'] == [$W, $H], j
assert j['validation_messages'] == 0 and j['model'] == 'f_comb' and j['shininess'] == 'n 80', j
assert j['timings_ms']['mean_frame'] > 0, j
" && pass || fail "view --json"
expect 0 "view with overlay" -- "$fcomb" view "$scene" "${common[@]}" --frames 2 --screenshot "$tmp/shot_overlay.png"
same "$tmp/shot_overlay.png" "$tmp/ref.png" $band "read-back with overlay differs outside the overlay band"
if "$image_diff" "$tmp/shot_overlay.png" "$tmp/ref.png" --expect-different >/dev/null; then pass; else
  fail "the overlay drew nothing"; fi

# Exposure and tone map reach the screen as they reach render's PNG (and change it: not the default image).
expect 0 "render --exposure 1 --tonemap none" -- "$fcomb" render "$scene" --out "$tmp/ref_ev.png" "${common[@]}" \
  --exposure 1 --tonemap none
expect 0 "view --exposure 1 --tonemap none" -- "$fcomb" view "$scene" "${common[@]}" --frames 1 --no-overlay \
  --exposure 1 --tonemap none --screenshot "$tmp/shot_ev.png"
same "$tmp/shot_ev.png" "$tmp/ref_ev.png" 0 "view with --exposure 1 --tonemap none differs from fcomb render's"
if "$image_diff" "$tmp/shot_ev.png" "$tmp/ref.png" --expect-different >/dev/null; then pass; else
  fail "--exposure 1 --tonemap none changed nothing on screen"; fi

# Textured scenes (the generated quad: base colour, roughness texture, MASK; and the shared glTF sample Cube where
# this checkout has it beside it) reach the window as they reach render's PNG: textures, samplers and per-pixel n
# go through the same renderer.
"$make_scenes" "$tmp/scenes" >/dev/null || fail "make_test_scenes"
textured=("$tmp/scenes/textured.gltf")
[ -f "$cube" ] && textured+=("$cube")
for t in "${textured[@]}"; do
  tex=(--width $W --height $H --model f_comb_minimax --validation)
  expect 0 "render $(basename "$t")" -- "$fcomb" render "$t" --out "$tmp/tex_ref.png" "${tex[@]}"
  expect 0 "view $(basename "$t")" -- "$fcomb" view "$t" "${tex[@]}" --frames 2 --no-overlay \
    --screenshot "$tmp/tex_shot.png"
  same "$tmp/tex_shot.png" "$tmp/tex_ref.png" 0 "view of $(basename "$t") differs from fcomb render"
done

# --- 2./3. the live window: X server screenshots and real input ----------------------------------------------------
mark=0
act() {  # act XDOTOOL-ARGS...: remember where the log is, then send the input
  mark=$(wc -l <"$tmp/live.err")
  xdotool "$@"
}
wait_frame() {  # wait_frame [PATTERN]: until a frame presented after the last act (and matching PATTERN) is logged
  local pattern=${1:-}
  for _ in $(seq 600); do
    tail -n +$((mark + 1)) "$tmp/live.err" | grep 'presented' | grep -q -- "$pattern" && return 0
    kill -0 "$viewer_pid" 2>/dev/null || { echo "viewer exited:"; cat "$tmp/live.err"; return 1; }
    sleep 0.1
  done
  echo "timed out waiting for a frame matching '$pattern':"; cat "$tmp/live.err"; return 1
}
last_frame() { tail -n +$((mark + 1)) "$tmp/live.err" | grep 'presented' | tail -n 1; }
grab() {  # grab OUT.xwd REFERENCE.png DESCRIPTION: the window from the X server equals the reference (retried
  # briefly: the server may not have drawn the last PutImage the instant present returned)
  for _ in 1 2 3 4 5 6 7 8 9 10; do
    xwd -silent -id "$wid" >"$1" || break
    "$image_diff" "$1" "$2" --exclude-top $band --max-diff 0 >"$tmp/diff.txt" && { cat "$tmp/diff.txt"; pass; return; }
    sleep 0.3
  done
  cat "$tmp/diff.txt"; fail "$3"
}

"$fcomb" view "$scene" "${common[@]}" --verbose 2>"$tmp/live.err" &
viewer_pid=$!
if wait_frame; then
  wid=$(xdotool search --sync --name '^fcomb view - ' | head -n 1)
  geometry=$(xwininfo -id "$wid" | awk '/Width:/ {w=$2} /Height:/ {h=$2} END {print w "x" h}')
  [ "$geometry" = "${W}x${H}" ] && pass || fail "window is $geometry, want ${W}x${H}"
  grab "$tmp/a.xwd" "$tmp/ref.png" "X screenshot of the window differs from fcomb render"

  act key --window "$wid" Right
  wait_frame || fail "no frame after Right"
  model=$(last_frame | sed -E 's/.*presented: ([a-z0-9_+]+), .*/\1/')
  title=$(xdotool getwindowname "$wid")
  case "$title" in *" - $model - n 80"*) pass ;; *) fail "title '$title' does not name model '$model'" ;; esac
  [ -n "$model" ] && [ "$model" != f_comb ] && pass || fail "Right did not switch the model ('$model')"
  expect 0 "render reference for $model" -- "$fcomb" render "$scene" --out "$tmp/ref_model.png" "${common[@]}" \
    --model "$model"
  grab "$tmp/b.xwd" "$tmp/ref_model.png" "window after Right differs from fcomb render --model $model"
  if "$image_diff" "$tmp/b.xwd" "$tmp/a.xwd" --exclude-top $band --expect-different; then pass; else
    fail "the image did not change with the model"; fi

  act key --window "$wid" Up
  wait_frame ", n 100, " && pass || fail "Up did not make n 100"
  expect 0 "render reference for n 100" -- "$fcomb" render "$scene" --out "$tmp/ref_n.png" \
    --width $W --height $H --validation --model "$model" --shininess 100
  grab "$tmp/c.xwd" "$tmp/ref_n.png" "window after Up differs from fcomb render --shininess 100"

  # Resize: the swapchain and the renderer's targets are rebuilt, and the window equals `render` at the new size.
  act windowsize "$wid" 400 300
  wait_frame ", 400x300, " && pass || fail "no 400x300 frame after resize"
  expect 0 "render reference at 400x300" -- "$fcomb" render "$scene" --out "$tmp/ref_big.png" \
    --width 400 --height 300 --validation --model "$model" --shininess 100
  grab "$tmp/c2.xwd" "$tmp/ref_big.png" "window after resize differs from fcomb render at 400x300"

  act mousemove --window "$wid" 160 150 mousedown 1 mousemove --window "$wid" 220 130 mouseup 1
  wait_frame || fail "no frame after a drag"
  sleep 0.5
  xwd -silent -id "$wid" >"$tmp/d.xwd"
  if "$image_diff" "$tmp/d.xwd" "$tmp/c2.xwd" --exclude-top $band --expect-different; then pass; else
    fail "dragging did not orbit"; fi

  # R: camera, model and n back to the command line's.
  act key --window "$wid" r
  wait_frame "presented: f_comb, n 80, " || fail "no f_comb n 80 frame after R"
  expect 0 "render reference f_comb 400x300" -- "$fcomb" render "$scene" --out "$tmp/ref_reset.png" \
    --width 400 --height 300 --validation --shininess 80
  grab "$tmp/e.xwd" "$tmp/ref_reset.png" "window after R differs from fcomb render with the command line's options"

  # Digits pick a model by its place in the list (1 = the first); the keypad's digits too.
  act key --window "$wid" 3
  wait_frame "presented: schlick, " && pass || fail "3 did not select the third model (schlick)"
  act key --window "$wid" KP_5
  wait_frame "presented: f_kv, " && pass || fail "keypad 5 did not select the fifth model (f_kv)"

  xdotool key --window "$wid" q 2>/dev/null  # the window is gone before the key release: BadWindow
  wait "$viewer_pid"
  rc=$?
  viewer_pid=
  [ "$rc" -eq 0 ] && pass || { fail "viewer exit $rc after Q"; cat "$tmp/live.err"; }
  tail -n 1 "$tmp/live.err"
else
  fail "the live viewer presented no frame"
fi

# --- 4. bad environment and bad options ----------------------------------------------------------------------------
expect 2 "no display" -- env -u DISPLAY -u WAYLAND_DISPLAY "$fcomb" view "$scene" --frames 1
expect 2 "unknown model" -- "$fcomb" view "$scene" --frames 1 --model nope
expect 2 "screenshot not png" -- "$fcomb" view "$scene" --frames 1 --screenshot "$tmp/x.exr"
expect 2 "missing scene" -- "$fcomb" view "$tmp/missing.gltf" --frames 1
expect 2 "bad frames" -- "$fcomb" view "$scene" --frames abc
expect 2 "zero width" -- "$fcomb" view "$scene" --frames 1 --width 0
expect 2 "bad shininess" -- "$fcomb" view "$scene" --frames 1 --shininess 0
expect 2 "bad exposure" -- "$fcomb" view "$scene" --frames 1 --exposure nan
expect 2 "bad tonemap" -- "$fcomb" view "$scene" --frames 1 --tonemap aces
expect 0 "help" -- "$fcomb" view --help
grep -q 'Up / Down' "$tmp/out" && pass || fail "--help lacks the key list"
[ -e "$tmp/x.exr" ] && fail "a refused screenshot was written"

echo "view: $passes passed, $failures failed"
[ "$failures" -eq 0 ]

#!/usr/bin/env bash
# The default display transform keeps the bundled scenes (assets/*.gltf) and a white box under the default light
# from clipping, and the shares of pixels that `--tonemap none` clips are the ones docs/rendering.md states (its
# table "Clipped pixels", measured at 512x384, 4x MSAA, lavapipe): each scene is rendered with the defaults
# (the JSON's clipped_fraction must be 0; its exposed_over_1_fraction is what `none` would clip) and with
# `--tonemap none` (whose clipped_fraction must be that same share), then the table is compared digit for digit.
#
#   clipping_test.sh FCOMB ASSETS_DIR DOC_MD MAKE_WHITE_BOX_PY
set -u
fcomb=$1
assets=$2
doc=$3
make_box=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$make_box" "$tmp/white_box.gltf" || { echo "FAIL: make_white_box.py"; exit 1; }
failures=0
for scene in sphere spheres teapot robot white_box; do
  path=$assets/$scene.gltf
  [ "$scene" = white_box ] && path=$tmp/white_box.gltf
  for mode in default none; do
    extra=()
    [ "$mode" = none ] && extra=(--tonemap none)
    if ! "$fcomb" render "$path" --out "$tmp/$scene.$mode.png" --width 512 --height 384 --validation \
      --json "$tmp/$scene.$mode.json" "${extra[@]}" 2>"$tmp/err"; then
      echo "FAIL: render $scene ($mode)"; cat "$tmp/err"; failures=$((failures + 1))
    fi
  done
done
[ "$failures" -eq 0 ] || exit 1
python3 - "$tmp" "$doc" <<'PY' || exit 1
import json, re, sys
tmp, doc = sys.argv[1], sys.argv[2]
table = {}
for line in open(doc, encoding="utf-8"):
    m = re.match(r"^\| `(\w+)` \| ([^|]+) \| ([^|]+) \|", line)
    if m:
        table[m.group(1)] = (m.group(2).strip(), m.group(3).strip())
def pct(f):
    return "0" if f == 0 else f"{100 * f:.3g} %"
bad = 0
for scene in ["sphere", "spheres", "teapot", "robot", "white_box"]:
    d = json.load(open(f"{tmp}/{scene}.default.json"))["display"]
    n = json.load(open(f"{tmp}/{scene}.none.json"))["display"]
    got = (pct(n["clipped_fraction"]), pct(d["clipped_fraction"]))
    print(f"{scene}: --tonemap none clips {got[0]}, the default ({d['tonemap']}, {d['exposure_ev']} EV) {got[1]}")
    if d["clipped_pixels"] != 0:
        print(f"FAIL: {scene}: the default display transform clips {d['clipped_pixels']} pixels"); bad += 1
    if n["clipped_fraction"] != d["exposed_over_1_fraction"]:
        print(f"FAIL: {scene}: none clips {n['clipped_fraction']}, the default run says {d['exposed_over_1_fraction']}")
        bad += 1
    if table.get(scene) != got:
        print(f"FAIL: {scene}: {doc} says {table.get(scene)}, measured {got}"); bad += 1
# The default is only needed if something clips without it: the white box does (issue 13).
if json.load(open(f"{tmp}/white_box.none.json"))["display"]["clipped_fraction"] <= 0:
    print("FAIL: the white box does not clip with --tonemap none; the test scene lost its point"); bad += 1
sys.exit(1 if bad else 0)
PY
echo "clipping: ok"

#!/usr/bin/env bash
# fcomb render / compare through the command line, on lavapipe with --validation: exit codes (0 ok, 2 bad input
# with a one-line message), byte-identical output of two runs, no half-written or temporary files, and the
# compare outputs (images, heatmaps, contact sheet, metrics.json that parses, blinn_phong's own metrics 0).
set -u
fcomb=$1
make_scenes=$2
assets=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect() {  # expect CODE DESCRIPTION -- ARGS...
  local want=$1 what=$2
  shift 3
  "$fcomb" "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    fail "$what: exit $got, want $want"; cat "$tmp/err"; return
  fi
  if [ "$want" -eq 2 ] && [ "$(wc -l <"$tmp/err")" -ne 1 ]; then
    fail "$what: want a one-line error, got:"; cat "$tmp/err"; return
  fi
  passes=$((passes + 1))
}

"$make_scenes" "$tmp/s" || { echo "FAIL: make_test_scenes"; exit 1; }
s=$tmp/s
small=(--width 96 --height 72 --validation)

# Renders, both formats, both containers, generated normals and default camera/light.
expect 0 "render gltf png" -- render "$s/sphere.gltf" --out "$tmp/a.png" "${small[@]}" --json "$tmp/a.json"
expect 0 "render again" -- render "$s/sphere.gltf" --out "$tmp/b.png" "${small[@]}"
cmp -s "$tmp/a.png" "$tmp/b.png" || fail "two renders differ byte for byte"
python3 -c "
import json, sys
j = json.load(open('$tmp/a.json'))
assert j['validation_messages'] == 0, j['validation_messages']
assert [p['model'] for p in j['shading']['pipelines']] == ['f_comb'], j['shading']['pipelines']
assert j['frame']['samples'] == 4 and j['frame']['width'] == 96
assert j['frame']['camera']['origin'].startswith('file camera')
assert j['timings_ms']['total'] > 0
d = j['display']
assert d['tonemap'] == 'pbr-neutral' and d['exposure_ev'] == 0 and d['exposure_scale'] == 1, d
assert d['clipped_pixels'] == 0 and d['clipped_fraction'] == 0 and d['applied_to_output'] is True, d
assert 0 <= d['exposed_over_1_fraction'] <= 1, d
" || fail "render JSON"
expect 0 "render glb exr" -- render "$s/sphere.glb" --out "$tmp/a.exr" "${small[@]}" --samples 1 --model phong --shading paper
expect 0 "exr twice" -- render "$s/sphere.glb" --out "$tmp/b.exr" "${small[@]}" --samples 1 --model phong --shading paper
cmp -s "$tmp/a.exr" "$tmp/b.exr" || fail "two EXR renders differ byte for byte"
# EXR is the linear radiance the metrics see: exposure and tone map are for PNG and the screen only.
expect 0 "exr with exposure" -- render "$s/sphere.glb" --out "$tmp/c.exr" "${small[@]}" --samples 1 --model phong --shading paper \
  --exposure 3 --tonemap none --json "$tmp/c.json"
cmp -s "$tmp/a.exr" "$tmp/c.exr" || fail "--exposure changed the EXR"
python3 -c "
import json
d = json.load(open('$tmp/c.json'))['display']
assert d['applied_to_output'] is False and d['exposure_scale'] == 8 and d['tonemap'] == 'none', d
" || fail "EXR render JSON display"
expect 0 "no normals, no light, no camera" -- render "$s/nonormals.gltf" --out "$tmp/n.png" "${small[@]}" --verbose
expect 0 "options" -- render "$s/sphere.gltf" --out "$tmp/o.png" "${small[@]}" --model f_comb_fit --shininess 40 \
  --light-dir 0,1,1 --light-intensity 2 --camera-eye 0,1,5 --camera-target 0,0,0 --fov 30 --source paper_fit

# Bad input: exit 2, one line, nothing written.
expect 2 "missing scene" -- render "$s/missing.gltf" --out "$tmp/x.png"
expect 2 "malformed JSON" -- render "$s/bad_json.gltf" --out "$tmp/x.png"
expect 2 "lines" -- render "$s/lines.gltf" --out "$tmp/x.png"
expect 2 "no POSITION" -- render "$s/no_position.gltf" --out "$tmp/x.png"
expect 2 "index past vertex count" -- render "$s/index_range.gltf" --out "$tmp/x.png"
expect 2 "accessor out of range" -- render "$s/accessor_range.gltf" --out "$tmp/x.png"
expect 2 "NaN position" -- render "$s/nan.gltf" --out "$tmp/x.png"
expect 2 "width 0" -- render "$s/sphere.gltf" --out "$tmp/x.png" --width 0
expect 2 "width too large" -- render "$s/sphere.gltf" --out "$tmp/x.png" --width 16385
expect 2 "unsupported samples" -- render "$s/sphere.gltf" --out "$tmp/x.png" --samples 3
expect 2 "bad model" -- render "$s/sphere.gltf" --out "$tmp/x.png" --model f_cube
expect 2 "bad extension" -- render "$s/sphere.gltf" --out "$tmp/x.jpg"
expect 2 "bad vector" -- render "$s/sphere.gltf" --out "$tmp/x.png" --light-dir 1,2
expect 2 "zero light" -- render "$s/sphere.gltf" --out "$tmp/x.png" --light-dir 0,0,0
expect 2 "shininess out of range" -- render "$s/sphere.gltf" --out "$tmp/x.png" --shininess 0.5
expect 2 "fit outside its range" -- render "$s/sphere.gltf" --out "$tmp/x.png" --source paper_fit --shininess 300
expect 2 "f_kub has no fit" -- render "$s/sphere.gltf" --out "$tmp/x.png" --source paper_fit --model f_kub
expect 2 "missing --out" -- render "$s/sphere.gltf"
[ ! -e "$tmp/x.png" ] || fail "a rejected render wrote an image"

# Textured materials: one pipeline for the one feature combination used, listed in the JSON; bad images exit 2 and
# name the image.
expect 0 "textured" -- render "$s/textured.gltf" --out "$tmp/t.png" "${small[@]}" --model blinn_phong --verbose \
  --json "$tmp/t.json"
grep -q "variant: blinn_phong features base_color_texture+roughness_texture+alpha_mask+metallic_texture" "$tmp/err" ||
  fail "textured: --verbose does not list the variant"
python3 -c "
import json
j = json.load(open('$tmp/t.json'))
assert j['validation_messages'] == 0
v = j['shading']['variants']
assert [x['features'] for x in v] == ['base_color_texture+roughness_texture+alpha_mask+metallic_texture'], v
assert j['shading']['mode'] == 'gltf', j['shading']['mode']
assert v[0]['culling'] == 'back' and v[0]['shader'] == 'shade_textured.frag', v
m = j['shading']['materials'][0]
assert m['textures'] == ['baseColor', 'metallicRoughness'] and m['n_per_pixel'] and m['alpha_mode'] == 'MASK', m
assert j['scene']['images'] == 2 and j['scene']['samplers'] == 1, j['scene']
" || fail "textured render JSON"
expect 0 "textured, no per-pixel form" -- render "$s/textured.gltf" --out "$tmp/t2.png" "${small[@]}" --model f_kub \
  --json "$tmp/t2.json"
grep -q "f_kub has no per-pixel form; its roughness texture is shaded with f_comb_minimax" "$tmp/err" ||
  fail "textured f_kub: no warning about the fallback"
python3 -c "
import json
m = json.load(open('$tmp/t2.json'))['shading']['materials'][0]
assert m['model'] == 'f_comb_minimax' and m['model_replaced'] == 'f_kub' and m['n_per_pixel'], m
" || fail "textured f_kub: the JSON does not say the fallback"
expect 0 "textured, factor rule" -- render "$s/textured.gltf" --out "$tmp/t3.png" "${small[@]}" --model f_kub \
  --per-pixel-fallback factor
grep -q "f_kub has no per-pixel form, so its highlight uses roughnessFactor" "$tmp/err" ||
  fail "textured f_kub, factor: no warning about the roughness texture"
expect 2 "textured, refuse rule" -- render "$s/textured.gltf" --out "$tmp/t4.png" "${small[@]}" --model f_kub \
  --per-pixel-fallback refuse
expect 2 "bad per-pixel fallback" -- render "$s/textured.gltf" --out "$tmp/t4.png" --per-pixel-fallback f_kub
expect 2 "bad shading" -- render "$s/sphere.gltf" --out "$tmp/x.png" --shading pbr
expect 2 "normalize is paper's" -- render "$s/sphere.gltf" --out "$tmp/x.png" --normalize
expect 2 "phong is not a D" -- render "$s/sphere.gltf" --out "$tmp/x.png" --model phong
expect 2 "bad view" -- render "$s/sphere.gltf" --out "$tmp/x.png" --view sideways
expect 2 "bad default lights" -- render "$s/sphere.gltf" --out "$tmp/x.png" --default-lights none
for bad in missing corrupt huge; do
  expect 2 "$bad image" -- render "$s/bad/${bad}_image.gltf" --out "$tmp/x.png"
  grep -q "image 0 '${bad}0.png'" "$tmp/err" || { fail "$bad image: the message does not name the image"; cat "$tmp/err"; }
done
[ ! -e "$tmp/x.png" ] || fail "a rejected textured render wrote an image"

# The main job's roughness sweep (tools/make_roughness_sweep.py): generated, rendered with a per-pixel n.
root=$(cd "$(dirname "$0")/../.." && pwd)
if [ -x "$root/.venv/bin/python" ] && "$root/.venv/bin/python" "$root/tools/make_roughness_sweep.py" \
  --out "$tmp/roughness_sweep.gltf" >/dev/null; then
  expect 0 "roughness sweep" -- render "$tmp/roughness_sweep.gltf" --out "$tmp/sweep.png" "${small[@]}" \
    --model f_comb_minimax_pp --json "$tmp/sweep.json"
  python3 -c "
import json
j = json.load(open('$tmp/sweep.json'))
assert j['shading']['materials'][0]['n_per_pixel'] and j['validation_messages'] == 0, j['shading']
" || fail "roughness sweep: n is not per pixel"
else
  fail "tools/make_roughness_sweep.py did not run"
fi

# compare: every file, <scene>_metrics.json parses, the reference's own metrics are 0.
expect 0 "compare" -- compare "$s/spheres.gltf" --out "$tmp/cmp" --width 160 --height 64 --validation
for m in blinn_phong f_kv f_kub f_comb; do
  [ -s "$tmp/cmp/spheres_$m.png" ] || fail "compare: no spheres_$m.png"
done
for m in f_kv f_kub f_comb; do
  [ -s "$tmp/cmp/spheres_${m}_diff.png" ] || fail "compare: no spheres_${m}_diff.png"
done
[ -s "$tmp/cmp/spheres_contact_sheet.png" ] || fail "compare: no contact sheet"
grep -q '^| f_comb |' "$tmp/out" || fail "compare: no markdown table on stdout"
python3 -c "
import json
j = json.load(open('$tmp/cmp/spheres_metrics.json'))
m = {r['model']: r for r in j['models']}
assert list(m) == ['blinn_phong', 'f_kv', 'f_kub', 'f_comb'], list(m)
r = m['blinn_phong']
assert r['max_abs'] == 0 and r['mean_abs'] == 0 and r['rmse'] == 0 and r['psnr_db'] is None, r
assert m['f_kv']['max_abs'] > m['f_comb']['max_abs'] > 0, (m['f_kv']['max_abs'], m['f_comb']['max_abs'])
assert m['f_comb']['n'] == [5.0, 36.0, 80.0, 256.0], m['f_comb']['n']
assert j['validation_messages'] == 0
assert sorted(j['pipelines']) == sorted(m), j['pipelines']
assert j['display']['tonemap'] == 'pbr-neutral' and j['display']['exposure_ev'] == 0, j['display']
assert all(r['clipped_fraction'] == 0 and 0 <= r['exposed_over_1_fraction'] <= 1 for r in m.values()), m
" || fail "compare spheres_metrics.json"
expect 0 "compare without the reference listed" -- compare "$s/sphere.gltf" --out "$tmp/cmp2" --models f_comb,schlick \
  --width 64 --height 64 --source paper_fit
[ -s "$tmp/cmp2/sphere_blinn_phong.png" ] || fail "compare must render the reference"
expect 2 "compare bad model" -- compare "$s/sphere.gltf" --out "$tmp/cmp3" --models f_comb,nope
expect 2 "compare malformed" -- compare "$s/lines.gltf" --out "$tmp/cmp3"
[ ! -e "$tmp/cmp3" ] || fail "a rejected compare wrote output"

# The project's own scenes, once they exist (assets/ is generated by tools/make_*.py).
for scene in sphere spheres teapot robot; do
  [ -n "$assets" ] && [ -f "$assets/$scene.gltf" ] || continue
  expect 0 "asset $scene" -- render "$assets/$scene.gltf" --out "$tmp/assets/$scene.png" --width 128 --height 96 --validation
done
if [ -n "$assets" ] && [ -f "$assets/teapot.gltf" ]; then
  expect 0 "compare teapot" -- compare "$assets/teapot.gltf" --out "$tmp/teapot" --width 128 --height 96 --validation
fi

if find "$tmp" -name '*.tmp*' | grep -q .; then fail "temporary files left"; fi
echo "render_cli: $passes passed, $failures failed"
[ "$failures" -eq 0 ]

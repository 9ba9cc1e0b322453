#!/usr/bin/env bash
# The main job on the bundled scenes: build fcomb, reproduce the paper's analysis and figures (Figs. 1-7), and
# render the paper's Fig. 8 set (Teapot and Robot with F_B, F_KV, F_KUB, F_COMB) with heatmaps and metrics, then
# fcomb's own and the surveyed physically based models beside F_COMB and exact Blinn-Phong on the Teapot.
# Output: out/analyze/ (tables, CSV, JSON, figures/), out/fig8/ and out/beyond/ (images, contact sheets, heatmaps,
# metrics), out/sweep/ (the generated roughness-sweep plane: per-pixel n from a texture).
set -euo pipefail
cd "$(dirname "$0")/.."
echo "main job: building" >&2
cmake --preset default >/dev/null
cmake --build --preset default
echo "main job: [1/5] the paper's error analysis" >&2
build/fcomb analyze --out out/analyze
echo "main job: [2/5] Figs. 1-7" >&2
.venv/bin/python tools/plot_figures.py out/analyze
echo "main job: [3/5] Fig. 8 (Teapot, Robot) and beyond the paper (Teapot), tools/render_metrics.sh" >&2
tools/render_metrics.sh build/fcomb out
echo "main job: [4/5] roughness sweep: n per pixel from a texture, 5 .. 10000, exact and per-pixel F_COMB" >&2
mkdir -p out/sweep
.venv/bin/python tools/make_roughness_sweep.py --out out/sweep/roughness_sweep.gltf
build/fcomb compare out/sweep/roughness_sweep.gltf --shading paper --out out/sweep \
  --models blinn_phong,f_comb_fit,f_comb_minimax_pp,f_comb_minimax
echo "main job: [5/5] the shared Khronos sample assets with the default glTF shading, beside their screenshots" >&2
gallery_rc=0
.venv/bin/python tools/khronos_gallery.py build/fcomb out/gallery || gallery_rc=$?
[ "$gallery_rc" -eq 0 ] || [ "$gallery_rc" -eq 77 ] || exit "$gallery_rc"
echo "main job: done: out/analyze/ (figures in out/analyze/figures/), out/fig8/, out/beyond/, out/sweep/, out/gallery/" >&2

#!/usr/bin/env bash
# The main job on the bundled scenes: build fcomb, reproduce the paper's analysis and figures (Figs. 1-7), and
# render the paper's Fig. 8 set (Teapot and Robot with F_B, F_KV, F_KUB, F_COMB) with heatmaps and metrics.
# Output: out/analyze/ (tables, CSV, JSON, figures/) and out/fig8/ (images, contact sheets, heatmaps, metrics).
set -euo pipefail
cd "$(dirname "$0")/.."
echo "main job: building" >&2
cmake --preset default >/dev/null
cmake --build --preset default
echo "main job: [1/4] the paper's error analysis" >&2
build/fcomb analyze --out out/analyze
echo "main job: [2/4] Figs. 1-7" >&2
.venv/bin/python tools/plot_figures.py out/analyze
for scene in teapot robot; do
  echo "main job: [$([ $scene = teapot ] && echo 3 || echo 4)/4] Fig. 8, $scene" >&2
  build/fcomb compare "assets/$scene.gltf" --out out/fig8 --models blinn_phong,f_kv,f_kub,f_comb
done
echo "main job: done: out/analyze/ (figures in out/analyze/figures/), out/fig8/" >&2

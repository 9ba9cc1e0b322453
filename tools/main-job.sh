#!/usr/bin/env bash
# The main job on the bundled default: build fcomb, reproduce the paper's analysis, draw its figures.
# Output: out/analyze/ (analyze.md, CSV, JSON) and out/analyze/figures/*.png.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default >/dev/null
cmake --build --preset default
build/fcomb analyze --out out/analyze
.venv/bin/python tools/plot_figures.py out/analyze
echo "main job: results in out/analyze/ (figures in out/analyze/figures/)"

#!/usr/bin/env bash
# The main job, end to end on its default case: installs what is missing, builds, then
#   1. clumped_mill (paper Scene 1): where and how fast 50 ribbons first hit (impacts.csv,
#      summary.json, Fig. 9/10 plots);
#   2. predict: the paper's prediction pipeline (Fig. 3) fed with that simulated impact stage
#      and the paper's published shear-stage data (Tables 8, 9): residence time (Fig. 19).
# Outputs go to out/main/. Extra arguments go to clumped_mill (e.g. --set mill.speed_rpm=65).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
out=out/main
./build/bin/clumped_mill --out "$out/clumped_mill" --quiet --set render.plots=true "$@"
./build/bin/predict --from-paper --impact-summary "$out/clumped_mill/summary.json" \
  --out "$out/predict"
/usr/bin/python3 render/plot_predict.py "$out/predict"
echo "main: outputs in $out/ (plots: $out/clumped_mill/plots/, $out/predict/*.png)"

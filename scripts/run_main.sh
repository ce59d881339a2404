#!/usr/bin/env bash
# The main job, end to end on its default case: installs what is missing, builds, then
#   1. clumped_mill (paper Scene 1): where and how fast 50 ribbons first hit (impacts.csv,
#      summary.json, Fig. 9/10 plots);
#   2. predict: the paper's prediction pipeline (Fig. 3) on the paper's published stage data
#      (shearable fractions, Tables 8, 9): residence time (Fig. 19). The simulated impact stage
#      is reported beside it; the residence time does not depend on it yet (table printed at
#      the end, and in the README).
# Outputs go to out/main/. Extra arguments go to clumped_mill (e.g. --set mill.speed_rpm=65).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
out=out/main
# --force: the main job owns out/main and replaces its previous outputs.
./build/bin/clumped_mill --force --out "$out/clumped_mill" --quiet --set render.plots=true "$@"
./build/bin/predict --from-paper --impact-summary "$out/clumped_mill/summary.json" \
  --force --out "$out/predict"
/usr/bin/python3 render/plot_predict.py "$out/predict"
cat <<'TABLE'
main: where each stage's numbers came from (paper Fig. 3)
  1. clumped mill: impact split and speeds   SIMULATED (clumped_mill, above)
  2. drop test: impact fragments             paper: shearable fractions 55 % A, 39 % B
  3. bonded mill: t_shear, stress, strain    paper: Table 8
  4. shear cell and sieving                  paper: Table 9
  5. residence time (Eqs 5-7)                computed from 2-4; does NOT depend on stage 1 yet
  6. product size distribution               not produced (the paper gives it only as figures)
TABLE
echo "main: outputs in $out/ (plots: $out/clumped_mill/plots/, $out/predict/*.png)"

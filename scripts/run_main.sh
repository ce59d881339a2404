#!/usr/bin/env bash
# The main job, end to end on its default case (formula A, 50 mm ribbons, 50 rpm): installs
# what is missing, builds, then `predict --simulate`, which makes every stage of the paper's
# Fig. 3 with the scenes, on the chain's reduced defaults (README.md, "The main job"):
#   1. clumped_mill: where and how fast 50 ribbons first hit (split and mean speeds);
#   2. drop_test at those two speeds: the impact fragments;
#   3. bonded_mill: the stress, strain and t_shear of a shearing event;
#   4. shear_cell: a layer of impact fragments sheared at that stress and strain, sieved at
#      3.35 mm between events;
#   5. the residence time (Eqs 5-7) and 6. the product PSD, computed from 1-4.
# Then the paper's own prediction of the same condition (Tables 8, 9) for comparison, and
# the plots. Stages already in out/main from an earlier run of the same configuration are
# reused; extra arguments go to predict (e.g. --rerun, --mill-ribbons 8, --speed-rpm 65).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
out=out/main
# The main job owns out/main: a folder left by an older layout (no chain in it) is replaced.
if [ -d "$out" ] && [ ! -e "$out/chain_stages.csv" ]; then rm -rf "$out"; fi
./build/bin/predict --simulate --stage-set clumped_mill:render.plots=true --out "$out" "$@"
./build/bin/predict --from-paper --quiet --force --out "$out/paper"
/usr/bin/python3 render/plot_predict.py "$out" --paper "$out/paper" >/dev/null
cat <<'TABLE'
main: where each stage's numbers came from (paper Fig. 3)
  1. clumped mill: impact split and speeds   SIMULATED (clumped_mill)
  2. drop test: impact fragments             SIMULATED (drop_test at the clumped mill's speeds)
  3. bonded mill: t_shear, stress, strain    SIMULATED (bonded_mill, reduced: 2 ribbons, 2 s)
  4. shear cell and sieving                  SIMULATED (shear_cell at the bonded mill's stress and strain)
  5. residence time (Eqs 5-7)                computed from 1-4
  6. product size distribution               counted DEM fragments only: no fines model ships,
                                             so nothing finer than one sphere (1.8 mm for A)
  "paper" beside each row: the same pipeline on the paper's Tables 8, 9 (out/main/paper)
TABLE
echo "main: outputs in $out/ (residence_time.png, psd.png, stages/*/; clumped mill plots in $out/stages/clumped_mill/plots/)"

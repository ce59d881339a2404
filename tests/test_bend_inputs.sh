#!/usr/bin/env bash
# bend_test, calibrate and clumped_mill as a user meets them at the edges of their keys: sizes
# past 2^31 spheres refused by the size limit (in every scene sharing the ribbon code), geometry
# refused up front naming both keys, validation that builds nothing (--print-config of a wide
# ribbon), a bend test without a break reported as such, and calibrate's outputs: the
# calibrated keys only, an outside-tolerance result marked so, no trial chosen when interrupted.
# Usage: test_bend_inputs.sh BIN_DIR SOURCE_DIR
bin=$1 src=$2
source "$src/tests/shell_test_lib.sh"

# refused NAME TEXT... -- command...: exit 2, each TEXT in the message, no output folder.
refused() {
  local name=$1
  shift
  local texts=()
  while [ "$1" != "--" ]; do
    texts+=("$1")
    shift
  done
  shift
  "$@" --out "$tmp/out_$name" >"$tmp/$name.log" 2>&1
  local rc=$?
  [ $rc -eq 2 ] || no "$name: exit $rc, expected 2: $(tail -c 400 "$tmp/$name.log")"
  for t in "${texts[@]}"; do
    grep -qF -- "$t" "$tmp/$name.log" || no "$name: message lacks '$t': $(tail -c 400 "$tmp/$name.log")"
  done
  [ -e "$tmp/out_$name" ] && no "$name: output folder was created"
}

# Item 14: in-range sizes past 2^31 spheres are refused by the size limit, not by bad_alloc.
huge="--set ribbon.width=1 --set ribbon.sphere_radius=1e-5"
for exe in bend_test drop_test bonded_mill calibrate; do
  refused "huge_$exe" "limits.max_spheres" -- "$bin/$exe" --set ribbon.length=1 $huge --print-config
done
refused huge_clumped_mill "limits.max_spheres" -- "$bin/clumped_mill" --set ribbon.length=0.93 $huge \
  --print-config

# Item 15: calibration.rows past the ribbon's rows, named with the ribbon's width.
for rows in 12 600 1000; do
  refused "rows_$rows" "calibration.rows" "ribbon.width" "to 11" -- "$bin/calibrate" \
    --set calibration.rows=$rows --print-config
done

# Item 18: validation builds nothing, so --print-config of a 1 m wide ribbon is quick (it built
# the world and the bonds: over 120 s).
start=$(date +%s)
timeout 60 "$bin/bend_test" --set ribbon.width=1 --print-config >/dev/null 2>"$tmp/wide.log"
rc=$?
[ $rc -eq 0 ] || no "bend_test --print-config of a 1 m ribbon: exit $rc: $(cat "$tmp/wide.log")"
[ $(($(date +%s) - start)) -le 20 ] || no "bend_test --print-config of a 1 m ribbon took over 20 s"

# ... and a ribbon past the bend test's broadphase (16384 bodies) is refused, not crashed or
# left to exhaust the memory.
refused bend_bodies "ribbon.length" "ribbon.width" "16376" -- "$bin/bend_test" --set ribbon.width=1 \
  --set ribbon.length=0.06 --print-config

# Item 20: in-range values that cannot work are refused naming the keys, never with an internal
# message.
refused clump_narrow "ribbon.width" "ribbon.sphere_radius" -- "$bin/clumped_mill" --set ribbon.width=1e-4 \
  --print-config
grep -q ClumpTemplate "$tmp/clump_narrow.log" && no "clump_narrow: internal message"
refused clump_wide "ribbon.width" "feeder.orientation" "opening" -- "$bin/clumped_mill" \
  --set ribbon.width=0.5 --print-config
refused clump_direction "mill.direction" -- "$bin/clumped_mill" --set mill.direction=0 --print-config
refused bend_narrow "ribbon.width" "ribbon.sphere_radius" -- "$bin/bend_test" --set ribbon.width=1e-4 \
  --print-config
refused bend_short "ribbon.length" "support.span" -- "$bin/bend_test" --set ribbon.length=0.02 \
  --print-config
refused bend_substeps "bond.substeps" "bond.backend" -- "$bin/bend_test" --set bond.backend=constraint \
  --set bond.substeps=2 --print-config
"$bin/clumped_mill" --print-config 2>&1 | grep "bar_trough_gap" | grep -q "bonded mill needs it above 0" \
  || no "mill.bar_trough_gap: the printed range does not say the bonded mill needs a gap"
# The bonded mill's printed range is the one it accepts: from 10 um, and 0 refused by range.
"$bin/bonded_mill" --print-config 2>&1 | grep "bar_trough_gap" | grep -qF "[1e-05, 0.05]" \
  || no "bonded_mill: mill.bar_trough_gap's printed range is not [1e-05, 0.05]"
# The bend test's time-step factor stops where the other bonded scenes' does (0.40 = the
# bonds' limit 0.60 over the margin 1.5).
refused bend_factor "solver.time_step_factor" "0.4" -- "$bin/bend_test" \
  --set solver.time_step_factor=0.5 --print-config
refused mill_gap0 "mill.bar_trough_gap" "1e-05" -- "$bin/bonded_mill" --set mill.bar_trough_gap=0 \
  --print-config
refused mill_narrow "ribbon.width" "ribbon.sphere_radius" -- "$bin/bonded_mill" \
  --set ribbon.width=1e-4 --print-config

# Item 24: impossible bend-test geometry refused up front with both keys named...
refused blade_wide "blade.thickness" "support.span" -- "$bin/bend_test" --set blade.thickness=0.03 \
  --print-config
refused supports_overlap "support.radius" "support.span" -- "$bin/bend_test" --set support.radius=0.02 \
  --print-config
# ... and a wide ribbon (0.5 m, 278 rows) is not taken for an unstable one: it runs.
"$bin/bend_test" --set ribbon.width=0.5 --set ribbon.length=28.8e-3 --set run.max_displacement=2e-5 \
  --set render.enabled=false --out "$tmp/wide" --quiet >/dev/null 2>"$tmp/wide_run.log"
rc=$?
[ $rc -eq 0 ] || no "0.5 m wide bend test: exit $rc: $(cat "$tmp/wide_run.log")"

# Item 8: no break within the blade's travel: peak and break null, and the status says why.
"$bin/bend_test" --set ribbon.width=1.8e-3 --set run.max_displacement=0.3e-3 \
  --set render.enabled=false --out "$tmp/nobreak" --quiet >/dev/null 2>&1 \
  || no "bend test without a break: exit $?"
for key in peak_force_N displacement_at_peak_m first_break_displacement_m; do
  [ "$(json "$tmp/nobreak/summary.json" "['$key']")" = None ] \
    || no "no break: $key is $(json "$tmp/nobreak/summary.json" "['$key']"), not null"
done
json "$tmp/nobreak/summary.json" "['status_message']" | grep -q "no bond broke within the blade's travel" \
  || no "no break: status_message: $(json "$tmp/nobreak/summary.json" "['status_message']")"

# Item 6: calibrated_bond.yaml carries the calibrated modulus and strengths only, so the drop
# test including it keeps its own 0.2 strength scatter.
"$bin/calibrate" --set calibration.rows=1 --out "$tmp/cal" --quiet >/dev/null 2>"$tmp/cal.log" \
  || no "calibrate one row: exit $?: $(cat "$tmp/cal.log")"
for key in youngs_modulus tensile_strength shear_strength compressive_strength; do
  grep -q "^  $key: " "$tmp/cal/calibrated_bond.yaml" || no "calibrated_bond.yaml lacks $key"
done
for key in strength_cov poisson_ratio radius_multiplier; do
  grep -q "^  $key: " "$tmp/cal/calibrated_bond.yaml" && no "calibrated_bond.yaml sets bond.$key"
done
"$bin/drop_test" --config "$tmp/cal/calibrated_bond.yaml" --print-config 2>/dev/null \
  | grep -q "^  strength_cov: 0.2 " || no "drop_test with calibrated_bond.yaml lost its strength_cov 0.2"
[ "$(json "$tmp/cal/summary.json" "['status']")" = finished ] || no "calibrate within tolerance: status"

# Item 7: outside tolerance: exit 4, its own status, and the file says so and by how much.
"$bin/calibrate" --set calibration.rows=1 --set calibration.target_force=1 \
  --set calibration.max_trials=1 --set calibration.tolerance=0.05 --out "$tmp/calo" --quiet \
  >/dev/null 2>"$tmp/calo.log"
rc=$?
[ $rc -eq 4 ] || no "calibrate outside tolerance: exit $rc, expected 4"
[ "$(json "$tmp/calo/summary.json" "['status']")" = finished_outside_tolerance ] \
  || no "calibrate outside tolerance: status $(json "$tmp/calo/summary.json" "['status']")"
head -n 1 "$tmp/calo/calibrated_bond.yaml" | grep -q "^# OUTSIDE TOLERANCE" \
  || no "calibrated_bond.yaml outside tolerance: header $(head -n 1 "$tmp/calo/calibrated_bond.yaml")"
head -n 1 "$tmp/calo/calibrated_bond.yaml" | grep -qE "\+[0-9.]+ % off the target" \
  || no "calibrated_bond.yaml outside tolerance: header does not say by how much"

# Item 25: an interrupted calibrate marks no trial chosen; a finished clumped_mill says why.
interrupt_after 5 INT "$tmp/cali.log" "$bin/calibrate" --set calibration.rows=2 \
  --set calibration.modulus_count=3 --set calibration.replicates=3 --set blade.speed=0.05 \
  --set bond.backend=constraint --set contact.model=rigid --out "$tmp/cali"
[ $rc -eq 130 ] || no "calibrate Ctrl-C: exit $rc, expected 130"
/usr/bin/python3 - "$tmp/cali/trials.csv" "$tmp/cali/summary.json" <<'PY' || no "interrupted calibrate chose a trial"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert all(r["chosen"] == "0" for r in rows), rows
assert "chosen" not in json.load(open(sys.argv[2]))
PY
"$bin/clumped_mill" --set run.mode=kinematic --set feeder.ribbon_count=5 --out "$tmp/clump" --quiet \
  >/dev/null || no "clumped_mill kinematic run"
[ "$(json "$tmp/clump/summary.json" "['status']")" = finished ] || no "clumped_mill: status"
json "$tmp/clump/summary.json" "['status_message']" >/dev/null 2>&1 \
  || no "finished clumped_mill summary has no status_message"

[ $fail -eq 0 ] && echo "all bend-input checks passed"
exit $fail

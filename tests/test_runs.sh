#!/usr/bin/env bash
# Runs that never lie, as a user meets them: the exit-code rule of every executable, the
# output-folder rule (refuse a used folder unless --force, which clears what the scene
# writes), one run id for config.yaml and summary.json, the size limit, misses made visible,
# and Ctrl-C in kinematic mode and in calibrate.
# Usage: test_runs.sh BIN_DIR SOURCE_DIR
bin=$1 src=$2
source "$src/tests/shell_test_lib.sh"

# Exit codes: bad command-line syntax is bad input (2) for every executable, --help is 0.
for exe in clumped_mill bend_test calibrate predict fit_fines campaign; do
  "$bin/$exe" --no-such-option >"$tmp/syntax.log" 2>&1
  rc=$?
  [ $rc -eq 2 ] || no "$exe --no-such-option: exit $rc, expected 2"
  grep -q "$exe: error:" "$tmp/syntax.log" || no "$exe: no '$exe: error:' message"
  "$bin/$exe" --help >/dev/null 2>&1 || no "$exe --help: exit $?"
done
"$bin/predict" --from-paper --annulus-width notanumber --out "$tmp/p0" >/dev/null 2>&1
[ $? -eq 2 ] || no "predict: a non-number option value is not exit 2"

# The output folder: a used one is refused and left intact; --force clears what the scene
# writes (stale frames too) and keeps what is not the scene's.
k="--set run.mode=kinematic --set feeder.ribbon_count=5 --quiet"
"$bin/clumped_mill" $k --seed 1 --out "$tmp/a" >/dev/null || no "first run"
cp "$tmp/a/summary.json" "$tmp/a_summary_first.json"
"$bin/clumped_mill" $k --seed 2 --out "$tmp/a" >/dev/null 2>"$tmp/reuse.log"
[ $? -eq 2 ] || no "reused --out: not refused with exit 2"
grep -q "is not empty.*--force" "$tmp/reuse.log" || no "reused --out: message: $(cat "$tmp/reuse.log")"
cmp -s "$tmp/a/summary.json" "$tmp/a_summary_first.json" || no "refused run touched the old summary"
mkdir -p "$tmp/a/frames/end" && touch "$tmp/a/frames/end/000000.png" "$tmp/a/my_notes.txt"
"$bin/clumped_mill" $k --seed 2 --out "$tmp/a" --force >/dev/null || no "--force run"
[ -e "$tmp/a/frames" ] && no "--force left stale frames"
[ -e "$tmp/a/my_notes.txt" ] || no "--force deleted a file the scene does not write"
[ "$(json "$tmp/a/summary.json" '["seed"]')" = 2 ] || no "--force run: summary is not seed 2"
# config.yaml and summary.json carry one run id.
id=$(sed -n 's/^# run_id: //p' "$tmp/a/config.yaml")
[ -n "$id" ] || no "config.yaml has no run_id line"
[ "$(json "$tmp/a/summary.json" '["run_id"]')" = "$id" ] || no "summary run_id differs from config"
# A summary beside another run's config (what a killed rerun used to leave) is refused.
cp "$tmp/a_summary_first.json" "$tmp/a/summary.json"
"$bin/predict" --from-paper --impact-summary "$tmp/a/summary.json" --out "$tmp/p1" --quiet \
  2>"$tmp/mixed.log"
[ $? -eq 2 ] || no "predict took a summary of another run"
grep -q "differs from" "$tmp/mixed.log" || no "mixed run message: $(cat "$tmp/mixed.log")"
[ -e "$tmp/p1" ] && no "predict wrote an output folder for refused input"
# predict follows the same rule; --force removes its stale psd.csv.
"$bin/predict" --from-paper --out "$tmp/p2" --quiet || no "predict run"
touch "$tmp/p2/psd.csv"
"$bin/predict" --from-paper --out "$tmp/p2" --quiet 2>/dev/null
[ $? -eq 2 ] || no "predict: reused --out not refused"
"$bin/predict" --from-paper --out "$tmp/p2" --quiet --force || no "predict --force"
[ -e "$tmp/p2/psd.csv" ] && no "predict --force left a stale psd.csv"

# fit_fines follows the same rule.
printf 'normal_stress_Pa,strain,events,fines_pct\n1000,10,1,1\n2000,10,1,2\n1000,20,1,1.5\n4000,40,2,9\n' \
  >"$tmp/fines.csv"
"$bin/fit_fines" --data "$tmp/fines.csv" --fines-size 250e-6 --out "$tmp/f" >/dev/null || no "fit_fines run"
"$bin/fit_fines" --data "$tmp/fines.csv" --fines-size 250e-6 --out "$tmp/f" >/dev/null 2>&1
[ $? -eq 2 ] || no "fit_fines: reused --out not refused"
"$bin/fit_fines" --data "$tmp/fines.csv" --fines-size 250e-6 --out "$tmp/f" --force >/dev/null \
  || no "fit_fines --force"

# Size: 2.5 M spheres are refused at once (even for --print-config), naming the limit key.
start=$(date +%s)
"$bin/bend_test" --set ribbon.sphere_radius=1e-5 --print-config >/dev/null 2>"$tmp/big.log"
[ $? -eq 2 ] || no "enormous bend test: not refused with exit 2"
grep -q "limits.max_spheres = 200000" "$tmp/big.log" || no "size message: $(cat "$tmp/big.log")"
[ $(($(date +%s) - start)) -le 3 ] || no "the size refusal took over 3 s"
"$bin/clumped_mill" --set run.mode=kept --set feeder.ribbon_count=1000 --out "$tmp/big" 2>/dev/null
[ $? -eq 2 ] || no "1000 kept ribbons (392 000 spheres): not refused"

# Misses: a run where most ribbons never hit says so in its status, on stderr and by exit 4.
"$bin/clumped_mill" --set run.follow_time=0.01 --out "$tmp/miss" --quiet >/dev/null 2>"$tmp/miss.log"
[ $? -eq 4 ] || no "misses: exit is not 4"
[ "$(json "$tmp/miss/summary.json" '["status"]')" = finished_with_misses ] || no "misses: status"
grep -q "had no contact within run.follow_time" "$tmp/miss.log" || no "misses: nothing on stderr"
[ "$(json "$tmp/miss/summary.json" '["mean_bottom_speed_m_s"]')" = None ] || no "empty zone speed not null"

# Kinematic mode: progress on stderr, and Ctrl-C stops it with status interrupted and exit 130.
interrupt_after 3 INT "$tmp/kin.log" "$bin/clumped_mill" --set run.mode=kinematic \
  --set feeder.ribbon_count=100000 --set feeder.interval=0.05 --out "$tmp/kin"
[ $rc -eq 130 ] || no "kinematic Ctrl-C: exit $rc, expected 130"
[ "$(json "$tmp/kin/summary.json" '["status"]')" = interrupted ] || no "kinematic Ctrl-C: status"
rows=$(($(wc -l <"$tmp/kin/impacts.csv") - 1))
[ "$rows" -gt 0 ] && [ "$rows" -lt 100000 ] || no "kinematic Ctrl-C: $rows impacts written"
grep -q "^\[clumped_mill\] t = " "$tmp/kin.log" || no "kinematic mode printed no progress"

# calibrate: Ctrl-C stops the search; only whole trials are written, no bond is chosen.
# The constraint bonds (under rigid contacts, which they need) keep this search slow enough
# (~10 s) for the signal to land mid-search; with the default kernel bonds it can finish within
# the 3 s.
interrupt_after 3 INT "$tmp/cal.log" "$bin/calibrate" --set calibration.rows=2 \
  --set calibration.modulus_count=3 --set calibration.replicates=3 --set blade.speed=0.05 \
  --set bond.backend=constraint --set contact.model=rigid --out "$tmp/cal"
[ $rc -eq 130 ] || no "calibrate Ctrl-C: exit $rc, expected 130"
[ "$(json "$tmp/cal/summary.json" '["status"]')" = interrupted ] || no "calibrate Ctrl-C: status"
[ -e "$tmp/cal/calibrated_bond.yaml" ] && no "calibrate Ctrl-C: wrote calibrated_bond.yaml"
# Every recorded trial is a whole bend test: a peak near the 2.85 N target, never 0 or partial.
/usr/bin/python3 - "$tmp/cal/trials.csv" <<'PY' || no "calibrate Ctrl-C: a cut-short trial was recorded"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) < 5, rows
assert all(2.0 < float(r["peak_force_N"]) < 4.0 for r in rows), rows
PY

# An unstable bend test stops calibrate with status unstable and exit 3, not an abort (1).
"$bin/calibrate" --set calibration.rows=1 --set solver.time_step=1e-4 --out "$tmp/calu" --quiet \
  >/dev/null 2>&1
rc=$?
[ $rc -eq 3 ] || no "unstable calibrate: exit $rc, expected 3"
[ "$(json "$tmp/calu/summary.json" '["status"]')" = unstable ] || no "unstable calibrate: status"
[ -e "$tmp/calu/calibrated_bond.yaml" ] && no "unstable calibrate: wrote calibrated_bond.yaml"

[ $fail -eq 0 ] && echo "all run checks passed"
exit $fail

#!/usr/bin/env bash
# The run plumbing against a hostile user: --force deletes only what this executable wrote and
# refuses another executable's run, racing runs into one folder (one wins), keys given twice,
# YAML errors with their line, several --config files, signals (SIGPIPE, SIGHUP, an early
# SIGTERM), negative seeds, and campaign's seed key, progress, hints and tables.
# Usage: test_plumbing.sh BIN_DIR SOURCE_DIR
bin=$1 src=$2
source "$src/tests/shell_test_lib.sh"
k="--set run.mode=kinematic --set feeder.ribbon_count=3 --quiet"
lock=.ribbonmill.lock
# Processes still running with an --out under $1 (started by this test): their pids.
pids_under() { pgrep -f -- "--out $1/" || true; }

# --- --force deletes only this executable's own files and temporaries ---------------------
"$bin/clumped_mill" $k --out "$tmp/f" >/dev/null || no "force: first run"
touch "$tmp/f/my.tmp.notes" "$tmp/f/results.tmp.1" "$tmp/f/impacts.csv.tmp.999"
"$bin/clumped_mill" $k --seed 2 --out "$tmp/f" --force >/dev/null || no "force: --force run"
[ -e "$tmp/f/my.tmp.notes" ] || no "--force deleted my.tmp.notes"
[ -e "$tmp/f/results.tmp.1" ] || no "--force deleted results.tmp.1"
[ -e "$tmp/f/impacts.csv.tmp.999" ] && no "--force left its own temporary impacts.csv.tmp.999"
# Another executable's run in the folder is refused, and left whole.
cp "$tmp/f/config.yaml" "$tmp/f_config.yaml"
timeout 20 "$bin/drop_test" --out "$tmp/f" --force --quiet >/dev/null 2>"$tmp/foreign.log"
rc=$?
[ $rc -eq 2 ] || no "drop_test --force on a clumped_mill run: exit $rc, expected 2"
grep -q "clumped_mill" "$tmp/foreign.log" || no "foreign run: message does not name the writer: $(cat "$tmp/foreign.log")"
cmp -s "$tmp/f/config.yaml" "$tmp/f_config.yaml" && [ -e "$tmp/f/summary.json" ] \
  || no "a refused --force touched the other executable's run"
timeout 20 "$bin/predict" --from-paper --out "$tmp/f" --force --quiet >/dev/null 2>"$tmp/foreign2.log"
rc=$?
[ $rc -eq 2 ] || no "predict --force on a clumped_mill run: exit $rc, expected 2"
timeout 20 "$bin/campaign" $k --out "$tmp/f" --force >/dev/null 2>"$tmp/foreign3.log"
rc=$?
[ $rc -eq 2 ] || no "campaign --force on a clumped_mill run: exit $rc, expected 2"
[ -e "$tmp/f/summary.json" ] || no "campaign --force deleted a scene's summary.json"
# A summary.json of another executable (no config.yaml beside it) is refused too.
mkdir -p "$tmp/f2" && echo '{"status": "finished", "executable": "bend_test"}' >"$tmp/f2/summary.json"
timeout 20 "$bin/clumped_mill" $k --out "$tmp/f2" --force >/dev/null 2>"$tmp/foreign4.log"
rc=$?
[ $rc -eq 2 ] && grep -q bend_test "$tmp/foreign4.log" || no "summary.json of bend_test: exit $rc: $(cat "$tmp/foreign4.log")"
# A config.yaml this executable did not write (a user's own) is not deleted by --force.
mkdir -p "$tmp/f3" && printf 'mill:\n  speed_rpm: 50\n' >"$tmp/f3/config.yaml"
timeout 20 "$bin/clumped_mill" $k --out "$tmp/f3" --force >/dev/null 2>"$tmp/foreign5.log"
rc=$?
[ $rc -eq 2 ] && grep -q "speed_rpm: 50" "$tmp/f3/config.yaml" || no "a user's config.yaml: exit $rc"

# --- Runs racing into one folder -----------------------------------------------------------
# race NAME FORCE: three runs (seeds 1-3) at once into $tmp/NAME. Into a new folder (FORCE
# "") exactly one wins and the others exit 2. With --force a run that starts after the winner
# has ended may replace it (what --force is for), so each exits 0 or 2; either way the folder
# holds one whole run: config, summary and CSV of one run id and seed, and no lock.
race() {
  local d=$tmp/$1 force=$2 pids=() rcs=() s
  for s in 1 2 3; do
    "$bin/clumped_mill" $k --seed $s --out "$d" $force >/dev/null 2>"$tmp/$1_$s.log" &
    pids+=($!)
  done
  for s in 0 1 2; do
    wait ${pids[$s]}
    rcs+=($?)
  done
  local sorted
  sorted=$(printf '%s\n' "${rcs[@]}" | sort | tr '\n' ' ')
  if [ -z "$force" ] && [ "$sorted" != "0 2 2 " ]; then
    no "race $1: exits ${rcs[*]}, expected one 0 and two 2"
  fi
  if [ -n "$force" ] && ! [[ "$sorted" =~ ^0\ [02]\ [02]\ $ ]]; then
    no "race $1: exits ${rcs[*]}, expected 0 or 2 each and one 0 at least"
  fi
  seed=$(sed -n 's/^  seed: \([0-9]*\).*/\1/p' "$d/config.yaml")
  [ "$(json "$d/summary.json" '["seed"]')" = "$seed" ] || no "race $1: config seed $seed, summary another"
  id=$(sed -n 's/^# run_id: //p' "$d/config.yaml")
  [ "$(json "$d/summary.json" '["run_id"]')" = "$id" ] || no "race $1: run ids differ"
  [ "$(ls -A "$d")" = "$(printf 'config.yaml\nimpacts.csv\nsummary.json')" ] || no "race $1: files: $(ls -A "$d")"
}
for i in $(seq 10); do race "race$i" ""; done
# With --force into a used folder (clearing it takes a while, so the runs overlap).
for i in $(seq 3); do
  mkdir -p "$tmp/frace$i/frames"
  (cd "$tmp/frace$i/frames" && seq 3000 | xargs touch)
  race "frace$i" --force
done
# A lock held by a running process refuses the folder; a stale one (its holder died) does not.
mkdir -p "$tmp/held"
(flock -x 9 && echo "$BASHPID clumped_mill" >&9 && sleep 30) 9>"$tmp/held/$lock" &
holder=$!
sleep 0.3
"$bin/clumped_mill" $k --out "$tmp/held" --force >/dev/null 2>"$tmp/held.log"
rc=$?
[ $rc -eq 2 ] && grep -q "in use" "$tmp/held.log" || no "a held lock: exit $rc: $(cat "$tmp/held.log")"
kill $holder 2>/dev/null
wait $holder 2>/dev/null
mkdir -p "$tmp/stale" && echo "999999 clumped_mill" >"$tmp/stale/$lock"
"$bin/clumped_mill" $k --out "$tmp/stale" >/dev/null 2>"$tmp/stale.log" \
  || no "a stale lock in an otherwise empty folder: $(cat "$tmp/stale.log")"
[ -e "$tmp/stale/$lock" ] && no "the stale lock was left"

# --- A key given twice in one place is refused, naming both places ------------------------
expect2() {  # name, text that must be in the message, command...
  local name=$1 text=$2
  shift 2
  "$@" >"$tmp/$name.out" 2>"$tmp/$name.log"
  local rc=$?
  [ $rc -eq 2 ] || no "$name: exit $rc, expected 2"
  grep -qF -- "$text" "$tmp/$name.log" || no "$name: message lacks '$text': $(head -c 400 "$tmp/$name.log")"
}
printf 'mill:\n  speed_rpm: 50\nmill.speed_rpm: 60\n' >"$tmp/dotted.yaml"
expect2 dotted "line 3" "$bin/clumped_mill" --config "$tmp/dotted.yaml" --print-config
grep -q "line 2" "$tmp/dotted.log" || no "dotted twice: first place not named: $(cat "$tmp/dotted.log")"
printf 'mill:\n  speed_rpm: 50\n---\nmill:\n  speed_rpm: 60\n' >"$tmp/twodocs.yaml"
expect2 twodocs "line 5" "$bin/clumped_mill" --config "$tmp/twodocs.yaml" --print-config
grep -q "line 2" "$tmp/twodocs.log" || no "two documents: first place not named: $(cat "$tmp/twodocs.log")"
expect2 settwice "--set mill.speed_rpm=60" "$bin/clumped_mill" --set mill.speed_rpm=50 \
  --set mill.speed_rpm=60 --print-config
grep -qF -- "--set mill.speed_rpm=50" "$tmp/settwice.log" || no "--set twice: first not named"
expect2 seedset "--seed 5" "$bin/clumped_mill" --seed 5 --set run.seed=7 --print-config
grep -qF -- "--set run.seed=7" "$tmp/seedset.log" || no "--seed and --set run.seed: --set not named"
expect2 setvary "mill.speed_rpm" "$bin/campaign" --set mill.speed_rpm=50 --vary mill.speed_rpm=50,65 \
  --plan --out "$tmp/setvary"
[ -e "$tmp/setvary" ] && no "campaign --set and --vary of one key: wrote its folder"

# --- campaign: the seed key belongs to --seeds ---------------------------------------------
expect2 varyseed "--seeds" "$bin/campaign" --vary run.seed=1,2 --plan --out "$tmp/vs"
expect2 setseed "--seeds" "$bin/campaign" --set run.seed=3 --plan --out "$tmp/ss"
[ -e "$tmp/vs" ] || [ -e "$tmp/ss" ] && no "a campaign with run.seed in --vary/--set wrote its folder"

# --- campaign: a path that is not UTF-8 is refused before any folder is made ------------------
badout="$tmp/camp_$(printf 'bad\377')"
expect2 badutf8 "UTF-8" "$bin/campaign" --configs "$src/scenes/clumped_mill/configs/clumped_A_50mm_50rpm.yaml" \
  --seeds 1 --plan --out "$badout"
[ -e "$badout" ] && no "campaign --out that is not UTF-8: made its folder"

# --- YAML value errors name the file, the line, the key and the range ---------------------
printf 'mill:\n  bar_count: 4\n  speed_rpm: .nan\n' >"$tmp/nan.yaml"
expect2 nan "nan.yaml:line 3: key 'mill.speed_rpm'" "$bin/clumped_mill" --config "$tmp/nan.yaml" --print-config
grep -qF "[1, 300]" "$tmp/nan.log" || no ".nan: no range: $(cat "$tmp/nan.log")"
printf 'mill:\n  speed_rpm: -5\n' >"$tmp/neg.yaml"
expect2 neg "neg.yaml:line 2: key 'mill.speed_rpm'" "$bin/clumped_mill" --config "$tmp/neg.yaml" --print-config
printf 'mill:\n  bar_count: 4\n  speed_rpm:\n' >"$tmp/null.yaml"
expect2 null "null.yaml:line 3: key 'mill.speed_rpm' has no value" "$bin/clumped_mill" --config "$tmp/null.yaml" --print-config
grep -qF "[1, 300]" "$tmp/null.log" || no "null value: no range: $(cat "$tmp/null.log")"
printf 'mill:\n  bar_count: 4\n  sped_rpm: 5\n' >"$tmp/unknown.yaml"
expect2 unknown "unknown.yaml:line 3: unknown key 'mill.sped_rpm'" "$bin/clumped_mill" --config "$tmp/unknown.yaml" --print-config
long=$(printf '9%.0s' $(seq 100000))
expect2 longvalue "…" "$bin/clumped_mill" --set "mill.speed_rpm=$long" --print-config
[ "$(wc -c <"$tmp/longvalue.log")" -lt 400 ] || no "a 100000-digit value is echoed whole"
expect2 longreal "…" "$bin/clumped_mill" --set "mill.speed_rpm=1000.$long" --print-config
[ "$(wc -c <"$tmp/longreal.log")" -lt 400 ] || no "a 100000-digit real is echoed whole"

# --- Several --config files: later ones win key by key ------------------------------------
printf 'impact:\n  speed: 4\n  zone: bottom\nribbon:\n  formula: A\n' >"$tmp/c1.yaml"
printf 'impact:\n  speed: 2.75\nbond:\n  strength_cov: 0.25\n' >"$tmp/c2.yaml"
"$bin/drop_test" --config "$tmp/c1.yaml" --config "$tmp/c2.yaml" --print-config >"$tmp/two.yaml" \
  2>"$tmp/two.log" || no "two --config files refused: $(cat "$tmp/two.log")"
grep -q "^  speed: 2.75 " "$tmp/two.yaml" || no "two --config: the later file's impact.speed does not win"
grep -q "^  zone: \"bottom\"" "$tmp/two.yaml" || no "two --config: the first file's impact.zone lost"
grep -q "^  strength_cov: 0.25 " "$tmp/two.yaml" || no "two --config: the second file's bond key lost"
printf 'impact:\n  speed: 2\n  speed: 3\n' >"$tmp/c3.yaml"
expect2 twiceinone "c3.yaml:line 3" "$bin/drop_test" --config "$tmp/c1.yaml" --config "$tmp/c3.yaml" --print-config

# --- Negative seeds are refused, not wrapped to 2^64 - 1 -----------------------------------
expect2 negseed "-1" "$bin/clumped_mill" --seed -1 --print-config
expect2 negseed2 "-1" "$bin/clumped_mill" --seed=-1 --print-config
expect2 negseeds "-1" "$bin/campaign" --seeds -1 --plan --out "$tmp/ns"
expect2 negseeds2 "-1" "$bin/campaign" --seeds=-1 --plan --out "$tmp/ns2"
expect2 negseeds3 "-1" "$bin/campaign" --seeds 2--1 --plan --out "$tmp/ns3"

# --- Signals -------------------------------------------------------------------------------
# SIGPIPE: a closed stderr/stdout does not kill the run; it goes on and writes its results.
"$bin/clumped_mill" --set run.mode=kinematic --set feeder.ribbon_count=3 --out "$tmp/pipe" 2>&1 | true
rc=${PIPESTATUS[0]}
[ $rc -eq 0 ] || no "output into a closed pipe: exit $rc, expected 0"
[ "$(json "$tmp/pipe/summary.json" '["status"]' 2>/dev/null)" = finished ] || no "closed pipe: no finished summary"
# SIGHUP is handled as SIGTERM: stopped as interrupted, exit 130.
interrupt_after 1 HUP "$tmp/hup.log" "$bin/clumped_mill" --set run.mode=kinematic \
  --set feeder.ribbon_count=100000 --set feeder.interval=0.05 --out "$tmp/hup"
[ $rc -eq 130 ] || no "SIGHUP: exit $rc, expected 130"
[ "$(json "$tmp/hup/summary.json" '["status"]' 2>/dev/null)" = interrupted ] || no "SIGHUP: status not interrupted"
# An early SIGTERM (while --force still clears an earlier run) is handled, not fatal (143).
mkdir -p "$tmp/early/frames"
(cd "$tmp/early/frames" && seq 20000 | xargs touch)
"$bin/clumped_mill" $k --out "$tmp/early" --force >/dev/null 2>"$tmp/early.log" &
pid=$!
for _ in $(seq 500); do
  [ "$(ls -f "$tmp/early/frames" 2>/dev/null | wc -l)" -lt 19000 ] && break
  sleep 0.01
done
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || no "SIGTERM while clearing the folder: exit $rc, expected 130"
# campaign: a SIGTERM while it plans (resolving every run's configuration) is handled.
"$bin/campaign" $k --seeds 1-40 --out "$tmp/early_c" >/dev/null 2>"$tmp/early_c.log" &
pid=$!
sleep 0.4
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || no "campaign SIGTERM while planning: exit $rc, expected 130"
for p in $(pids_under "$tmp/early_c"); do kill "$p"; done
# (campaign: SIGHUP is forwarded like SIGTERM: test_campaign.sh's signal loop.)

# --- campaign's progress, hints and tables --------------------------------------------------
"$bin/campaign" --set run.mode=kinematic --set feeder.ribbon_count=3 --seeds 1-2 \
  --out "$tmp/prog" >/dev/null 2>"$tmp/prog.log" || no "campaign progress run"
grep -q "s simulated" "$tmp/prog.log" && no "campaign says runs are seconds simulated: $(cat "$tmp/prog.log")"
grep -q "2 of 2 runs" "$tmp/prog.log" || no "campaign progress does not count runs: $(cat "$tmp/prog.log")"
sp="$tmp/with space"
"$bin/campaign" $k --plan --out "$sp/c" >"$tmp/hint.log" || no "campaign --plan into a folder with a space"
grep -qF "< '$sp/c/jobs.txt'" "$tmp/hint.log" || no "hint not shell-quoted: $(cat "$tmp/hint.log")"
collect=$(sed -n 's/^ *then: *//p' "$tmp/hint.log")
(cd "$bin" && PATH="$bin:$PATH" bash -c "$collect" >/dev/null 2>&1)
[ $? -eq 4 ] || no "the printed collect hint does not run: $collect"
# bonded_mill: every summary field per case. The runs are faked from the plan (a real
# bonded run takes minutes): the resolved config the plan checks, and a finished summary.
cfgb=$src/scenes/bonded_mill/configs
"$bin/campaign" --scene bonded_mill --configs "$cfgb/bonded_A_50mm_50rpm.yaml" \
  "$cfgb/bonded_B_50mm_50rpm.yaml" --seeds 1,2 --plan --quiet --out "$tmp/bc" >/dev/null \
  || no "bonded campaign --plan"
n=0
for c in A B; do
  for seed in 1 2; do
    n=$((n + 1))
    r=$tmp/bc/runs/bonded_${c}_50mm_50rpm__seed$seed
    mkdir -p "$r"
    { echo "# run_id: fake$c$seed"; "$bin/bonded_mill" --config "$cfgb/bonded_${c}_50mm_50rpm.yaml" \
      --seed $seed --print-config; } >"$r/config.yaml"
    echo "{\"status\": \"finished\", \"run_id\": \"fake$c$seed\", \"events\": $n, \"stats\": {\"max_stress_kPa\": 1.5}}" \
      >"$r/summary.json"
  done
done
"$bin/campaign" --collect "$tmp/bc" --quiet >"$tmp/bc.log" 2>&1 || no "bonded collect: $(cat "$tmp/bc.log")"
[ -s "$tmp/bc/campaign_table.csv" ] && [ -s "$tmp/bc/campaign_table.md" ] || no "bonded campaign: no table"
grep -q "bonded_B_50mm_50rpm" "$tmp/bc/campaign_table.csv" 2>/dev/null || no "bonded table: no row per case"
grep -q "stats.max_stress_kPa" "$tmp/bc/campaign_table.md" 2>/dev/null || no "bonded table: a summary field missing"
# Each column with its 95 % interval between the runs: events 1 and 2 for A, mean 1.5, sd
# 0.7071, half width 12.706 * 0.7071 / sqrt(2) = 6.353; the same stress twice, half width 0.
grep -q "events.ci95" "$tmp/bc/campaign_table.csv" 2>/dev/null || no "bonded table: no interval column"
grep -q "| 1.5 ± 6.353 |" "$tmp/bc/campaign_table.md" 2>/dev/null || no "bonded table: events interval"
grep -q "| 1.5 ± 0 |" "$tmp/bc/campaign_table.md" 2>/dev/null || no "bonded table: zero interval"

[ $fail -eq 0 ] && echo "all plumbing checks passed"
exit $fail

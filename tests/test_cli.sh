#!/usr/bin/env bash
# The scene executables as a user meets them: bad input gives one clear message naming the
# file/key/range, exit status 2 and no output folder; a good run writes its outputs; the
# bend-test plot script draws Fig. 11 from a run.
# Usage: test_cli.sh BUILD_SCENES_DIR SOURCE_DIR PYTHON
set -u
scenes=$1 src=$2 py=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect_error() {  # name, expected text, command...
  local name=$1 text=$2
  shift 2
  local out="$tmp/out_$name"
  "$@" --out "$out" >"$tmp/$name.log" 2>&1
  local rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL $name: exit $rc, expected 2"; fail=1; fi
  if ! grep -qF -- "$text" "$tmp/$name.log"; then
    echo "FAIL $name: message lacks '$text':"; cat "$tmp/$name.log"; fail=1
  fi
  if [ -e "$out" ]; then echo "FAIL $name: output folder was created"; fail=1; fi
}
printf 'mill:\n  sped_rpm: 50\n' >"$tmp/typo.yaml"
printf 'mill:\n  speed_rpm: [50, 65]\n' >"$tmp/list.yaml"
expect_error unknown_key "did you mean 'mill.speed_rpm'" "$scenes/clumped_mill" --config "$tmp/typo.yaml"
expect_error list_value "mill.speed_rpm" "$scenes/clumped_mill" --config "$tmp/list.yaml"
expect_error missing_file "nothere.yaml: config file not found" "$scenes/clumped_mill" --config "$tmp/nothere.yaml"
expect_error range "key 'mill.speed_rpm': 5000 is out of range [1, 300] rpm" "$scenes/clumped_mill" --set mill.speed_rpm=5000
expect_error type "key 'feeder.ribbon_count': 'many' is not an integer" "$scenes/clumped_mill" --set feeder.ribbon_count=many
expect_error choice "one of: centre | spread" "$scenes/clumped_mill" --set feeder.position=middle
expect_error bend_range "ribbon.formula" "$scenes/bend_test" --set ribbon.formula=C

# A good run writes the resolved config and its results.
"$scenes/clumped_mill" --set run.mode=kinematic --set feeder.ribbon_count=5 --out "$tmp/good" --quiet >/dev/null \
  || { echo "FAIL good run"; fail=1; }
for f in config.yaml summary.json impacts.csv; do
  [ -s "$tmp/good/$f" ] || { echo "FAIL good run: no $f"; fail=1; }
done
[ "$(wc -l <"$tmp/good/impacts.csv")" -eq 6 ] || { echo "FAIL good run: impacts.csv rows"; fail=1; }
ls "$tmp/good" | grep -q '\.tmp\.' && { echo "FAIL good run: temporary file left"; fail=1; }

# Fig. 11 from a one-row bend test (a few seconds).
"$scenes/bend_test" --set ribbon.width=1.8e-3 --set blade.speed=0.05 --set render.enabled=false \
  --out "$tmp/bend" --quiet >/dev/null || { echo "FAIL bend run"; fail=1; }
"$py" "$src/scenes/bend/plot_bend.py" "$tmp/bend" >/dev/null || { echo "FAIL plot_bend"; fail=1; }
[ "$(stat -c %s "$tmp/bend/fig11_force_displacement.png" 2>/dev/null || echo 0)" -gt 10000 ] \
  || { echo "FAIL plot_bend: no PNG"; fail=1; }
# A run's config.yaml read back with another formula gives that formula's ribbon and bond (the
# formula's values are written as comments), and keeps what the first run set.
json() { "$py" -c "import json,sys; print(json.load(open(sys.argv[1]))$2)" "$1"; }
"$scenes/bend_test" --config "$tmp/bend/config.yaml" --set ribbon.formula=B \
  --set run.max_displacement=1e-5 --out "$tmp/bend_b" --quiet >/dev/null \
  || { echo "FAIL bend run from a written config"; fail=1; }
for check in "['sphere_radius_m'] 0.00045" "['ribbon_density_kg_m3'] 7000.0" \
  "['bond_youngs_modulus_Pa'] 300000000.0" "['bond_tensile_strength_Pa'] 4500000.0" \
  "['spheres_wide'] 2"; do
  set -- $check
  [ "$(json "$tmp/bend_b/summary.json" "$1")" = "$2" ] \
    || { echo "FAIL formula B from A's config: $1 is $(json "$tmp/bend_b/summary.json" "$1"), not $2"; fail=1; }
done
"$scenes/clumped_mill" --config "$tmp/good/config.yaml" --set ribbon.formula=B --out "$tmp/good_b" \
  --quiet >/dev/null || { echo "FAIL clumped run from a written config"; fail=1; }
[ "$(json "$tmp/good_b/summary.json" "['ribbon_density_kg_m3']")" = 7000.0 ] \
  || { echo "FAIL clumped formula B from A's config: density not 7000"; fail=1; }
[ $fail -eq 0 ] && echo "all CLI checks passed"
exit $fail

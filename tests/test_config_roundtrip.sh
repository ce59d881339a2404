#!/usr/bin/env bash
# Every scene's written configuration reads back to itself: --print-config (which is what a run
# writes into config.yaml under its run id) given back with --config resolves to the same
# configuration, text values with backslashes, tabs and '#' included; and a real run's
# config.yaml does too.
# Usage: test_config_roundtrip.sh BIN_DIR SOURCE_DIR
bin=$1 src=$2
source "$src/tests/shell_test_lib.sh"

roundtrip() {  # name, scene, arguments...
  local name=$1 scene=$2
  shift 2
  if ! "$bin/$scene" "$@" --print-config >"$tmp/$name.1.yaml" 2>"$tmp/$name.1.log"; then
    no "$name: --print-config failed: $(cat "$tmp/$name.1.log")"
    return
  fi
  if ! "$bin/$scene" --config "$tmp/$name.1.yaml" --print-config >"$tmp/$name.2.yaml" \
    2>"$tmp/$name.2.log"; then
    no "$name: its own --print-config is refused: $(head -c 600 "$tmp/$name.2.log")"
    return
  fi
  cmp -s "$tmp/$name.1.yaml" "$tmp/$name.2.yaml" \
    || no "$name: read back differently: $(diff "$tmp/$name.1.yaml" "$tmp/$name.2.yaml" | head -20)"
}

for scene in clumped_mill bend_test calibrate bonded_mill drop_test shear_cell; do
  roundtrip "$scene" "$scene"
  roundtrip "${scene}_seed" "$scene" --seed 18446744073709551615
done
roundtrip clumped_B clumped_mill --config "$src/scenes/clumped_mill/configs/clumped_B_100mm_65rpm.yaml"
roundtrip bonded_B bonded_mill --config "$src/scenes/bonded_mill/configs/bonded_B_100mm_65rpm.yaml"
roundtrip drop_B drop_test --config "$src/scenes/drop/configs/drop_B_4ms.yaml"
# Every bend-test config loads in both executables that read it (calibrate has every bend_test
# key), and reads back.
bend_configs=0
for cfg in "$src"/scenes/bend/configs/*.yaml; do
  [ -e "$cfg" ] || continue
  bend_configs=$((bend_configs + 1))
  for scene in bend_test calibrate; do
    roundtrip "$(basename "$cfg" .yaml)_$scene" "$scene" --config "$cfg"
  done
done
[ $bend_configs -ge 2 ] || no "scenes/bend/configs: $bend_configs configs, expected formula A's and B's"
# Text values: written quoted and escaped, read back unchanged (feed files of these names, in
# the current folder).
cd "$tmp" || exit 1
for v in 'fr\tx.csv' 'C:\data\feed.csv' 'a	tab.csv' 'x # not a comment.csv' "it's.csv" 'back\' '@at.csv' \
  ' lead.csv' 'café.csv'; do
  printf 'spheres,mass_kg,sieve_size_m,longest_m\n4,0.0001,0.0036,0.004\n' >"$v"
  roundtrip text "shear_cell" --set "feed.fragments_csv=$v"
done
cd - >/dev/null || exit 1

# A real run's config.yaml (after its run-id line) is its --print-config, and reads back.
"$bin/clumped_mill" --set run.mode=kinematic --set feeder.ribbon_count=2 --set mill.speed_rpm=65 \
  --quiet --out "$tmp/run" >/dev/null || no "clumped_mill run"
"$bin/clumped_mill" --config "$tmp/run/config.yaml" --print-config >"$tmp/run.2.yaml" \
  2>"$tmp/run.2.log" || no "clumped_mill refuses its own config.yaml: $(cat "$tmp/run.2.log")"
tail -n +2 "$tmp/run/config.yaml" | cmp -s - "$tmp/run.2.yaml" || no "clumped_mill config.yaml read back differently"

[ $fail -eq 0 ] && echo "all config round-trip checks passed"
exit $fail

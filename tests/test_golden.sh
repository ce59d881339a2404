#!/usr/bin/env bash
# Golden determinism: each scene's main outputs for a fixed seed, digested (golden_digest.py),
# against tests/golden/digests.txt. Any change to a number, a CSV column or a key fails here, so
# a refactor proves it changed nothing; a commit that changes the physics on purpose updates
# the digests in the same commit and says why (run this script with --update).
# The cases: the simulated chain on a tiny case (clumped mill, bonded mill, two drop tests,
# shear cell, then the pipeline), a whole formula-A bend test with drawn bond strengths, and the
# prediction from the paper's data. The digests are of this compiler's and libm's arithmetic
# (FMA contraction is off: CMakeLists.txt), on the project's Debian 12 toolchain.
# Usage: test_golden.sh BIN_DIR SOURCE_DIR [--update]
bin=$1 src=$2 mode=${3:-check}
source "$src/tests/shell_test_lib.sh"
golden="$src/tests/golden/digests.txt"

run() { # run NAME command...: the command's outputs in $tmp/NAME, or a failure
  local name=$1
  shift
  "$@" --out "$tmp/$name" >/dev/null 2>"$tmp/$name.log" || no "$name: exit $? ($(tail -3 "$tmp/$name.log"))"
}
run chain "$bin/predict" --simulate --ribbon-length 0.02 --clumped-ribbons 6 --drop-ribbons 2 \
  --mill-ribbons 2 --mill-duration 0.5 --cell-pieces 4 --cell-max-events 3 --quiet
run bend "$bin/bend_test" --set bond.strength_cov=0.2 --set run.seed=7 --set render.enabled=false --quiet
run paper "$bin/predict" --from-paper --quiet
[ $fail -eq 0 ] || exit 1

for name in chain bend paper; do
  /usr/bin/python3 "$src/tests/golden_digest.py" "$tmp/$name" "$src" | sed "s|^|$name/|"
done >"$tmp/digests.txt"

if [ "$mode" = --update ]; then
  cp "$tmp/digests.txt" "$golden"
  echo "wrote $(wc -l <"$golden") digests to $golden"
  exit 0
fi
if ! diff -u "$golden" "$tmp/digests.txt" >"$tmp/diff.txt"; then
  echo "FAIL the outputs differ from the golden digests (- golden, + this build):"
  grep '^[-+][^-+]' "$tmp/diff.txt"
  echo "If the change is intended, run tests/test_golden.sh $bin $src --update and commit the"
  echo "new tests/golden/digests.txt with the reason."
  exit 1
fi
echo "$(wc -l <"$golden") golden digests match"
exit $fail

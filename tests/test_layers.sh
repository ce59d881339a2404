#!/usr/bin/env bash
# The layers at include level: each folder includes only the layers it builds on (the drawing in
# src/CMakeLists.txt), and Bullet only inside the engine, src/engine/ (its own tests, in
# src/engine/bullet/tests/, among them).
#   core -> run -> pipeline -> chain; core -> engine; scenes on engine, run and pipeline;
#   render and the tools never on the engine or a scene; physics never on the renderer.
# Usage: test_layers.sh SOURCE_DIR
src=$1
source "$src/tests/shell_test_lib.sh"
cd "$src" || exit 1

# layer_check FOLDER_GLOB "ALLOWED PREFIXES" [EXCLUDE_REGEX]: every #include "x/..." of the
# folder's files names an allowed top folder.
layer_check() {
  local files allowed=$2 exclude=${3:-^$}
  files=$(git ls-files $1 | grep -E '\.(cpp|hpp)$' | grep -Ev "$exclude")
  for f in $files; do
    grep -o '#include "[a-z_]*/' "$f" | sed 's|#include "||; s|/||' | sort -u | while read -r top; do
      case " $allowed " in *" $top "*) ;; *) echo "FAIL $f includes $top/ (allowed: $allowed)" ;; esac
    done
  done
}
scenes="clumped_mill bend drop shear_cell bonded_mill common"
out=$(
  layer_check 'src/core/*' "core"
  layer_check 'src/run/*' "core run"
  layer_check 'src/engine/*' "core engine"
  layer_check 'src/pipeline/*' "core run pipeline"
  layer_check 'src/chain/*' "core run pipeline chain clumped_mill bonded_mill drop shear_cell"
  # ... and of the scenes only their specs (the Bullet-free <scene>/<scene>_spec.hpp).
  git grep -h -o '#include "\(clumped_mill\|bonded_mill\|drop\|shear_cell\)/[^"]*"' -- 'src/chain/*' |
    sed 's|#include "||; s|"$||' | sort -u | while read -r h; do
      case $h in */*_spec.hpp) [ "${h%%/*}" = "$(basename "$h" _spec.hpp)" ] && continue ;; esac
      echo "FAIL src/chain includes $h: of a scene, the chain includes only its <scene>/<scene>_spec.hpp"
    done
  # A scene's physics and report: the library and the scenes, never the renderer (its snapshot
  # adapter and its main, and what mains and adapters share, scenes/common/scene_main.hpp and
  # ribbon_snapshot.*, are the observers' side and may include render/ headers, which are
  # included without a folder).
  layer_check 'scenes/*' "core run engine pipeline $scenes"
  layer_check 'render/*' "core run"
  layer_check 'tools/*' "core run pipeline chain"
)
[ -z "$out" ] || { echo "$out"; fail=1; }

# Physics never includes a render header (they are included by bare name: scene_outputs.hpp...).
for h in $(git ls-files 'render/*.hpp' | xargs -n1 basename); do
  git grep -l "#include \"$h\"" -- 'src/*' 'scenes/*' | grep -Ev '_snapshot\.(cpp|hpp)$|_main\.(cpp|hpp)$' |
    while read -r f; do echo "FAIL $f includes the renderer's $h"; done
done | grep . && fail=1

# Bullet only behind the engine's boundary: in src/engine/, the engine's own tests included.
# The engine's private headers (src/engine/bullet/: Bullet's side of the world and its handles)
# count as Bullet.
engine="^src/engine/"
bullet=$(git grep -l '#include \(<\(bt\|Bullet\|LinearMath\)\|"engine/bullet/\)' | grep -Ev "$engine")
for f in $bullet; do
  no "$f includes Bullet outside the engine (src/engine/)"
done
[ $fail -eq 0 ] && echo "layers: every include in its direction; Bullet only in src/engine/"
exit $fail

#!/usr/bin/env bash
# The layers at include level: each folder includes only the layers it builds on (the drawing in
# src/CMakeLists.txt), and Bullet only inside the engine, src/engine/ (its own tests, in
# src/engine/bullet/tests/, among them), and not in the engine's data part or the scenes' specs.
#   core -> run -> pipeline -> chain; core -> engine_data -> engine; scenes on engine, run and
#   pipeline; render and the tools never on the engine or a scene; physics never on the renderer.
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
# The engine's data part and the scenes' specs hold no Bullet: none of their files, nor an engine
# header they include, directly or through other engine headers, includes Bullet,
# engine/bullet/ or engine/physics_world.hpp (the world's API, whose code is Bullet's side).
# Their builds have no Bullet include path, but physics_world.hpp itself includes no Bullet
# header, so only this check catches that one. The files are read from the CMake lists:
# ribbonmill_engine_data in src/CMakeLists.txt, each ribbonmill_spec_library in scenes/.
# cmake_sources DIR CALL_REGEX: the .cpp files of the CMake calls matching CALL_REGEX in DIR's
# CMakeLists.txt, with DIR before them.
cmake_sources() {
  awk -v dir="$1" -v call="$2" '$0 ~ call {on=1} on {for (i = 1; i <= NF; i++) {
      w = $i; sub(/\)$/, "", w); if (w ~ /\.cpp$/) print dir "/" w }}
    on && /\)/ {on=0}' "$1/CMakeLists.txt"
}
data=$(cmake_sources src '^add_library\(ribbonmill_engine_data ' | tr '\n' ' ')
[ -n "$data" ] || no "no sources of ribbonmill_engine_data found in src/CMakeLists.txt"
specs=$(for d in scenes $(git ls-files 'scenes/*/CMakeLists.txt' | xargs -n1 dirname); do
  cmake_sources "$d" '^ribbonmill_spec_library\('
done)
[ -n "$specs" ] || no "no ribbonmill_spec_library sources found in scenes/"
bullet_include='#include \(<\(bt\|Bullet\|LinearMath\)\|"engine/bullet/\|"engine/physics_world\.hpp"\)'
for cpp in $data $specs; do
  case " $data " in *" $cpp "*) part="ribbonmill_engine_data" ;; *) part="a scene's spec" ;; esac
  seen=" " todo=("$cpp" "${cpp%.cpp}.hpp")
  while [ ${#todo[@]} -gt 0 ]; do
    f=${todo[0]}
    todo=("${todo[@]:1}")
    case $seen in *" $f "*) continue ;; esac
    seen="$seen$f "
    [ -f "$f" ] || continue
    while read -r hit; do
      no "$cpp is in $part (no Bullet) but $f:${hit%%:*} includes ${hit#*#include }"
    done < <(grep -n "$bullet_include" "$f")
    todo+=($(grep -o '#include "engine/[a-z_]*\.hpp"' "$f" | sed 's|#include "|src/|; s|"$||'))
  done
done
[ $fail -eq 0 ] && echo "layers: every include in its direction; Bullet only in src/engine/, not in its data part or a spec"
exit $fail

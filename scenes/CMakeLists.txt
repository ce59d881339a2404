# The scenes as library code: tests, benchmarks and executables all run the same scene. One
# folder per scene (scenes/<scene>/), holding its spec, its world and run, its report, its
# snapshot adapter for the renderer, its thin executable(s), its cases' configs, its plot
# script and its benchmark. Each folder makes two libraries:
#   scene_<scene>           the physics and its outputs (links the library, never the renderer)
#   scene_<scene>_snapshot  the adapter that turns the scene's state into the renderer's snapshot
# Every executable lands in build/bin/ (campaign and predict find the scenes next to
# themselves); the benchmarks in build/bench/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# ribbonmill_scene_benchmark(<name> <source>): a Google Benchmark program of a scene.
function(ribbonmill_scene_benchmark name source)
  if(NOT RIBBONMILL_BENCHMARKS)
    return()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ribbonmill_scenes benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  ribbonmill_warnings(${name})
endfunction()
if(RIBBONMILL_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# ribbonmill_spec_library(<name> <sources>...): a scene's definition (its <scene>_spec.*), which
# the chain builds in code. It is compiled against core, run and the engine's data part
# (ribbonmill_engine_data; the shear cell's also a pipeline header), without Bullet's include
# path, so a spec that includes Bullet does not build, and tests/test_layers.sh fails on one that
# includes engine/physics_world.hpp or engine/bullet/: its headers are plain data. Its code calls
# the engine's data functions, in ribbonmill_engine_data, and the shear cell's strain, in the
# pipeline's library; it links no part of the engine that holds Bullet code, so whatever links
# only specs (the chain, predict) does not link Bullet.
function(ribbonmill_spec_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/scenes)
  target_link_libraries(${name} PUBLIC ribbonmill_core ribbonmill_run ribbonmill_engine_data
    $<LINK_ONLY:ribbonmill_pipeline>)
  ribbonmill_warnings(${name})
endfunction()

# What the bonded scenes' specs share: the contact and solver keys and the formula's calibrated
# bond.
ribbonmill_spec_library(scene_common_spec
  common/contact_solver.cpp
  common/formula_bond.cpp
)

# What the bonded scenes share beyond their specs: a broken ribbon's fragments.
add_library(scene_common STATIC common/ribbon_fragments.cpp)
target_include_directories(scene_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scene_common PUBLIC scene_common_spec ribbonmill_engine ribbonmill_pipeline)
ribbonmill_warnings(scene_common)

# What their snapshot adapters share: a bonded ribbon drawn by fragment.
add_library(scene_common_snapshot STATIC common/ribbon_snapshot.cpp)
target_link_libraries(scene_common_snapshot PUBLIC scene_common ribbonmill_render)
ribbonmill_warnings(scene_common_snapshot)

# ribbonmill_scene(<scene> [EXECUTABLE <name>] [SOURCES <file>...] [SNAPSHOT_LINKS <target>...]):
# a scene folder's libraries and executable, from its files named after it: scene_<scene>
# (<scene>.cpp, <scene>_report.cpp and SOURCES, on its spec scene_<scene>_spec and
# scene_common), scene_<scene>_snapshot (<scene>_snapshot.cpp, on the renderer and
# SNAPSHOT_LINKS) and the executable <name> (default <scene>) from <scene>_main.cpp.
function(ribbonmill_scene scene)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXECUTABLE" "SOURCES;SNAPSHOT_LINKS")
  set(exe ${scene})
  if(arg_EXECUTABLE)
    set(exe ${arg_EXECUTABLE})
  endif()
  add_library(scene_${scene} STATIC ${scene}.cpp ${scene}_report.cpp ${arg_SOURCES})
  target_link_libraries(scene_${scene} PUBLIC scene_${scene}_spec scene_common)
  ribbonmill_warnings(scene_${scene})
  add_library(scene_${scene}_snapshot STATIC ${scene}_snapshot.cpp)
  target_link_libraries(scene_${scene}_snapshot PUBLIC scene_${scene} ribbonmill_render
    ${arg_SNAPSHOT_LINKS})
  ribbonmill_warnings(scene_${scene}_snapshot)
  add_executable(${exe} ${scene}_main.cpp)
  target_link_libraries(${exe} PRIVATE scene_${scene}_snapshot)
  ribbonmill_warnings(${exe})
endfunction()

add_subdirectory(clumped_mill)
add_subdirectory(bend)
add_subdirectory(drop)
add_subdirectory(shear_cell)
add_subdirectory(bonded_mill)

# Every scene, for the tests and benchmarks that run several.
add_library(ribbonmill_scenes INTERFACE)
target_link_libraries(ribbonmill_scenes INTERFACE scene_clumped_mill scene_bend scene_drop
  scene_shear_cell scene_bonded_mill)
add_library(ribbonmill_scene_snapshots INTERFACE)
target_link_libraries(ribbonmill_scene_snapshots INTERFACE scene_clumped_mill_snapshot
  scene_bend_snapshot scene_drop_snapshot scene_shear_cell_snapshot scene_bonded_mill_snapshot)

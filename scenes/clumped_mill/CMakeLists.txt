# Scene 1: clumped ribbons (one rigid body each) fed into the mill; their first impacts.
# The clumped mill's spec needs none of the bonded scenes' common keys.
ribbonmill_spec_library(scene_clumped_mill_spec clumped_mill_spec.cpp)

add_library(scene_clumped_mill STATIC
  clumped_mill.cpp
  clumped_mill_report.cpp
  first_impact.cpp
  kinematic_first_impact.cpp
)
target_link_libraries(scene_clumped_mill PUBLIC scene_clumped_mill_spec scene_common)
ribbonmill_warnings(scene_clumped_mill)

add_library(scene_clumped_mill_snapshot STATIC clumped_mill_snapshot.cpp)
target_link_libraries(scene_clumped_mill_snapshot PUBLIC scene_clumped_mill ribbonmill_render)
ribbonmill_warnings(scene_clumped_mill_snapshot)

add_executable(clumped_mill clumped_mill_main.cpp)
target_link_libraries(clumped_mill PRIVATE scene_clumped_mill_snapshot)
ribbonmill_warnings(clumped_mill)

ribbonmill_scene_benchmark(bench_clumped_mill bench_clumped_mill.cpp)

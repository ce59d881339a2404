# Scene 3: bonded ribbons in the mill; the bars' shearing events (Table 8) and the fragments.
# The spec includes shear_events.hpp for the event rules it derives (plain data); the events'
# code (shear_events.cpp) is the scene's.
ribbonmill_spec_library(scene_bonded_mill_spec bonded_mill_spec.cpp)
target_link_libraries(scene_bonded_mill_spec PUBLIC scene_common_spec)

add_library(scene_bonded_mill STATIC
  bonded_mill.cpp
  bonded_mill_report.cpp
  shear_events.cpp
)
target_link_libraries(scene_bonded_mill PUBLIC scene_bonded_mill_spec scene_common)
ribbonmill_warnings(scene_bonded_mill)

# The bonded mill is drawn with the clumped mill's drawing of the mill.
add_library(scene_bonded_mill_snapshot STATIC bonded_mill_snapshot.cpp)
target_link_libraries(scene_bonded_mill_snapshot PUBLIC scene_bonded_mill
  scene_clumped_mill_snapshot ribbonmill_render)
ribbonmill_warnings(scene_bonded_mill_snapshot)

add_executable(bonded_mill bonded_mill_main.cpp)
target_link_libraries(bonded_mill PRIVATE scene_bonded_mill_snapshot)
ribbonmill_warnings(bonded_mill)

ribbonmill_scene_benchmark(bench_bonded_mill bench_bonded_mill.cpp)

# Scene 3: bonded ribbons in the mill; the bars' shearing events (Table 8) and the fragments.
# The spec includes shear_events.hpp for the event rules it derives (plain data); the events'
# code (shear_events.cpp) is the scene's. It is drawn with the clumped mill's drawing of the
# mill.
ribbonmill_spec_library(scene_bonded_mill_spec bonded_mill_spec.cpp)
target_link_libraries(scene_bonded_mill_spec PUBLIC scene_common_spec)
ribbonmill_scene(bonded_mill SOURCES shear_events.cpp
  SNAPSHOT_LINKS scene_clumped_mill_snapshot scene_common_snapshot)

ribbonmill_scene_benchmark(bench_bonded_mill bench_bonded_mill.cpp)

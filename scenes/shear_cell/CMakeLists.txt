# Scene 5: the annular shear cell, fragments sheared at the mill's stress and strain and sieved
# between events.
ribbonmill_spec_library(scene_shear_cell_spec shear_cell_spec.cpp)
target_link_libraries(scene_shear_cell_spec PUBLIC scene_common_spec)
ribbonmill_scene(shear_cell SNAPSHOT_LINKS scene_common_snapshot)

ribbonmill_scene_benchmark(bench_shear_cell bench_shear_cell.cpp)

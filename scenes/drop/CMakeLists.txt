# Scene 4: the drop test, bonded ribbons dropped onto a steel plate; their fragments.
ribbonmill_spec_library(scene_drop_spec drop_spec.cpp)
target_link_libraries(scene_drop_spec PUBLIC scene_common_spec)
ribbonmill_scene(drop EXECUTABLE drop_test SNAPSHOT_LINKS scene_common_snapshot)

ribbonmill_scene_benchmark(bench_drop bench_drop.cpp)

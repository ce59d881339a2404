# Scene 4: the drop test, bonded ribbons dropped onto a steel plate; their fragments.
ribbonmill_spec_library(scene_drop_spec drop_spec.cpp)
target_link_libraries(scene_drop_spec PUBLIC scene_common_spec)

add_library(scene_drop STATIC drop.cpp drop_report.cpp)
target_link_libraries(scene_drop PUBLIC scene_drop_spec scene_common)
ribbonmill_warnings(scene_drop)

add_library(scene_drop_snapshot STATIC drop_snapshot.cpp)
target_link_libraries(scene_drop_snapshot PUBLIC scene_drop ribbonmill_render)
ribbonmill_warnings(scene_drop_snapshot)

add_executable(drop_test drop_main.cpp)
target_link_libraries(drop_test PRIVATE scene_drop_snapshot)
ribbonmill_warnings(drop_test)

# Scene 2: the three-point bend test of one bonded ribbon, and the calibration of the bond
# against the paper's peak forces (calibrate).
ribbonmill_spec_library(scene_bend_spec bend_spec.cpp)
target_link_libraries(scene_bend_spec PUBLIC scene_common_spec)

add_library(scene_bend STATIC
  bend.cpp
  bend_report.cpp
  calibration.cpp
)
target_link_libraries(scene_bend PUBLIC scene_bend_spec scene_common)
ribbonmill_warnings(scene_bend)

add_library(scene_bend_snapshot STATIC bend_snapshot.cpp)
target_link_libraries(scene_bend_snapshot PUBLIC scene_bend ribbonmill_render)
ribbonmill_warnings(scene_bend_snapshot)

add_executable(bend_test bend_main.cpp)
target_link_libraries(bend_test PRIVATE scene_bend_snapshot opencv_imgcodecs)
ribbonmill_warnings(bend_test)

# calibrate draws its fit with OpenCV directly (calibration_plot.*), not through the renderer.
add_executable(calibrate calibrate_main.cpp calibration_plot.cpp)
target_link_libraries(calibrate PRIVATE scene_bend opencv_core opencv_imgproc opencv_imgcodecs)
ribbonmill_warnings(calibrate)

ribbonmill_scene_benchmark(bench_bend bench_bend.cpp)

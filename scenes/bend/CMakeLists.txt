# Scene 2: the three-point bend test of one bonded ribbon, and the calibration of the bond
# against the paper's peak forces (calibrate). Each has its spec in scene_bend_spec.
ribbonmill_spec_library(scene_bend_spec bend_spec.cpp calibration_spec.cpp)
target_link_libraries(scene_bend_spec PUBLIC scene_common_spec)
ribbonmill_scene(bend EXECUTABLE bend_test SOURCES calibration.cpp
  SNAPSHOT_LINKS scene_common_snapshot)
target_link_libraries(bend_test PRIVATE opencv_imgcodecs)

# calibrate's report: its files, its console lines and its fit drawn with OpenCV directly
# (calibration_plot.*, not through the renderer). A library of its own, so that the bend
# scene's library, which the tests and benchmarks link, links no OpenCV.
add_library(scene_bend_calibration_report STATIC calibration_report.cpp calibration_plot.cpp)
target_link_libraries(scene_bend_calibration_report PUBLIC scene_bend
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
ribbonmill_warnings(scene_bend_calibration_report)

add_executable(calibrate calibrate_main.cpp)
target_link_libraries(calibrate PRIVATE scene_bend_calibration_report)
ribbonmill_warnings(calibrate)

ribbonmill_scene_benchmark(bench_bend bench_bend.cpp)

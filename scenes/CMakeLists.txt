# The scenes as library code (tests, benchmarks and executables all run the same scene), one
# folder per scene with its thin executable(s) and its cases' configs.
# Every executable lands in build/bin/: campaign finds the scene executables next to itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_library(ribbonmill_scenes STATIC
  clumped_mill/clumped_mill.cpp
  clumped_mill/clumped_mill_run.cpp
  clumped_mill/first_impact.cpp
  clumped_mill/kinematic_first_impact.cpp
  bend_test/bend_test.cpp
  bend_test/calibration.cpp
  bonded_mill/shear_events.cpp
  bonded_mill/bonded_mill.cpp
  drop_test/drop_test.cpp
  common/ribbon_fragments.cpp
  common/formula_bond.cpp
  common/contact_solver.cpp
  shear_cell/shear_cell.cpp
)
target_include_directories(ribbonmill_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ribbonmill_scenes PUBLIC ribbonmill)
ribbonmill_warnings(ribbonmill_scenes)

add_executable(clumped_mill clumped_mill/clumped_mill_main.cpp)
target_link_libraries(clumped_mill PRIVATE ribbonmill_scenes ribbonmill_render)
ribbonmill_warnings(clumped_mill)

add_executable(bend_test bend_test/bend_test_main.cpp)
target_link_libraries(bend_test PRIVATE ribbonmill_scenes ribbonmill_render opencv_imgcodecs)
ribbonmill_warnings(bend_test)
add_executable(calibrate bend_test/calibrate_main.cpp ${PROJECT_SOURCE_DIR}/render/calibration_plot.cpp)
target_include_directories(calibrate PRIVATE ${PROJECT_SOURCE_DIR}/render)
target_link_libraries(calibrate PRIVATE ribbonmill_scenes opencv_core opencv_imgproc opencv_imgcodecs)
ribbonmill_warnings(calibrate)

add_executable(bonded_mill bonded_mill/bonded_mill_main.cpp)
target_link_libraries(bonded_mill PRIVATE ribbonmill_scenes ribbonmill_render)
ribbonmill_warnings(bonded_mill)

add_executable(drop_test drop_test/drop_test_main.cpp)
target_link_libraries(drop_test PRIVATE ribbonmill_scenes ribbonmill_render)
ribbonmill_warnings(drop_test)

add_executable(shear_cell shear_cell/shear_cell_main.cpp)
target_link_libraries(shear_cell PRIVATE ribbonmill_scenes ribbonmill_render)
ribbonmill_warnings(shear_cell)

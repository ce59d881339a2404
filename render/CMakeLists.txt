# The renderer: an observer of scene state. The core library never links it.
add_library(ribbonmill_render STATIC
  bend_test_snapshot.cpp
  bonded_mill_snapshot.cpp
  clumped_mill_snapshot.cpp
  drop_test_snapshot.cpp
  frame_recorder.cpp
  renderer.cpp
  scene_outputs.cpp
  shear_cell_snapshot.cpp
  vtk_writer.cpp
)
target_include_directories(ribbonmill_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ribbonmill_render PUBLIC ribbonmill_scenes opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs opencv_videoio)
# Plot scripts run with Debian's python3, which has matplotlib (the first python3 on PATH may
# not); they are read from this source folder.
set(RIBBONMILL_PYTHON "/usr/bin/python3" CACHE STRING "python3 with matplotlib, for render/*.py")
target_compile_definitions(ribbonmill_render PRIVATE
  RIBBONMILL_PYTHON="${RIBBONMILL_PYTHON}" RIBBONMILL_RENDER_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
ribbonmill_warnings(ribbonmill_render)

# The renderer: an observer of scene state (SceneSnapshot). Physics never links it; each scene's
# snapshot adapter (scenes/<scene>/<scene>_snapshot.*) turns that scene's state into a snapshot.
add_library(ribbonmill_render STATIC
  frame_recorder.cpp
  renderer.cpp
  scene_outputs.cpp
  vtk_writer.cpp
)
target_include_directories(ribbonmill_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ribbonmill_render PUBLIC ribbonmill_run opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs opencv_videoio)
# Plot scripts run with Debian's python3, which has matplotlib (the first python3 on PATH may
# not); they are read from the source tree (scenes/<scene>/plot_<scene>.py, render/plot_predict.py).
set(RIBBONMILL_PYTHON "/usr/bin/python3" CACHE STRING "python3 with matplotlib, for the plot scripts")
target_compile_definitions(ribbonmill_render PRIVATE
  RIBBONMILL_PYTHON="${RIBBONMILL_PYTHON}" RIBBONMILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ribbonmill_warnings(ribbonmill_render)

# Scene 5: the annular shear cell, fragments sheared at the mill's stress and strain and sieved
# between events.
ribbonmill_spec_library(scene_shear_cell_spec shear_cell_spec.cpp)
target_link_libraries(scene_shear_cell_spec PUBLIC scene_common_spec)

add_library(scene_shear_cell STATIC shear_cell.cpp shear_cell_report.cpp)
target_link_libraries(scene_shear_cell PUBLIC scene_shear_cell_spec scene_common)
ribbonmill_warnings(scene_shear_cell)

add_library(scene_shear_cell_snapshot STATIC shear_cell_snapshot.cpp)
target_link_libraries(scene_shear_cell_snapshot PUBLIC scene_shear_cell ribbonmill_render)
ribbonmill_warnings(scene_shear_cell_snapshot)

add_executable(shear_cell shear_cell_main.cpp)
target_link_libraries(shear_cell PRIVATE scene_shear_cell_snapshot)
ribbonmill_warnings(shear_cell)

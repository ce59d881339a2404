# Executables that are not scenes: the prediction pipeline and the campaign runner.
# Every executable lands in build/bin/: campaign finds the scene executables next to itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_executable(campaign campaign_main.cpp)
target_link_libraries(campaign PRIVATE ribbonmill_pipeline CLI11::CLI11)
ribbonmill_warnings(campaign)
add_dependencies(campaign clumped_mill)

add_executable(predict predict_main.cpp)
target_link_libraries(predict PRIVATE ribbonmill_chain CLI11::CLI11)
# The paper's published stage data (data/paper) is found through this default; --data-dir
# overrides it for an installed binary.
target_compile_definitions(predict PRIVATE RIBBONMILL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
ribbonmill_warnings(predict)
# predict --simulate runs the scene executables next to it.
add_dependencies(predict clumped_mill drop_test bonded_mill shear_cell)

add_executable(fit_fines fit_fines_main.cpp)
target_link_libraries(fit_fines PRIVATE ribbonmill_pipeline CLI11::CLI11)
ribbonmill_warnings(fit_fines)

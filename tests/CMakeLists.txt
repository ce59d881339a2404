find_package(GTest REQUIRED)
include(GoogleTest)

# One line per test program: ribbonmill_test(<name> <label> <sources...>).
# Labels: "unit" (seconds each) and "validation" (physics against closed forms and the paper).
function(ribbonmill_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ribbonmill_scenes GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  ribbonmill_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT 900 DISCOVERY_TIMEOUT 60)
endfunction()

ribbonmill_test(test_config unit test_config.cpp)
ribbonmill_test(test_runs unit test_runs.cpp)
ribbonmill_test(test_clump unit test_clump.cpp)
ribbonmill_test(test_contact_laws unit test_contact_laws.cpp)
ribbonmill_test(test_clumped_mill unit test_clumped_mill.cpp)
ribbonmill_test(test_clumped_mill_paper validation test_clumped_mill_paper.cpp)
ribbonmill_test(test_sieve unit test_sieve.cpp)
ribbonmill_test(test_fragment_shape unit test_fragment_shape.cpp)
ribbonmill_test(test_residence_time unit test_residence_time.cpp)
ribbonmill_test(test_pipeline unit test_pipeline.cpp)
target_compile_definitions(test_pipeline PRIVATE RIBBONMILL_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  PREDICT_EXE="$<TARGET_FILE:predict>")
add_dependencies(test_pipeline predict)
ribbonmill_test(test_fines_model unit test_fines_model.cpp)
target_compile_definitions(test_fines_model PRIVATE RIBBONMILL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# The fines law over each shearing event's own history: closed forms, the mill's histories,
# the pipeline end to end on hand-written files, bad histories refused.
ribbonmill_test(test_fines_history unit test_fines_history.cpp)
ribbonmill_test(test_shear_sequence unit test_shear_sequence.cpp)
target_compile_definitions(test_shear_sequence PRIVATE RIBBONMILL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
ribbonmill_test(test_render unit test_render.cpp)
target_link_libraries(test_render PRIVATE ribbonmill_scene_snapshots)
# VTK files read back with VTK's own reader (Debian python3-vtk9).
add_executable(vtk_fixture vtk_fixture.cpp)
target_link_libraries(vtk_fixture PRIVATE ribbonmill_render)
ribbonmill_warnings(vtk_fixture)
add_test(NAME vtk_write COMMAND vtk_fixture ${CMAKE_CURRENT_BINARY_DIR}/vtk_fixture_out)
add_test(NAME vtk_readback COMMAND ${RIBBONMILL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_vtk_readback.py
  ${CMAKE_CURRENT_BINARY_DIR}/vtk_fixture_out)
set_tests_properties(vtk_write PROPERTIES LABELS unit FIXTURES_SETUP vtk_files)
set_tests_properties(vtk_readback PROPERTIES LABELS unit FIXTURES_REQUIRED vtk_files TIMEOUT 120)
# Plot scripts on small run folders: written by clumped_mill (tests/data), or made by the test.
add_test(NAME plot_scripts COMMAND ${RIBBONMILL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_scripts.py
  ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(plot_scripts PROPERTIES LABELS unit TIMEOUT 120)
target_link_libraries(test_render PRIVATE opencv_videoio)
ribbonmill_test(test_bond unit test_bond.cpp)
ribbonmill_test(test_bend_test validation test_bend_test.cpp)
# The executables as a user meets them: bad input, a good run's files, the Fig. 11 plot script.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh
  $<TARGET_FILE_DIR:clumped_mill> ${CMAKE_SOURCE_DIR} ${RIBBONMILL_PYTHON})
set_tests_properties(cli PROPERTIES LABELS unit TIMEOUT 300)
ribbonmill_test(test_shear_events unit test_shear_events.cpp)
target_compile_definitions(test_shear_events PRIVATE RIBBONMILL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
ribbonmill_test(test_fines_fit unit test_fines_fit.cpp)
target_compile_definitions(test_fines_fit PRIVATE FIT_FINES_EXE="$<TARGET_FILE:fit_fines>")
add_dependencies(test_fines_fit fit_fines)
ribbonmill_test(test_paper_reference unit test_paper_reference.cpp)
ribbonmill_test(test_contact_probe unit test_contact_probe.cpp)
ribbonmill_test(test_materials unit test_materials.cpp)
# Runs that never lie: exit codes, the output-folder rule, run ids, size limit, misses, Ctrl-C.
add_test(NAME runs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_runs.sh
  $<TARGET_FILE_DIR:clumped_mill> ${CMAKE_SOURCE_DIR})
set_tests_properties(runs PROPERTIES LABELS unit TIMEOUT 120)
# predict --simulate: the chain of scenes on a tiny case; reuse, determinism, failures, Ctrl-C.
# About 3 minutes alone; the timeout is a guard against a hang, with room for a loaded machine.
add_test(NAME chain COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_chain.sh
  $<TARGET_FILE_DIR:predict> ${CMAKE_SOURCE_DIR})
set_tests_properties(chain PROPERTIES LABELS unit TIMEOUT 900)
# campaign: unique runs, --out errors, signals and reaping, plan -> GNU parallel -> collect.
add_test(NAME campaign COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.sh
  $<TARGET_FILE_DIR:clumped_mill> ${CMAKE_SOURCE_DIR})
set_tests_properties(campaign PROPERTIES LABELS unit TIMEOUT 180)
ribbonmill_test(test_world_health unit test_world_health.cpp)
ribbonmill_test(test_integration unit test_integration.cpp)
ribbonmill_test(test_bonded_mill unit test_bonded_mill.cpp)
ribbonmill_test(test_soft_contacts unit test_soft_contacts.cpp)
ribbonmill_test(test_drop_test unit test_drop_test.cpp)
ribbonmill_test(test_drop_test_paper validation test_drop_test_paper.cpp)
ribbonmill_test(test_shear_cell unit test_shear_cell.cpp)
ribbonmill_test(test_shear_cell_paper validation test_shear_cell_paper.cpp)
ribbonmill_test(test_bonded_mill_paper validation test_bonded_mill_paper.cpp)
ribbonmill_test(test_bar_sweep validation test_bar_sweep.cpp)
ribbonmill_test(test_bend_checks unit test_bend_checks.cpp)
ribbonmill_test(test_ribbon_layers unit test_ribbon_layers.cpp)
ribbonmill_test(test_ribbon_layers_bend validation test_ribbon_layers_bend.cpp)
# The bond strengths' distribution and the spread fit's statistics (unit), and the spread fit
# on one-row A strips against Table 5's CoV band (validation, ~40 s).
ribbonmill_test(test_strength_spread unit test_strength_spread.cpp)
# Both read calibrate's summary (bend/calibration_report.hpp).
target_link_libraries(test_strength_spread PRIVATE scene_bend_calibration_report)
target_link_libraries(test_bend_checks PRIVATE scene_bend_calibration_report)
ribbonmill_test(test_strength_spread_fit validation test_strength_spread_fit.cpp)
# bend_test, calibrate and clumped_mill at the edges of their keys (sizes, geometry, no break,
# calibrate's outputs), and drop_test/bonded_mill's size refusal through the shared ribbon code.
add_test(NAME bend_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bend_inputs.sh
  $<TARGET_FILE_DIR:clumped_mill> ${CMAKE_SOURCE_DIR})
set_tests_properties(bend_inputs PROPERTIES LABELS unit TIMEOUT 300)
ribbonmill_test(test_contact_law validation test_contact_law.cpp)
ribbonmill_test(test_plastic_contact validation test_plastic_contact.cpp)
# The run plumbing against a hostile user: --force and other executables' runs, racing runs,
# keys given twice, YAML errors with their line, several --config, signals, campaign checks.
add_test(NAME plumbing COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_plumbing.sh
  $<TARGET_FILE_DIR:clumped_mill> ${CMAKE_SOURCE_DIR})
set_tests_properties(plumbing PROPERTIES LABELS unit TIMEOUT 300)
# Every scene's --print-config and a run's config.yaml read back through --config unchanged.
add_test(NAME config_roundtrip COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_config_roundtrip.sh
  $<TARGET_FILE_DIR:clumped_mill> ${CMAKE_SOURCE_DIR})
set_tests_properties(config_roundtrip PROPERTIES LABELS unit TIMEOUT 120)
# The Hertz-Mindlin contact model through the whole world (ContactModel::Hertz): impacts against
# Hertz's closed forms, restitution, oblique impacts, rolling friction, kinematic strikes and
# thread-count determinism.
ribbonmill_test(test_hertz_world validation test_hertz_world.cpp)
# The kernel bonds on one and two threads: the same bits (bond_kernel.hpp).
ribbonmill_test(test_bond_threads unit test_bond_threads.cpp)
# Golden determinism: every scene's main outputs for a fixed seed against tests/golden/digests.txt
# (a refactor proves it changed no number; an intended physics change updates them with --update).
add_test(NAME golden COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_golden.sh
  $<TARGET_FILE_DIR:predict> ${CMAKE_SOURCE_DIR})
set_tests_properties(golden PROPERTIES LABELS unit TIMEOUT 300)
# The layers at include level, and Bullet only behind the engine (with its listed debts).
add_test(NAME layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_layers.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS unit TIMEOUT 60)
# A loose sphere in the bar-floor nip: gripped and pressed through the gap, or pushed ahead, as
# the roll crusher's gripping condition tan(alpha/2) < mu says.
ribbonmill_test(test_nip_grip validation test_nip_grip.cpp)
# The Hertz contact on a backing (the mill's compliant trough): static deflection, impacts
# against an RK4 of the series law, the mill's key.
ribbonmill_test(test_backed_contact validation test_backed_contact.cpp)
# The one scheduler of child processes (campaign, chain) and the one status vocabulary.
ribbonmill_test(test_process_pool unit test_process_pool.cpp)
# The chain's typed stages: each stage's spec-written --config resolves as its former key=value
# assignments did, and every key the chain still names is its stage spec's.
ribbonmill_test(test_chain_contract unit test_chain_contract.cpp)
target_link_libraries(test_chain_contract PRIVATE ribbonmill_chain)

# The engine's own tests: what can be checked only on its Bullet side (engine/bullet/), the one
# test folder allowed to include Bullet (test_layers.sh).
# The engine's own tests live with the Bullet adapter they check; built here, with the tests.
add_subdirectory(${PROJECT_SOURCE_DIR}/src/engine/bullet/tests ${CMAKE_CURRENT_BINARY_DIR}/engine_private)

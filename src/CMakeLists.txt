# The library, one target per layer, each linking only the layers it builds on:
#
#   core       parameters and config, random numbers, statistics, CSV tables, the paper's data
#   run        run plumbing: atomic output, progress and interrupts, the scene CLI, campaigns,
#              child processes                                                  (core)
#   engine_data
#              the engine's plain data and closed forms, without Bullet's headers or
#              libraries: formulas, materials, the contact law, ribbon geometry, the
#              feeder's schedule, the bond's law, the mill's and the cell's keys and
#              closed forms                                                     (core)
#   engine     everything behind the Bullet boundary: the world, bodies, contacts, bonds, the
#              mill's geometry                                (engine_data; Bullet PRIVATE)
#   pipeline   the paper's prediction pipeline (sieving, shear sequences, residence time)
#                                                                                (core, run)
#   chain      the prediction simulated end to end: scene runs as child processes, then the
#              pipeline on their outputs (no engine: it runs the scene executables; it
#              builds their configurations from the scenes' Bullet-free specs, which link
#              engine_data only)
#                                           (core, run, pipeline, the scenes' spec headers)
#
# Scenes (scenes/<scene>/) build on these; the renderer (render/) observes the scenes. The
# direction is checked at include level by tests/test_layers.sh (label unit).
add_library(ribbonmill_core STATIC
  core/config.cpp
  core/csv_table.cpp
  core/paper_reference.cpp
  core/stats.cpp
)
target_link_libraries(ribbonmill_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp)
# The paper's reference values are read from the source tree's data/paper by default
# (core/paper_reference.hpp); RIBBONMILL_DATA_DIR in the environment overrides it.
set_source_files_properties(core/paper_reference.cpp PROPERTIES
  COMPILE_DEFINITIONS RIBBONMILL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_library(ribbonmill_run STATIC
  run/campaign.cpp
  run/child_process.cpp
  run/process_pool.cpp
  run/run_io.cpp
  run/run_record.cpp
  run/run_state.cpp
  run/scene_cli.cpp
)
target_link_libraries(ribbonmill_run PUBLIC ribbonmill_core PRIVATE yaml-cpp CLI11::CLI11)

# The engine's files that are data and closed forms only, what the scenes' specs call: compiled
# without Bullet's include path and linking nothing of Bullet, so one of them that includes
# Bullet (or engine/physics_world.hpp, engine/bullet/) does not build, and whatever links only
# this part (the specs, the chain) does not link Bullet (tests/test_layers.sh checks the
# includes too). A file moves here once it holds no Bullet code.
add_library(ribbonmill_engine_data STATIC
  engine/annular_cell_geometry.cpp
  engine/bond_law.cpp
  engine/contact_law.cpp
  engine/feeder.cpp
  engine/formula.cpp
  engine/materials.cpp
  engine/mill_spec.cpp
  engine/ribbon.cpp
)
target_link_libraries(ribbonmill_engine_data PUBLIC ribbonmill_core)

add_library(ribbonmill_engine STATIC
  engine/annular_cell.cpp
  engine/body_state.cpp
  engine/bond.cpp
  engine/bond_kernel.cpp
  engine/bonded_ribbon.cpp
  engine/clump.cpp
  engine/clump_collision.cpp
  engine/contact_probe.cpp
  engine/hertz_contacts.cpp
  engine/mill.cpp
  engine/physics_world.cpp
  engine/prescribed_motion.cpp
  engine/soft_contacts.cpp
  engine/spring_mount.cpp
  engine/sphere_integrator.cpp
  engine/trough_shape.cpp
  engine/world_health.cpp
)
# Bullet is PRIVATE: no public engine header includes it (bodies and shapes are our handles,
# engine/body.hpp), so nothing above the engine compiles with Bullet's headers. The engine's own
# tests, which reach into it through engine/bullet/, link it themselves (src/engine/bullet/tests/).
target_link_libraries(ribbonmill_engine PUBLIC ribbonmill_engine_data ribbonmill_core
  PRIVATE Bullet::Bullet OpenMP::OpenMP_CXX)
# The engine, which holds every per-step loop (bonds, contacts, integration), is optimised at
# -O3 in the default build, not RelWithDebInfo's -O2: GCC then inlines Eigen's fixed-size 3 x 3
# products in the bond kernel and the integrator instead of calling them, and the formula-A
# bend test took 0.76 of the CPU time (5.3 s against 7.0 s, five runs each, alternated).
# Neither level reassociates floating point (no -ffast-math; contraction is off, ../CMakeLists.txt),
# so the results are the same to the bit (the golden digests, tests/test_golden.sh). The rest
# stays at -O2: at -O3 GCC 12 warns falsely (-Wrestrict) in libstdc++'s string code.
# The data part too: the contact law is evaluated on every contact of every step.
foreach(engine ribbonmill_engine_data ribbonmill_engine)
  target_compile_options(${engine} PRIVATE $<$<CONFIG:RelWithDebInfo>:-O3>)
endforeach()

add_library(ribbonmill_pipeline STATIC
  pipeline/fines_fit.cpp
  pipeline/fines_model.cpp
  pipeline/fragment_shape.cpp
  pipeline/pipeline.cpp
  pipeline/residence_time.cpp
  pipeline/shear_sequence.cpp
  pipeline/shear_strain.cpp
  pipeline/shearable.cpp
  pipeline/sieve.cpp
  pipeline/stage_data.cpp
)
target_link_libraries(ribbonmill_pipeline PUBLIC ribbonmill_run PRIVATE yaml-cpp)

add_library(ribbonmill_chain STATIC
  chain/simulated_chain.cpp
  chain/stage_runner.cpp
)
# The scenes' specs (scenes/<scene>/<scene>_spec.*, Bullet-free), which the chain builds in code
# and writes as each stage's --config: never the scenes' libraries or the engine's headers.
target_link_libraries(ribbonmill_chain PUBLIC ribbonmill_pipeline PRIVATE scene_clumped_mill_spec
  scene_bonded_mill_spec scene_drop_spec scene_shear_cell_spec)

foreach(layer core run engine_data engine pipeline chain)
  target_include_directories(ribbonmill_${layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  ribbonmill_warnings(ribbonmill_${layer})
endforeach()

# Every layer, for the tests and tools that use several.
add_library(ribbonmill INTERFACE)
target_link_libraries(ribbonmill INTERFACE ribbonmill_core ribbonmill_run ribbonmill_engine_data
  ribbonmill_engine ribbonmill_pipeline ribbonmill_chain)

# The library, by layer (each may include only its own layer and those listed before it):
#   core/      parameters and config, random numbers, statistics, CSV tables
#   run/       run plumbing: atomic output, progress and interrupts, the scene CLI, campaigns
#   engine/    everything behind the Bullet boundary: the world, materials, bodies, contacts,
#              bonds, the mill's geometry and the feeder
#   pipeline/  the paper's prediction pipeline (sieving, shear sequences, residence time)
#   chain/     the prediction simulated end to end: scene runs as child processes, then the
#              pipeline on their outputs (no Bullet: it runs the scene executables)
# Scenes (scenes/<scene>/) build on these; the renderer (render/) observes the scenes.
add_library(ribbonmill STATIC
  core/config.cpp
  core/csv_table.cpp
  core/paper_reference.cpp
  core/stats.cpp
  run/campaign.cpp
  run/child_process.cpp
  run/process_pool.cpp
  run/run_io.cpp
  run/run_record.cpp
  run/run_state.cpp
  run/scene_cli.cpp
  engine/annular_cell.cpp
  engine/body_state.cpp
  engine/bond.cpp
  engine/bond_kernel.cpp
  engine/bonded_ribbon.cpp
  engine/ribbon.cpp
  engine/soft_contacts.cpp
  engine/sphere_integrator.cpp
  engine/clump.cpp
  engine/clump_collision.cpp
  engine/contact_law.cpp
  engine/contact_probe.cpp
  engine/feeder.cpp
  engine/formula.cpp
  engine/hertz_contacts.cpp
  engine/materials.cpp
  engine/mill.cpp
  engine/physics_world.cpp
  engine/prescribed_motion.cpp
  engine/trough_shape.cpp
  engine/world_health.cpp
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
  chain/simulated_chain.cpp
  chain/stage_runner.cpp
)
target_include_directories(ribbonmill PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ribbonmill PUBLIC Bullet::Bullet Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp CLI11::CLI11 OpenMP::OpenMP_CXX)
# The paper's reference values are read from the source tree's data/paper by default
# (core/paper_reference.hpp); RIBBONMILL_DATA_DIR in the environment overrides it.
set_source_files_properties(core/paper_reference.cpp PROPERTIES
  COMPILE_DEFINITIONS RIBBONMILL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
ribbonmill_warnings(ribbonmill)

# The engine's own tests, on its private side: they include engine/bullet/ and Bullet's headers
# to check what the public API (Eigen and our handles) cannot show: Bullet's compound shape of a
# clump, the contact coefficients Bullet's manifolds carry, and the Bullet pose an Eigen pose
# becomes. Every other test uses the public engine API only (tests/test_layers.sh).
add_executable(test_engine_private
  test_bullet_poses.cpp
  test_clump_compound.cpp
  test_contact_coefficients.cpp
)
target_link_libraries(test_engine_private PRIVATE ribbonmill_engine Bullet::Bullet GTest::gtest
  GTest::gtest_main)
target_include_directories(test_engine_private PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # the shared test rigs
ribbonmill_warnings(test_engine_private)
gtest_discover_tests(test_engine_private PROPERTIES LABELS unit TIMEOUT 900 DISCOVERY_TIMEOUT 60)

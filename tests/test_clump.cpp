// Clump mass properties against the analytic sums of spheres off the centre. The ribbon grids'
// mass properties, against their sums and Bullet's compound shape, are the engine's own test
// (src/engine/bullet/tests/test_clump_compound.cpp).
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "engine/clump.hpp"

namespace rm {
namespace {

TEST(Clump, OffCentreSpheresMoveTheCentreOfMass) {
  // Two spheres of radii 1 and 2 mm on the x axis: centre at the mass-weighted mean.
  const std::vector<Eigen::Vector3d> c = {{0, 0, 0}, {0.003, 0, 0}};
  const MassProperties p = sphereUnionMassProperties(c, {0.001, 0.002}, 1000.0);
  EXPECT_NEAR(p.centre.x(), 0.003 * 8.0 / 9.0, 1e-15);
  const double m1 = 1000.0 * 4.0 / 3.0 * std::numbers::pi * 1e-9;
  const double m2 = 8 * m1;
  const double d1 = 0.003 * 8.0 / 9.0, d2 = 0.003 / 9.0;
  const double iyy = 0.4 * m1 * 1e-6 + 0.4 * m2 * 4e-6 + m1 * d1 * d1 + m2 * d2 * d2;
  EXPECT_NEAR(p.inertia(1, 1), iyy, 1e-12 * iyy);
  EXPECT_NEAR(p.inertia(0, 0), 0.4 * m1 * 1e-6 + 0.4 * m2 * 4e-6, 1e-12 * iyy);
}

}  // namespace
}  // namespace rm

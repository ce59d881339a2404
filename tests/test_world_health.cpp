// The engine's health check (src/engine/world_health.hpp) finds a non-finite or escaped body
// and names it by tag and index; static and kinematic bodies are not its business.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "engine/body_state.hpp"
#include "engine/physics_world.hpp"
#include "engine/world_health.hpp"

namespace rm {
namespace {

TEST(WorldHealth, FindsTheNonFiniteOrEscapedBody) {
  PhysicsWorld world(InteractionSpec{}, SolverSpec{1e-4, 10});
  Shape* s = world.sphereShape(1e-3);
  const Eigen::AlignedBox3d box(Eigen::Vector3d::Constant(-0.1), Eigen::Vector3d::Constant(0.1));
  world.addStatic(s, Eigen::Isometry3d(Eigen::Translation3d(0.5, 0, 0)),
                  BodyInfo{nullptr, Material::Steel, 7, 0});  // outside, but static
  Body* a =
      world.addDynamic(s, 1e-5, Eigen::Vector3d::Constant(1e-12), Eigen::Isometry3d::Identity(),
                       BodyInfo{nullptr, Material::Ribbon, 3, 11});
  EXPECT_FALSE(findUnhealthyBody(world, box).has_value());

  setBodyVelocity(a, bodyState(a).velocity,
                  Eigen::Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 0));
  auto f = findUnhealthyBody(world, box);
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(f->finite);
  EXPECT_EQ(f->tag, 3);
  EXPECT_EQ(f->index, 11);

  setBodyVelocity(a, bodyState(a).velocity, Eigen::Vector3d::Zero());
  setBodyPose(a, Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.2)));
  f = findUnhealthyBody(world, box);
  ASSERT_TRUE(f.has_value());
  EXPECT_TRUE(f->finite);
  EXPECT_DOUBLE_EQ(f->position.z(), -0.2);
}

// The energy audit: a sphere falling freely conserves the audited energy exactly (symplectic
// Euler in uniform gravity, with the mid-step velocity); energy injected from outside the books
// (here its speed doubled, as an unstable step would) is an excess that trips it.
TEST(EnergyAudit, FreeFallBalancesAndInjectedEnergyTrips) {
  PhysicsWorld world(InteractionSpec{}, SolverSpec{1e-4, 10});
  const double m = 1e-5;
  Body* a = world.addDynamic(world.sphereShape(1e-3), m, Eigen::Vector3d::Constant(4e-12),
                             Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.1)),
                             BodyInfo{nullptr, Material::Ribbon, 3, 0},
                             Eigen::Vector3d(0.3, 0, -1.0), Eigen::Vector3d(0, 50, 0));
  EnergyAudit audit;
  // Its energy, and as scale its kinetic energy and its potential above z = 0.
  audit.enter(mechanicalEnergy(world), 0.5 * m * 1.09 + 0.5 * 4e-12 * 2500 + m * 9.81 * 0.1);
  EXPECT_NEAR(mechanicalEnergy(world), 0.5 * m * 1.09 + 0.5 * 4e-12 * 2500 + m * 9.81 * 0.1, 1e-15);
  // The books open with the velocity set, the audit measures the mid-step one: they differ by
  // half a step of gravity's work, m g |v_z| dt / 2, once; after that the balance is exact.
  double first = 0;
  for (int k = 0; k < 200; ++k) {
    audit.beforeStep(world);
    world.step();
    ASSERT_FALSE(audit.afterStep(world, 0.0).has_value()) << "step " << k;
    if (k == 0) first = audit.excess();
    EXPECT_NEAR(audit.excess(), first, 1e-9 * audit.scale()) << "step " << k;
  }
  EXPECT_LE(std::fabs(first), m * 9.81 * 1.0 * 1e-4);
  setBodyVelocity(a, 2 * bodyState(a).velocity, bodyState(a).angular_velocity);
  audit.beforeStep(world);
  world.step();
  const auto excess = audit.afterStep(world, 0.0);
  ASSERT_TRUE(excess.has_value());
  EXPECT_GT(excess->fraction(), kEnergyTolerance);
}

}  // namespace
}  // namespace rm

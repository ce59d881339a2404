// The engine's health check (src/engine/world_health.hpp) finds a non-finite or escaped body
// and names it by tag and index; static and kinematic bodies are not its business.
#include <cmath>
#include <limits>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "engine/physics_world.hpp"
#include "engine/world_health.hpp"

namespace rm {
namespace {

TEST(WorldHealth, FindsTheNonFiniteOrEscapedBody) {
  PhysicsWorld world(InteractionSpec{}, SolverSpec{1e-4, 10});
  btSphereShape s(1e-3);
  const Eigen::AlignedBox3d box(Eigen::Vector3d::Constant(-0.1), Eigen::Vector3d::Constant(0.1));
  btTransform far(btQuaternion::getIdentity(), btVector3(0.5, 0, 0));
  world.addStatic(&s, far, BodyInfo{nullptr, Material::Steel, 7, 0});  // outside, but static
  btRigidBody* a =
      world.addDynamic(&s, 1e-5, btVector3(1e-12, 1e-12, 1e-12), btTransform::getIdentity(),
                       BodyInfo{nullptr, Material::Ribbon, 3, 11});
  EXPECT_FALSE(findUnhealthyBody(world, box).has_value());

  a->setAngularVelocity(btVector3(0, std::numeric_limits<double>::quiet_NaN(), 0));
  auto f = findUnhealthyBody(world, box);
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(f->finite);
  EXPECT_EQ(f->tag, 3);
  EXPECT_EQ(f->index, 11);

  a->setAngularVelocity(btVector3(0, 0, 0));
  a->setCenterOfMassTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -0.2)));
  f = findUnhealthyBody(world, box);
  ASSERT_TRUE(f.has_value());
  EXPECT_TRUE(f->finite);
  EXPECT_DOUBLE_EQ(f->position.z(), -0.2);
}

}  // namespace
}  // namespace rm

// The engine's own side of its body handles (engine/bullet/world.hpp): a body added with an
// Eigen pose is the body Bullet's pose makes, and strongestContacts reads Bullet's manifolds
// into the contact each wanted sphere has with the plate under it.
#include <cmath>
#include <numbers>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "engine/body_state.hpp"
#include "engine/bullet/world.hpp"
#include "engine/contact_probe.hpp"
#include "engine/physics_world.hpp"

namespace rm {
namespace {

constexpr double kR = 0.9e-3;                                                   // m
constexpr double kMass = 4000.0 * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;  // kg
constexpr BodyTag kSphere = 1, kPlate = 2, kOther = 3;

// The Eigen-pose API gives the bodies the Bullet-pose one gives, and strongestContacts finds
// each wanted sphere's contact with the plate under it, at its lowest point, at rest.
TEST(ContactProbe, EigenBodiesAndStrongestContacts) {
  PhysicsWorld world(InteractionSpec{}, SolverSpec{1e-4, 10});
  Shape* plate = world.boxShape(Eigen::Vector3d(0.01, 0.01, 0.005), 1e-5);
  Shape* sphere = world.sphereShape(kR);
  world.addStatic(plate, Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.005)),
                  BodyInfo{nullptr, Material::Steel, kPlate, 7});
  const double I = 0.4 * kMass * kR * kR;
  Eigen::Isometry3d pose(Eigen::Translation3d(0.002, 0, kR));
  pose.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const Body* a = world.addDynamic(sphere, kMass, Eigen::Vector3d::Constant(I), pose,
                                   BodyInfo{nullptr, Material::Ribbon, kSphere, 0, kR});
  const Eigen::Quaterniond q(pose.linear());
  btTransform t;
  t.setOrigin(btVector3(0.002, 0, kR));
  t.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
  EXPECT_TRUE(a->getCenterOfMassTransform() == t);
  Body* moving = world.addDynamic(sphere, kMass, Eigen::Vector3d::Constant(I),
                                  Eigen::Isometry3d(Eigen::Translation3d(0.008, 0, 0.005)),
                                  BodyInfo{nullptr, Material::Ribbon, kOther, 0, kR},
                                  Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(bodyState(moving).velocity, Eigen::Vector3d(1, 2, 3));
  setBodyVelocity(moving, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 4));
  EXPECT_EQ(bodyState(moving).velocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(bodyState(moving).angular_velocity, Eigen::Vector3d(0, 0, 4));
  world.removeBody(moving);
  world.addDynamic(sphere, kMass, Eigen::Vector3d::Constant(I),
                   Eigen::Isometry3d(Eigen::Translation3d(-0.004, 0, kR)),
                   BodyInfo{nullptr, Material::Ribbon, kSphere, 1, kR}, Eigen::Vector3d::Zero());
  for (int k = 0; k < 50; ++k) world.step();
  const auto hits = strongestContacts(world, kSphere, {0, 1});
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].index, 1);
  EXPECT_EQ(hits[0].partner_tag, kPlate);
  EXPECT_EQ(hits[0].partner_index, 7);
  EXPECT_NEAR(hits[0].point.x(), -0.004, 1e-9);
  EXPECT_NEAR(hits[0].point.z(), 0.0, 1e-6);
  EXPECT_NEAR(hits[0].impulse, kMass * 9.81 * 1e-4, 1e-3 * kMass * 9.81 * 1e-4);
  EXPECT_EQ(hits[0].partner_velocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(strongestContacts(world, kSphere, {1, 1}).size(), 2u);
}

}  // namespace
}  // namespace rm

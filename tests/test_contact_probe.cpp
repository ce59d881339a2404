// The engine's contact probe and prescribed motion (src/engine/contact_probe.hpp,
// src/engine/prescribed_motion.hpp) against statics and kinematics whose answer is exact.
#include <cmath>
#include <memory>
#include <numbers>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "engine/body_state.hpp"
#include "engine/bullet/world.hpp"
#include "engine/contact_probe.hpp"
#include "engine/physics_world.hpp"
#include "engine/prescribed_motion.hpp"

namespace rm {
namespace {

constexpr double kR = 0.9e-3;                                                   // m
constexpr double kMass = 4000.0 * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;  // kg
constexpr BodyTag kSphere = 1, kPlate = 2, kOther = 3;

struct Rig {
  explicit Rig(double dt)
      : world(InteractionSpec{}, SolverSpec{dt, 10}, Eigen::Vector3d(0, 0, -9.81)) {
    plate.setMargin(1e-5);
  }
  // A static steel plate with its top face at z = 0, tagged `tag`, index `index`, centred at x.
  void addPlate(BodyTag tag, int index, double x) {
    btTransform t(btQuaternion::getIdentity(), btVector3(x, 0, -0.005));
    addStatic(world, &plate, t, BodyInfo{nullptr, Material::Steel, tag, index});
  }
  void addSphere(double x, double y) {
    btTransform t(btQuaternion::getIdentity(), btVector3(x, y, kR));
    const double I = 0.4 * kMass * kR * kR;
    addDynamic(world, &sphere, kMass, btVector3(I, I, I), t,
               BodyInfo{nullptr, Material::Ribbon, kSphere, 0, kR});
  }
  btSphereShape sphere{kR};
  btBoxShape plate{btVector3(0.01, 0.01, 0.005)};
  PhysicsWorld world;
};

// Spheres resting on plates: each plate carries the weight of the spheres on it, the force on
// the plate points down, and the count is the number of spheres. At rest the solver's normal
// impulse per step is m g dt exactly, so the force is exact to round-off.
TEST(ContactProbe, RestingSpheresWeighOnTheirPlates) {
  for (double dt : {1e-4, 1e-5}) {
    Rig rig(dt);
    rig.addPlate(kPlate, 0, -0.011);
    rig.addPlate(kPlate, 1, 0.011);
    rig.addPlate(kOther, 0, 0.04);  // not probed
    rig.addSphere(-0.012, 0.0);
    rig.addSphere(-0.008, 0.002);
    rig.addSphere(0.012, 0.0);
    rig.addSphere(0.04, 0.0);  // on the kOther plate
    ContactProbe probe(kPlate, {kSphere}, 2);
    for (int k = 0; k < 200; ++k) {
      rig.world.step();
      probe.measure(rig.world);
    }
    const double w = kMass * 9.81;
    EXPECT_EQ(probe.reading(0).contacts, 2) << dt;
    EXPECT_EQ(probe.reading(1).contacts, 1) << dt;
    EXPECT_NEAR(probe.reading(0).normal_force, 2 * w, 1e-9 * w) << dt;
    EXPECT_NEAR(probe.reading(1).force.z(), -w, 1e-9 * w) << dt;
    EXPECT_NEAR(probe.reading(1).force.x(), 0, 1e-9 * w) << dt;
    EXPECT_EQ(probe.total().contacts, 3);
    // Plate 0 carries two equal weights at x = -12 and -8 mm: their centre is at -10 mm.
    EXPECT_NEAR(probe.reading(0).partner_centre.x(), -0.010, 1e-9);
    EXPECT_NEAR(probe.reading(0).partner_centre.y(), 0.001, 1e-9);
    // Probing the other way round: the spheres feel the plates' support.
    ContactProbe spheres(kSphere, {kPlate, kOther}, 1);
    spheres.measure(rig.world);
    EXPECT_EQ(spheres.reading(0).contacts, 4);  // all four spheres carry index 0
    EXPECT_NEAR(spheres.reading(0).force.z(), 4 * w, 1e-9 * w);
  }
}

TEST(ContactProbe, RefusesAnEmptyProbe) {
  EXPECT_THROW(ContactProbe(kPlate, {}, 1), std::invalid_argument);
  EXPECT_THROW(ContactProbe(kPlate, {kSphere}, 0), std::invalid_argument);
}

// A kinematic body on a prescribed path has, after each step, the velocity of the path over
// the step before, and sits at the path's start-of-step pose.
TEST(PrescribedMotion, KinematicVelocityFollowsThePath) {
  const double dt = 1e-4, omega = 5.0, v = 0.3;
  PhysicsWorld world(InteractionSpec{}, SolverSpec{dt, 10});
  btCapsuleShapeX bar(0.01, 0.1);
  Body* body = addKinematic(world, &bar, btTransform::getIdentity(),
                            BodyInfo{nullptr, Material::Steel, kOther, 0});
  // Slides along y at v while turning about x at omega.
  PrescribedMotion m(body, [&](double t) {
    Eigen::Isometry3d p(Eigen::AngleAxisd(omega * t, Eigen::Vector3d::UnitX()));
    p.translation() = Eigen::Vector3d(0, v * t, 0);
    return p;
  });
  m.place(0.0, dt);
  for (int k = 0; k < 50; ++k) {
    const double t = k * dt;
    m.drive(t);
    world.step();
    const btVector3 x = body->getWorldTransform().getOrigin();
    EXPECT_NEAR(x.y(), v * t, 1e-12) << k;
    EXPECT_NEAR(body->getLinearVelocity().y(), v, 1e-9) << k;
    EXPECT_NEAR(body->getAngularVelocity().x(), omega, 1e-6) << k;
  }
  Body* notKinematic = nullptr;
  EXPECT_THROW(PrescribedMotion(notKinematic, [](double) { return Eigen::Isometry3d(); }),
               std::invalid_argument);
}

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

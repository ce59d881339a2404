// The engine's contact probe and prescribed motion (src/engine/contact_probe.hpp,
// src/engine/prescribed_motion.hpp) against statics and kinematics whose answer is exact.
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/body_state.hpp"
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
      : world(InteractionSpec{}, SolverSpec{dt, 10}, Eigen::Vector3d(0, 0, -9.81)),
        sphere(world.sphereShape(kR)),
        plate(world.boxShape(Eigen::Vector3d(0.01, 0.01, 0.005), 1e-5)) {}
  // A static steel plate with its top face at z = 0, tagged `tag`, index `index`, centred at x.
  void addPlate(BodyTag tag, int index, double x) {
    world.addStatic(plate, Eigen::Isometry3d(Eigen::Translation3d(x, 0, -0.005)),
                    BodyInfo{nullptr, Material::Steel, tag, index});
  }
  void addSphere(double x, double y) {
    const double I = 0.4 * kMass * kR * kR;
    world.addDynamic(sphere, kMass, Eigen::Vector3d(I, I, I),
                     Eigen::Isometry3d(Eigen::Translation3d(x, y, kR)),
                     BodyInfo{nullptr, Material::Ribbon, kSphere, 0, kR});
  }
  PhysicsWorld world;
  Shape* sphere;  // the world's
  Shape* plate;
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
  // A bar; nothing touches it, so its shape and axis play no part.
  Body* body = world.addKinematic(world.capsuleShape(0.01, 0.1), Eigen::Isometry3d::Identity(),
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
    const BodyState s = bodyState(body);
    EXPECT_NEAR(s.pose.translation().y(), v * t, 1e-12) << k;
    EXPECT_NEAR(s.velocity.y(), v, 1e-9) << k;
    EXPECT_NEAR(s.angular_velocity.x(), omega, 1e-6) << k;
  }
  Body* notKinematic = nullptr;
  EXPECT_THROW(PrescribedMotion(notKinematic, [](double) { return Eigen::Isometry3d(); }),
               std::invalid_argument);
}

}  // namespace
}  // namespace rm

// Formula A ribbon spheres and a steel floor in a PhysicsWorld: the rig of the contact tests on
// both sides of the engine (tests/test_contact_laws.cpp on the public API,
// src/engine/bullet/tests/test_contact_coefficients.cpp on Bullet's manifolds).
#pragma once

#include <numbers>

#include <Eigen/Dense>

#include "engine/physics_world.hpp"

namespace rm::test {

constexpr double kRadius = 0.9e-3;   // m, formula A sphere
constexpr double kDensity = 4000.0;  // kg/m^3
constexpr BodyTag kSphereTag = 1;    // the rig's test bodies
constexpr BodyTag kFloorTag = 2;
inline const double kMass =
    kDensity * 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius;  // kg
inline const double kInertia = 0.4 * kMass * kRadius * kRadius;             // kg m^2

// dt: the world's step (s), 10 substeps at most.
struct SphereFloorRig {
  explicit SphereFloorRig(double dt, const Eigen::Vector3d& gravity = Eigen::Vector3d::Zero())
      : world(InteractionSpec{}, SolverSpec{dt, 10}, gravity), sphere(world.sphereShape(kRadius)) {}
  Body* addSphere(const Eigen::Vector3d& at, const Eigen::Vector3d& v, int id) {
    return world.addDynamic(sphere, kMass, Eigen::Vector3d::Constant(kInertia),
                            Eigen::Isometry3d(Eigen::Translation3d(at)),
                            BodyInfo{nullptr, Material::Ribbon, kSphereTag, id, kRadius}, v);
  }
  // A steel floor whose top face is the plane z = 0.
  void addSteelFloor() {
    world.addStatic(world.boxShape(Eigen::Vector3d(0.05, 0.05, 0.01), 1e-4),
                    Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.01)),
                    BodyInfo{nullptr, Material::Steel, kFloorTag});
  }
  PhysicsWorld world;
  Shape* sphere;  // the world's
};

}  // namespace rm::test

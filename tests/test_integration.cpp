// The engine's orientation update by series (SolverSpec::series_integration) against Bullet's
// own and against the closed form of a free rigid rotation.
#include <cmath>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "engine/bullet/world.hpp"
#include "engine/physics_world.hpp"

namespace rm {
namespace {

struct Spinner {
  btTransform pose;
  btVector3 velocity, spin;
};

// A free body (no gravity, nothing to touch) flying and spinning for `steps` steps.
Spinner spin(bool series, const btVector3& inertia, const btVector3& w, int steps,
             double dt = 5e-6) {
  SolverSpec solver{dt, 10};
  solver.swept_aabbs = false;
  solver.series_integration = series;
  PhysicsWorld world(InteractionSpec{}, solver, Eigen::Vector3d(0, 0, 0));
  btSphereShape shape(0.9e-3);
  Body* body = addDynamic(world, &shape, 1.2e-5, inertia, btTransform::getIdentity(),
                          BodyInfo{nullptr, Material::Ribbon, 1, 0});
  body->setLinearVelocity(btVector3(0.3, -1.2, 2.0));
  body->setAngularVelocity(w);
  for (int i = 0; i < steps; ++i) world.step();
  return {body->getWorldTransform(), body->getLinearVelocity(), body->getAngularVelocity()};
}

double angleBetween(const btQuaternion& a, const btQuaternion& b) {
  return 2 * std::acos(std::min(1.0, std::fabs(a.dot(b))));
}

TEST(SeriesIntegration, ASpinningSphereTurnsByItsRateTimesTheTime) {
  // 2,000 rad/s about an oblique axis (half angle per step 0.005 rad): 10,000 steps turn it
  // by 100 rad about that axis. Each step's series is exact to rounding, so the error is
  // rounding accumulated over the steps (1e-16 each), far under the 1e-9 asserted.
  const btVector3 w = btVector3(1, 2, -2).normalized() * 2000;
  const double I = 3.9e-12;
  const Spinner s = spin(true, btVector3(I, I, I), w, 10000);
  const btQuaternion exact(w.normalized(), 2000 * 10000 * 5e-6);
  EXPECT_LT(angleBetween(s.pose.getRotation(), exact), 1e-9);
  const btVector3 x = btVector3(0.3, -1.2, 2.0) * (10000 * 5e-6);
  // 10,000 additions to coordinates under 0.1 m, each rounded by at most ulp(0.1) = 1.4e-17.
  EXPECT_LT((s.pose.getOrigin() - x).length(), 10000 * 1.4e-17 * std::sqrt(3.0));
  // The inertia tensor's update is skipped for a sphere: it must still be its diagonal.
  const Spinner bullet = spin(false, btVector3(I, I, I), w, 10000);
  EXPECT_LT(angleBetween(s.pose.getRotation(), bullet.pose.getRotation()), 1e-9);
}

TEST(SeriesIntegration, AnAnisotropicBodyAndAFastSpinFollowBulletsPath) {
  // A body of unequal inertia keeps its inertia update (and Bullet's gyroscopic torque): its
  // motion, not a plain rotation, must match Bullet's path to rounding growth.
  const btVector3 w(300, -150, 80);
  const Spinner s = spin(true, btVector3(1e-12, 2e-12, 4e-12), w, 4000);
  const Spinner b = spin(false, btVector3(1e-12, 2e-12, 4e-12), w, 4000);
  EXPECT_LT(angleBetween(s.pose.getRotation(), b.pose.getRotation()), 1e-9);
  EXPECT_LT((s.spin - b.spin).length(), 1e-6 * w.length());
  // Half an angle above 0.02 rad per step goes to Bullet's own update: identical.
  const btVector3 fast = btVector3(0, 0, 1) * 1e4;
  const Spinner f = spin(true, btVector3(4e-12, 4e-12, 4e-12), fast, 100);
  const Spinner g = spin(false, btVector3(4e-12, 4e-12, 4e-12), fast, 100);
  EXPECT_EQ(angleBetween(f.pose.getRotation(), g.pose.getRotation()), 0.0);
}

}  // namespace
}  // namespace rm

// The engine's orientation update by series (SolverSpec::series_integration) against Bullet's
// own and against the closed form of a free rigid rotation.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "engine/body_state.hpp"
#include "engine/physics_world.hpp"

namespace rm {
namespace {

struct Spinner {
  Eigen::Vector3d position;
  Eigen::Matrix3d basis;  // the body's rotation matrix as the world holds it
  Eigen::Quaterniond rotation;
  Eigen::Vector3d velocity, spin;
};

// A free body (no gravity, nothing to touch) flying and spinning for `steps` steps.
Spinner spin(bool series, const Eigen::Vector3d& inertia, const Eigen::Vector3d& w, int steps,
             double dt = 5e-6) {
  SolverSpec solver{dt, 10};
  solver.swept_aabbs = false;
  solver.series_integration = series;
  PhysicsWorld world(InteractionSpec{}, solver, Eigen::Vector3d(0, 0, 0));
  Body* body = world.addDynamic(
      world.sphereShape(0.9e-3), 1.2e-5, inertia, Eigen::Isometry3d::Identity(),
      BodyInfo{nullptr, Material::Ribbon, 1, 0}, Eigen::Vector3d(0.3, -1.2, 2.0), w);
  for (int i = 0; i < steps; ++i) world.step();
  const BodyState s = bodyState(body);
  return {s.pose.translation(), s.pose.linear(), Eigen::Quaterniond(s.pose.linear()), s.velocity,
          s.angular_velocity};
}

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2 * std::acos(std::min(1.0, std::fabs(a.dot(b))));
}

TEST(SeriesIntegration, ASpinningSphereTurnsByItsRateTimesTheTime) {
  // 2,000 rad/s about an oblique axis (half angle per step 0.005 rad): 10,000 steps turn it
  // by 100 rad about that axis. Each step's series is exact to rounding, so the error is
  // rounding accumulated over the steps (1e-16 each), far under the 1e-9 asserted.
  const Eigen::Vector3d w = Eigen::Vector3d(1, 2, -2).normalized() * 2000;
  const double I = 3.9e-12;
  const Spinner s = spin(true, Eigen::Vector3d(I, I, I), w, 10000);
  const Eigen::Quaterniond exact(Eigen::AngleAxisd(2000 * 10000 * 5e-6, w.normalized()));
  EXPECT_LT(angleBetween(s.rotation, exact), 1e-9);
  const Eigen::Vector3d x = Eigen::Vector3d(0.3, -1.2, 2.0) * (10000 * 5e-6);
  // 10,000 additions to coordinates under 0.1 m, each rounded by at most ulp(0.1) = 1.4e-17.
  EXPECT_LT((s.position - x).norm(), 10000 * 1.4e-17 * std::sqrt(3.0));
  // The inertia tensor's update is skipped for a sphere: it must still be its diagonal.
  const Spinner bullet = spin(false, Eigen::Vector3d(I, I, I), w, 10000);
  EXPECT_LT(angleBetween(s.rotation, bullet.rotation), 1e-9);
}

TEST(SeriesIntegration, TheBasisStaysARotationOverAMillionSteps) {
  // The series turns the basis matrix itself. A steady spin rounds the same way every step,
  // so R^T R - I grows by up to ~1e-16 a step until the periodic reorthonormalisation (every
  // 256 steps) resets it: at most ~3e-14 at any time, where without it 10^6 steps reached
  // 1e-10. 1e-12 is asserted. The 10^4 rad turned stay on the closed form to 1e-8 rad:
  // rounding of the angle itself (1e4 * 1e-16) plus a step's rounding per step.
  const Eigen::Vector3d w = Eigen::Vector3d(-3, 1, 2).normalized() * 2000;
  const double I = 3.9e-12;
  const int steps = 3908 * 256;  // 10^6 and more; the last reorthonormalisation 255 steps back
  const Spinner s = spin(true, Eigen::Vector3d(I, I, I), w, steps);
  EXPECT_LT((s.basis.transpose() * s.basis - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(s.basis.determinant(), 1.0, 1e-12);
  const Eigen::Quaterniond exact(Eigen::AngleAxisd(2000 * steps * 5e-6, w.normalized()));
  EXPECT_LT(angleBetween(s.rotation, exact), 1e-8);
}

TEST(SeriesIntegration, AnAnisotropicBodyAndAFastSpinFollowBulletsPath) {
  // A body of unequal inertia keeps its inertia update (and Bullet's gyroscopic torque): its
  // motion, not a plain rotation, must match Bullet's path to rounding growth.
  const Eigen::Vector3d w(300, -150, 80);
  const Spinner s = spin(true, Eigen::Vector3d(1e-12, 2e-12, 4e-12), w, 4000);
  const Spinner b = spin(false, Eigen::Vector3d(1e-12, 2e-12, 4e-12), w, 4000);
  EXPECT_LT(angleBetween(s.rotation, b.rotation), 1e-9);
  EXPECT_LT((s.spin - b.spin).norm(), 1e-6 * w.norm());
  // Half an angle above 0.02 rad per step goes to Bullet's own update: identical.
  const Eigen::Vector3d fast = Eigen::Vector3d(0, 0, 1) * 1e4;
  const Spinner f = spin(true, Eigen::Vector3d(4e-12, 4e-12, 4e-12), fast, 100);
  const Spinner g = spin(false, Eigen::Vector3d(4e-12, 4e-12, 4e-12), fast, 100);
  EXPECT_EQ(angleBetween(f.rotation, g.rotation), 0.0);
}

}  // namespace
}  // namespace rm

// Contact laws of the Bullet adapter at millimetre scale: free fall, restitution (sphere-plane
// and sphere-sphere) at three time steps, a sphere struck by a moving bar and by the mill's
// rotating bar. These re-measure the facts physics_world.cpp's thresholds rely on; that the pair
// table sets each of Bullet's contact coefficients is the engine's own test
// (src/engine/bullet/tests/test_contact_coefficients.cpp).
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "clumped_mill/first_impact.hpp"
#include "engine/body_state.hpp"
#include "engine/mill.hpp"
#include "engine/physics_world.hpp"
#include "sphere_floor_rig.hpp"
#include "world_health.hpp"

namespace rm {
namespace {

using namespace rm::test;  // kRadius, kMass, kInertia, the tags
using Rig = SphereFloorRig;

Eigen::Vector3d velocity(const Body* b) {
  return bodyState(b).velocity;
}

class TimeSteps : public ::testing::TestWithParam<double> {};

// A sphere released in the mill at 2.5 m/s downward reaches the trough bottom at
// sqrt(v0^2 + 2 g h). The first step with a contact impulse starts from the velocity the
// sphere had at the end of the previous step, at most one step before touching, so the
// recorded speed is low by at most g dt (semi-implicit Euler is exact in velocity).
TEST_P(TimeSteps, FreeFallToTroughBottom) {
  const double dt = GetParam();
  const double g = 9.81;
  Rig rig(dt, Eigen::Vector3d(0, 0, -g));
  MillSpec ms;
  Mill mill(ms, rig.world, 0.0);
  // Keep the bars out of the way: sphere at x = 0, bars far from the vertical through y = 0.01?
  // Instead drop beside the bars' sweep: the sphere falls at y = 0, and the bars are parked
  // (not driven), with bar 0 at 45 deg, so none crosses the vertical line in 0.15 s.
  const double z0 = ms.troughRadius() + 0.001 + kRadius;
  const double v0 = 2.5;
  Body* s = rig.addSphere(Eigen::Vector3d(0, 0, z0), Eigen::Vector3d(0, 0, -v0), 0);
  std::vector<char> wanted = {1};
  double before = 0;
  bool hit = false;
  for (int n = 0; n < static_cast<int>(1.0 / dt) && !hit; ++n) {
    before = velocity(s).norm();
    rig.world.step();
    const auto hits = scanRibbonContacts(rig.world, wanted);
    if (!hits.empty()) {
      EXPECT_EQ(hits[0].partner, Partner::Trough);
      hit = true;
    }
  }
  ASSERT_TRUE(hit);
  const double h = z0 - (-ms.troughRadius() + kRadius);
  const double expected = std::sqrt(v0 * v0 + 2 * g * h);
  EXPECT_LE(before, expected + 1e-9);
  EXPECT_GE(before, expected - g * dt - 1e-9);
  EXPECT_TRUE(
      testing::worldHealthy(rig.world, Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1)));
}

// Rebound over approach speed for a sphere hitting steel (e = 0.4) with gravity off, so that
// the ratio is the contact law alone. Sequential impulses with split-impulse penetration
// recovery set the separating normal velocity to e times the approach velocity exactly;
// the tolerance allows the solver's convergence (1e-3 relative).
TEST_P(TimeSteps, SpherePlaneRestitution) {
  const double dt = GetParam();
  Rig rig(dt);
  rig.addSteelFloor();
  for (double vin : {0.5, 2.5, 4.0}) {
    Body* s = rig.addSphere(Eigen::Vector3d(0, 0, kRadius + 2e-4), Eigen::Vector3d(0, 0, -vin), 0);
    for (int n = 0; n < static_cast<int>(2e-3 / dt); ++n) rig.world.step();
    EXPECT_NEAR(velocity(s).z() / vin, 0.4, 1e-3) << "v_in " << vin << " dt " << dt;
    EXPECT_NEAR(velocity(s).x(), 0.0, 1e-9);
    rig.world.removeBody(s);
  }
}

// Two equal ribbon spheres head-on at +-1 m/s (e = 0.3): they separate at -+0.3 m/s.
TEST_P(TimeSteps, SphereSphereRestitution) {
  const double dt = GetParam();
  Rig rig(dt);
  Body* a = rig.addSphere(Eigen::Vector3d(-kRadius - 1e-4, 0, 0), Eigen::Vector3d(1, 0, 0), 0);
  Body* b = rig.addSphere(Eigen::Vector3d(kRadius + 1e-4, 0, 0), Eigen::Vector3d(-1, 0, 0), 1);
  for (int n = 0; n < static_cast<int>(2e-3 / dt); ++n) rig.world.step();
  EXPECT_NEAR(velocity(a).x(), -0.3, 1e-3);
  EXPECT_NEAR(velocity(b).x(), 0.3, 1e-3);
  // Momentum is conserved to round-off.
  EXPECT_NEAR(velocity(a).x() + velocity(b).x(), 0.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Dt, TimeSteps, ::testing::Values(1e-4, 1e-5, 1e-6));

// A sphere at rest struck head-on by a kinematic bar moving at V leaves at (1 + e) V: the bar
// is infinitely massive. Bullet places the bar at its end-of-step pose, already inside the
// sphere; with Baumgarte correction the sphere left at ~1.5 V (e = 0.4), with split impulse
// it must be exactly 1.4 V.
TEST_P(TimeSteps, SphereStruckByMovingBarLeavesAtOnePlusEBarSpeed) {
  const double dt = GetParam();
  Rig rig(dt);
  // The bar along x: the world's capsule (along y) turned a quarter about z.
  Eigen::Isometry3d t(Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()));
  t.translation() = Eigen::Vector3d(0, -0.01 - kRadius - 2e-4, 0);
  Body* k = rig.world.addKinematic(rig.world.capsuleShape(0.01, 0.1), t,
                                   BodyInfo{nullptr, Material::Steel, mill_tag::bar, 0});
  Body* s = rig.addSphere(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0), 0);
  const double V = 0.92;  // m/s, the bars' speed at 50 rpm
  double time = 0;
  for (int n = 0; n < static_cast<int>(3e-3 / dt); ++n) {
    time += dt;
    Eigen::Isometry3d next = t;
    next.translation() = t.translation() + Eigen::Vector3d(0, V * time, 0);
    PhysicsWorld::setKinematicPose(k, next);
    rig.world.step();
  }
  EXPECT_NEAR(velocity(s).y() / V, 1.4, 2e-3);
  EXPECT_NEAR(velocity(s).z(), 0.0, 1e-9);
}

// The mill's rotating bar gives a sphere resting in its path (gravity off) a normal speed of
// (1 + e) times the bar's surface speed along the contact normal.
TEST(ContactLaws, RotatingMillBarStrike) {
  const double dt = 1e-5;
  Rig rig(dt);
  MillSpec ms;
  ms.initial_phase_deg = 80.0;  // bar 0 at 80 deg, moving counter-clockwise towards 90 deg
  Mill mill(ms, rig.world, 0.0);
  const double a = 90.0 * M_PI / 180.0;
  Body* s = rig.addSphere(
      Eigen::Vector3d(0, ms.bar_centre_radius * std::cos(a), ms.bar_centre_radius * std::sin(a)),
      Eigen::Vector3d(0, 0, 0), 0);
  std::vector<char> wanted = {1};
  double time = 0;
  bool struck = false;
  Eigen::Vector3d normal(0, 0, 0);
  double surfaceNormalSpeed = 0;
  for (int n = 0; n < 40000 && !struck; ++n) {
    mill.driveBars(time);
    rig.world.step();
    time += dt;
    const auto hits = scanRibbonContacts(rig.world, wanted);
    if (!hits.empty()) {
      struck = true;
      const Eigen::Vector2d c = ms.barCentre(0, time);
      const Eigen::Vector3d p = bodyState(s).pose.translation();
      const Eigen::Vector3d n3 =
          Eigen::Vector3d(0, -c.x(), -c.y()) + Eigen::Vector3d(0, p.y(), p.z());
      normal = Eigen::Vector3d(0, n3.y(), n3.z()).normalized();
      surfaceNormalSpeed = hits[0].partner_velocity.dot(Eigen::Vector3d(0, normal.y(), normal.z()));
    }
  }
  ASSERT_TRUE(struck);
  for (int n = 0; n < 200; ++n) {  // let the contact finish
    mill.driveBars(time);
    rig.world.step();
    time += dt;
  }
  EXPECT_NEAR(velocity(s).dot(normal) / surfaceNormalSpeed, 1.4, 5e-3);
}

}  // namespace
}  // namespace rm

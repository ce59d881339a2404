// Thornton's elastic - perfectly plastic contact (engine/contact_law.hpp, yield_pressure > 0):
// the law against its own closed forms, on the program's sphere integrator and through the
// world's Hertz contacts.
//
// Closed forms (Thornton 1997, J. Appl. Mech. 64, 383-386), for a sphere of mass m* striking a
// rigid plane head on at V_i with no damping (restitution 1) and no friction:
//   - the yield speed V_y, at which the largest overlap is d_y: 1/2 m* V_y^2 = 8/15 E* sqrt(R*)
//     d_y^(5/2);
//   - the largest overlap d_m from the energy balance 1/2 m* V_i^2 = W_y + F_y (d_m - d_y) +
//     1/2 k_p (d_m - d_y)^2, W_y = 1/2 m* V_y^2, k_p = pi p_y R*, and the peak force
//     F_y + k_p (d_m - d_y);
//   - the restitution, the rebound's elastic energy 8/15 E* sqrt(R_p) (d_m - d_p)^(5/2) over the
//     impact's, which Thornton's paper gives as
//     e = sqrt(6 sqrt(3) / 5) sqrt(1 - (V_y/V_i)^2 / 6)
//         (V_y/V_i / (V_y/V_i + 2 sqrt(6/5 - (V_y/V_i)^2 / 5)))^(1/4).
//     The test evaluates both, and asserts they agree to 1e-9: the law's unloading curve is
//     the paper's.
// Tolerances, fixed from the numerics before running: as for the elastic law (test_contact_law),
// symplectic Euler holds an oscillation's energy to O((w dt)^2) <= 0.4 % at 50 steps or more per
// contact; the law is continuous with a kink at d_y and at the turn, each crossed within a step,
// an O(dt^2) error per crossing. Speeds and peaks are held to 1 %.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "hertz_closed_form.hpp"

#include "engine/body_state.hpp"
#include "engine/contact_law.hpp"
#include "engine/materials.hpp"
#include "engine/physics_world.hpp"
#include "engine/sphere_integrator.hpp"

namespace rm {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 0.9e-3;  // m, formula A sphere
constexpr double kRho = 4000.0;     // kg/m^3, formula A
// Pa: the paper's A bond strength, the lowest yield pressure a compact of that strength could
// have (its compressive strength as the limiting pressure).
constexpr double kYield = 2.9e6;

double sphereMass() {
  return kRho * 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius;
}

// Ribbon on steel, elastic (restitution 1), frictionless, plastic at p_y.
HertzMindlinLaw plasticLaw(double yieldPressure, double restitution = 1.0, double friction = 0.0) {
  ContactPairSpec pair;
  pair.restitution = restitution;
  pair.sliding_friction = friction;
  pair.rolling_friction = 0;
  pair.yield_pressure = yieldPressure;
  MaterialSpec ribbon = materialProperties(Material::Ribbon);
  ribbon.density = kRho;
  return HertzMindlinLaw::between(ribbon, materialProperties(Material::Steel), pair);
}

// m/s, Thornton's yield speed of a sphere on a plane (the law's R* = r, m* = m).
double yieldSpeed(const HertzMindlinLaw& law) {
  const YieldPoint y = yieldPoint(law.e_star, kRadius, law.yield_pressure);
  const double wy = 8.0 / 15.0 * law.e_star * std::sqrt(kRadius) * std::pow(y.overlap, 2.5);
  return std::sqrt(2.0 * wy / sphereMass());
}

double thorntonRestitution(double vy, double vi) {
  const double q = vy / vi;
  return std::sqrt(6.0 * std::sqrt(3.0) / 5.0) * std::sqrt(1.0 - q * q / 6.0) *
         std::pow(q / (q + 2.0 * std::sqrt(6.0 / 5.0 - q * q / 5.0)), 0.25);
}

struct Impact {
  double overlap = 0, force = 0;  // m, N: largest
  double restitution = 0;         // rebound speed over impact speed
};

// The closed forms above, from the law's curves directly.
Impact closedForm(const HertzMindlinLaw& law, double vi) {
  const double m = sphereMass();
  const YieldPoint y = yieldPoint(law.e_star, kRadius, law.yield_pressure);
  const double vy = yieldSpeed(law);
  const double wy = 0.5 * m * vy * vy;
  const double kp = kPi * law.yield_pressure * kRadius;
  // 1/2 kp x^2 + F_y x - (1/2 m vi^2 - W_y) = 0, x = d_m - d_y.
  const double rest = 0.5 * m * vi * vi - wy;
  const double x = (-y.force + std::sqrt(y.force * y.force + 2 * kp * rest)) / kp;
  Impact c;
  c.overlap = y.overlap + x;
  c.force = y.force + kp * x;
  const double ap2 = (2 * c.force + y.force) / (2 * kPi * law.yield_pressure);
  const double rp = 4 * law.e_star * std::pow(ap2, 1.5) / (3 * c.force);
  const double de = std::pow(3 * c.force / (4 * law.e_star * std::sqrt(rp)), 2.0 / 3.0);
  const double we = 8.0 / 15.0 * law.e_star * std::sqrt(rp) * std::pow(de, 2.5);
  c.restitution = std::sqrt(we / (0.5 * m * vi * vi));
  return c;
}

// A sphere striking the plane z = 0 at vi on the program's integrator, `steps` steps over the
// elastic contact's duration at that speed (the plastic one is longer: more steps).
Impact simulate(const HertzMindlinLaw& law, double vi, int steps) {
  const double dt = testing::hertz(law.e_star, kRadius, sphereMass(), vi).duration / steps;
  SphereBodies s;
  s.add(Vector3d(0, 0, kRadius + 1e-7), kRadius, kRho, Vector3d(0, 0, -vi));
  ContactHistory h;
  Impact out;
  for (int step = 0; step < 10'000'000; ++step) {
    ContactPoint c;
    c.overlap = kRadius - s.position[0].z();
    if (out.overlap > 0 && c.overlap <= 0) break;  // out of contact, on the way up
    c.normal = Vector3d::UnitZ();
    c.r_star = kRadius;
    c.m_star = s.mass[0];
    c.velocity = s.velocity[0];
    const ContactForce f = hertzMindlin(law, c, h, dt);
    s.force[0] += f.force;
    out.overlap = std::max(out.overlap, c.overlap);
    out.force = std::max(out.force, f.normal);
    integrate(s, Vector3d::Zero(), dt);
  }
  out.restitution = s.velocity[0].z() / vi;
  return out;
}

TEST(PlasticContact, TheYieldPointIsWhereHertzsPressureReachesIt) {
  const HertzMindlinLaw law = plasticLaw(kYield);
  const YieldPoint y = yieldPoint(law.e_star, kRadius, kYield);
  // Hertz's largest pressure at d_y: 3 F / (2 pi a^2), a = sqrt(R* d_y).
  EXPECT_NEAR(3 * y.force / (2 * kPi * kRadius * y.overlap), kYield, 1e-9 * kYield);
  std::printf("A sphere on steel, p_y %.1f MPa: d_y %.3g m, F_y %.3g N, V_y %.3g m/s\n",
              kYield * 1e-6, y.overlap, y.force, yieldSpeed(law));
}

// The closed form of the restitution from the law's own curves is Thornton's printed formula.
TEST(PlasticContact, TheUnloadingCurveIsThorntons) {
  const HertzMindlinLaw law = plasticLaw(kYield);
  const double vy = yieldSpeed(law);
  for (const double ratio : {1.0001, 2.0, 10.0, 185.0, 1000.0}) {
    EXPECT_NEAR(closedForm(law, ratio * vy).restitution, thorntonRestitution(vy, ratio * vy), 1e-9)
        << "V_i / V_y " << ratio;
  }
}

// Loading, unloading and reloading through the law by hand: continuous at d_y and at the turn,
// no force left at the dent's depth, back on the loading line past the largest overlap.
TEST(PlasticContact, TheCurvesMeetWhereTheyShould) {
  const HertzMindlinLaw law = plasticLaw(kYield);
  const YieldPoint y = yieldPoint(law.e_star, kRadius, kYield);
  ContactPoint c;
  c.r_star = kRadius;
  c.m_star = sphereMass();
  auto force = [&](double d, ContactHistory& h) {
    c.overlap = d;
    return hertzMindlin(law, c, h, 1e-7).normal;
  };
  ContactHistory h;
  // Just below and above d_y: the same force to first order.
  EXPECT_NEAR(force(y.overlap * (1 - 1e-9), h), y.force, 1e-6 * y.force);
  EXPECT_NEAR(force(y.overlap * (1 + 1e-9), h), y.force, 1e-6 * y.force);
  const double dm = 100 * y.overlap;
  c.overlap = dm;
  const ContactForce atTurn = hertzMindlin(law, c, h, 1e-7);
  const double fm = atTurn.normal;
  EXPECT_NEAR(fm, y.force + kPi * kYield * kRadius * (dm - y.overlap), 1e-12 * fm);
  // While yielding, the contact holds the energy of the curve it would unload on (the rest
  // went into the flow), and its contact radius is the loading one, a^2 = R* d.
  const double held = contactEnergy(law, c, atTurn, h.xi);
  ContactHistory probe = h;
  double released = 0;  // J, the work the unloading curve gives back from d_m to the dent
  const int n = 100000;
  for (int i = 0; i < n; ++i) released += force(dm * (1 - (i + 0.5) / n), probe) * dm / n;
  EXPECT_NEAR(held, released, 1e-6 * held);
  EXPECT_NEAR(atTurn.elastic_radius * atTurn.elastic_overlap, kRadius * dm, 1e-9 * kRadius * dm);
  // Unloading: below the loading line, zero at and under the dent.
  const double half = force(0.9 * dm, h);
  EXPECT_GT(half, 0.0);
  EXPECT_LT(half, y.force + kPi * kYield * kRadius * (0.9 * dm - y.overlap));
  EXPECT_NEAR(force(dm * (1 - 1e-12), h), fm, 1e-6 * fm);
  EXPECT_EQ(force(0.05 * y.overlap, h), 0.0) << "the dent is far deeper than d_y / 20";
  // Reloading past d_m: the loading line again.
  EXPECT_NEAR(force(1.1 * dm, h), y.force + kPi * kYield * kRadius * (1.1 * dm - y.overlap),
              1e-9 * fm);
  // A contact that opens forgets its dent.
  force(-1e-9, h);
  EXPECT_EQ(h.max_overlap, 0.0);
  EXPECT_EQ(h.xi, Vector3d::Zero());
}

// Below its yield point the plastic law is Hertz's, to the bit.
TEST(PlasticContact, BelowYieldItIsTheElasticLaw) {
  const HertzMindlinLaw elastic = plasticLaw(0, 0.4, 0.5), plastic = plasticLaw(1e9, 0.4, 0.5);
  ContactPoint c;
  c.r_star = kRadius;
  c.m_star = sphereMass();
  c.velocity = Vector3d(0.1, 0.02, -0.3);
  ContactHistory h;
  Vector3d xi = Vector3d::Zero();
  for (int i = 1; i <= 50; ++i) {
    c.overlap = 1e-7 * i;
    const ContactForce a = hertzMindlin(elastic, c, xi, 1e-7);
    const ContactForce b = hertzMindlin(plastic, c, h, 1e-7);
    ASSERT_EQ(a.force, b.force) << "step " << i;
    ASSERT_EQ(xi, h.xi) << "step " << i;
    ASSERT_EQ(contactEnergy(elastic, c, a, xi), contactEnergy(plastic, c, b, h.xi));
  }
  EXPECT_THROW(hertzMindlin(plastic, c, xi, 1e-7), std::logic_error)
      << "the spring-only overload would forget the plastic history";
}

// Thornton's impacts at three time steps, from just above the yield speed to the mill's bar
// speed (0.92 m/s, ~185 V_y at 2.9 MPa) and beyond.
TEST(PlasticContact, ImpactsOnAPlaneReboundAtThorntonsRestitution) {
  const HertzMindlinLaw law = plasticLaw(kYield);
  const double vy = yieldSpeed(law);
  for (const double vi : {2 * vy, 10 * vy, 0.92, 2.0}) {
    const Impact expected = closedForm(law, vi);
    for (const int steps : {50, 100, 200}) {
      const Impact got = simulate(law, vi, steps);
      std::printf(
          "V_i %.3g m/s (%.0f V_y), %d steps: e %.4f (closed form %.4f), peak %.4g N "
          "(%.4g N)\n",
          vi, vi / vy, steps, got.restitution, expected.restitution, got.force, expected.force);
      EXPECT_NEAR(got.restitution, expected.restitution, 0.01 * expected.restitution)
          << vi << " m/s, " << steps << " steps";
      EXPECT_NEAR(got.force, expected.force, 0.01 * expected.force)
          << vi << " m/s, " << steps << " steps";
      EXPECT_NEAR(got.overlap, expected.overlap, 0.01 * expected.overlap)
          << vi << " m/s, " << steps << " steps";
    }
  }
}

// The same through the world (Bullet finds the contact, HertzContacts keeps its history from
// step to step): a sphere dropped on a static box at the bar speed.
TEST(PlasticContact, TheWorldKeepsEachContactsHistory) {
  InteractionSpec table;
  ContactPairSpec& pair = table.pair(Material::Ribbon, Material::Steel);
  pair.restitution = 1.0;
  pair.sliding_friction = 0;
  pair.rolling_friction = 0;
  pair.yield_pressure = kYield;
  const HertzMindlinLaw law = plasticLaw(kYield);
  const double vi = 0.92;
  const Impact expected = closedForm(law, vi);
  for (const int steps : {50, 100, 200}) {
    SolverSpec solver;
    solver.contact_model = ContactModel::Hertz;
    solver.time_step = testing::hertz(law.e_star, kRadius, sphereMass(), vi).duration / steps;
    solver.threads = 1;
    PhysicsWorld world(table, solver, Vector3d::Zero());
    BodyInfo steel;
    steel.material = Material::Steel;
    Eigen::Isometry3d floorPose = Eigen::Isometry3d::Identity();
    floorPose.translation() = Vector3d(0, 0, -0.005);
    world.addStatic(world.boxShape(Vector3d(0.01, 0.01, 0.005), 1e-5), floorPose, steel);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Vector3d(0, 0, kRadius + 2e-6);
    const double m = sphereMass();
    Body* sphere = world.addDynamic(
        world.sphereShape(kRadius), m, Vector3d::Constant(0.4 * m * kRadius * kRadius), pose,
        BodyInfo{&table, Material::Ribbon, 1, 0, kRadius}, Vector3d(0, 0, -vi));
    double lowest = 1;
    for (int i = 0; i < 20 * steps && bodyState(sphere).pose.translation().z() < kRadius + 3e-6;
         ++i) {
      world.step();
      lowest = std::min(lowest, bodyState(sphere).pose.translation().z());
    }
    const double e = bodyState(sphere).velocity.z() / vi;
    std::printf(
        "world, %d steps: e %.4f (closed form %.4f), dent %.3g m (largest overlap %.3g m)\n", steps,
        e, expected.restitution, kRadius - lowest, expected.overlap);
    EXPECT_NEAR(e, expected.restitution, 0.01 * expected.restitution) << steps << " steps";
    EXPECT_NEAR(kRadius - lowest, expected.overlap, 0.01 * expected.overlap) << steps << " steps";
  }
}

TEST(PlasticContact, RigidContactsRefuseAYieldPressure) {
  InteractionSpec table;
  table.pair(Material::Ribbon, Material::Steel).yield_pressure = kYield;
  SolverSpec solver;
  solver.contact_model = ContactModel::Rigid;
  solver.time_step = 1e-6;
  try {
    PhysicsWorld world(table, solver);
    FAIL() << "a rigid world took a yield pressure";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact.ribbon_steel.yield_pressure"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rm

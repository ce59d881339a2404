// The Hertz-Mindlin contact model through the whole world (PhysicsWorld with ContactModel::Hertz):
// Bullet's narrowphase finds the contacts, the world applies the law of engine/contact_law.hpp to
// each and integrates the bodies itself (symplectic Euler), and writes the forces back into the
// manifolds as impulses. tests/test_contact_law.cpp checks the law on its own integrator; here the
// same particle-impact benchmarks of Chung & Ooi (2011, Granular Matter 13, 643-656) run on bodies
// made with addDynamic / addStatic / addKinematic and stepped with step(): the elastic impact of
// two identical spheres and of two unequal ones against Hertz's closed forms, the restitution of
// a sphere on a static wall, oblique impacts (test 6 of Chung & Ooi, after Maw, Barber & Fawcett)
// in the gross-sliding regime against the impulse relations and in the sticking regime against
// the law integrated at a vanishing step, a sphere rolling to rest under rolling friction, a
// sphere struck by kinematic bodies, and a small pile that must give bitwise the same states for
// one and two threads. Each impact at 50, 100 and 200 steps per (closed-form) contact duration.
//
// Tolerances, fixed from the numerics before running (as in test_contact_law.cpp): symplectic
// Euler keeps an undamped oscillation's energy within a band of relative size O((w dt)^2), with
// w dt ~ pi / (steps per contact) <= 0.063 here, i.e. <= 0.4 %, and its frequency within
// (w dt)^2 / 24 < 2e-4; the rebound happens where the contact's stiffness is zero, so the band
// does not bias it. Speeds, peaks and energies are therefore held to 1 %, and a duration to one
// step plus 1 % (a contact starts and ends between two steps; the count of steps with overlap
// at their start is within one of duration / dt).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hertz_closed_form.hpp"

#include "engine/body_state.hpp"
#include "engine/contact_law.hpp"
#include "engine/contact_probe.hpp"
#include "engine/materials.hpp"
#include "engine/physics_world.hpp"
#include "world_health.hpp"

namespace rm {
namespace {

using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kRadiusA = 0.9e-3;  // m, formula A sphere
constexpr double kRhoA = 4000.0;     // kg/m^3
constexpr double kRadiusB = 0.45e-3;
constexpr double kRhoB = 7000.0;
constexpr BodyTag kSphereTag = 1;  // this file's bodies
constexpr BodyTag kWallTag = 2;
constexpr BodyTag kPusherTag = 3;
constexpr int kStepsPerContact[] = {50, 100, 200};

double sphereMass(double radius, double density) {
  return density * 4.0 / 3.0 * kPi * radius * radius * radius;
}

Eigen::Isometry3d placed(const Vector3d& at) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = at;
  return pose;
}

// The pair table with the pair (a, b) set; the materials' moduli are Table 2's (ribbon G 0.1 GPa,
// steel 182 GPa, nu 0.25), the masses are whatever the bodies are given.
InteractionSpec pairTable(Material a, Material b, double restitution, double friction,
                          double rolling) {
  InteractionSpec table;
  ContactPairSpec& p = table.pair(a, b);
  p.restitution = restitution;
  p.sliding_friction = friction;
  p.rolling_friction = rolling;
  return table;
}

SolverSpec hertzSolver(double dt, int threads = 1) {
  SolverSpec s;
  s.contact_model = ContactModel::Hertz;
  s.time_step = dt;
  s.threads = threads;
  // Exact-box sweep and prune over a 20 cm cube (the default tree pairs every two spheres
  // within 5 cm: all of a pile's pairs).
  s.broadphase_half_extent = 0.1;
  return s;
}

// A Hertz world (gravity off unless given) and its bodies.
struct Rig {
  Rig(const InteractionSpec& table, double dt, const Vector3d& gravity = Vector3d::Zero(),
      int threads = 1)
      : world(table, hertzSolver(dt, threads), gravity) {}

  Body* sphere(double radius, double density, const Vector3d& at, const Vector3d& v, int index,
               const Vector3d& w = Vector3d::Zero()) {
    const double m = sphereMass(radius, density);
    const double inertia = 0.4 * m * radius * radius;
    return world.addDynamic(world.sphereShape(radius), m, Vector3d::Constant(inertia), placed(at),
                            BodyInfo{nullptr, Material::Ribbon, kSphereTag, index, radius}, v, w);
  }
  // A static steel slab whose top face is the plane z = 0 (10 cm square, 1 cm thick, its edges
  // rounded by 0.1 mm far from every contact).
  Body* floor() {
    return world.addStatic(world.boxShape(Vector3d(0.05, 0.05, 0.005), 1e-4),
                           placed(Vector3d(0, 0, -0.005)),
                           BodyInfo{nullptr, Material::Steel, kWallTag, 0});
  }

  PhysicsWorld world;
};

Vector3d velocity(const Body* b) {
  return bodyState(b).velocity;
}
Vector3d spin(const Body* b) {
  return bodyState(b).angular_velocity;
}
Vector3d centre(const Body* b) {
  return bodyState(b).pose.translation();
}

using testing::Hertz;
using testing::hertz;

// What one contact did in the world, one sample per step.
struct Record {
  double duration = 0;                  // s, steps that started with a positive overlap, times dt
  double peak_force = 0;                // N, largest normal force the probe read
  double peak_overlap = 0;              // m, from the bodies' positions at the start of each step
  double peak_energy = 0;               // J, largest PhysicsWorld::contactEnergy()
  double push = 0;                      // N s, impulse of the compressive normal force, max(F_n, 0)
  double normal_impulse = 0;            // N s, of the signed normal force
  Vector3d impulse = Vector3d::Zero();  // N s, of the whole force on the probed body
  bool ended = false;
};

// Steps the world until the contact has begun and ended (or maxSteps), `overlap()` giving the
// contact's geometric overlap from the bodies' current positions, and `before()` run before
// each step (a kinematic body's next pose). The probe's total reading is the contact's force.
template <class Overlap, class Before>
Record runContact(PhysicsWorld& world, ContactProbe& probe, Overlap overlap, Before before,
                  int maxSteps) {
  Record rec;
  const double dt = world.timeStep();
  for (int k = 0; k < maxSteps && !rec.ended; ++k) {
    const double d = overlap();  // at the start of the step: what its contact sees
    before();
    world.step();
    probe.measure(world);
    const ContactReading r = probe.total();
    rec.impulse += r.force * dt;
    rec.normal_impulse += r.normal_force * dt;
    if (d > 0) {
      rec.duration += dt;
      rec.peak_overlap = std::max(rec.peak_overlap, d);
      rec.peak_force = std::max(rec.peak_force, r.normal_force);
      rec.peak_energy = std::max(rec.peak_energy, world.contactEnergy());
      rec.push += std::max(r.normal_force, 0.0) * dt;
    } else if (rec.duration > 0) {
      rec.ended = true;
    }
  }
  return rec;
}
template <class Overlap>
Record runContact(PhysicsWorld& world, ContactProbe& probe, Overlap overlap, int maxSteps) {
  return runContact(
      world, probe, overlap, [] {}, maxSteps);
}

// Every dynamic body finite and within 10 cm of the origin (no scene here reaches 1 cm).
::testing::AssertionResult healthy(const PhysicsWorld& world) {
  return testing::worldHealthy(world, Eigen::Vector3d(-0.1, -0.1, -0.1),
                               Eigen::Vector3d(0.1, 0.1, 0.1));
}

TEST(HertzWorld, TwoIdenticalSpheresMeetAsHertzSays) {
  // Chung & Ooi test 1: elastic normal impact of two identical ribbon spheres, each at 1 m/s
  // (2 m/s closing), restitution 1 (beta = 0, the pair entry's closest to an elastic material:
  // the moduli are the ribbon's), no friction. R* = R/2, m* = m/2. At the largest overlap all of
  // the kinetic energy in the centre-of-mass frame, 1/2 m* (2v)^2, is in the contact
  // (contactEnergy = 8/15 E* sqrt(R*) d^2.5, the same by Hertz). The spheres' forces are equal
  // and opposite, so the momentum stays zero to rounding (1e-12 of m v over a few hundred steps).
  const InteractionSpec table = pairTable(Material::Ribbon, Material::Ribbon, 1.0, 0.0, 0.0);
  const HertzMindlinLaw law = HertzMindlinLaw::between(Material::Ribbon, Material::Ribbon, table);
  ASSERT_EQ(law.beta, 0.0);
  const double v = 1.0;
  const double m = sphereMass(kRadiusA, kRhoA);
  const Hertz h = hertz(law.e_star, 0.5 * kRadiusA, 0.5 * m, 2 * v);
  const double energy = 0.5 * (0.5 * m) * (2 * v) * (2 * v);
  for (int n : kStepsPerContact) {
    const double dt = h.duration / n;
    Rig rig(table, dt);
    const double gap = 2 * kRadiusA + 1e-6;
    Body* a = rig.sphere(kRadiusA, kRhoA, Vector3d(0, 0, 0.5 * gap), Vector3d(0, 0, -v), 0);
    Body* b = rig.sphere(kRadiusA, kRhoA, Vector3d(0, 0, -0.5 * gap), Vector3d(0, 0, v), 1);
    ContactProbe probe(kSphereTag, {kSphereTag}, 2);
    const Record r = runContact(
        rig.world, probe, [&] { return 2 * kRadiusA - (centre(a) - centre(b)).norm(); }, 10 * n);
    ASSERT_TRUE(r.ended) << n << " steps";
    EXPECT_NEAR(r.duration, h.duration, dt + 0.01 * h.duration) << n << " steps";
    EXPECT_NEAR(r.peak_overlap, h.overlap, 0.01 * h.overlap) << n << " steps";
    EXPECT_NEAR(r.peak_force, h.force, 0.01 * h.force) << n << " steps";
    EXPECT_NEAR(r.peak_energy, energy, 0.01 * energy) << n << " steps";
    EXPECT_NEAR(velocity(a).z(), v, 0.01 * v) << n << " steps";
    EXPECT_NEAR(velocity(b).z(), -v, 0.01 * v) << n << " steps";
    EXPECT_NEAR(m * (velocity(a).z() + velocity(b).z()), 0.0, 1e-12 * m * v) << n << " steps";
    EXPECT_NEAR(velocity(a).head<2>().norm(), 0.0, 1e-12 * v) << n << " steps";
    EXPECT_TRUE(healthy(rig.world)) << n << " steps";
  }
}

TEST(HertzWorld, UnequalSpheresUseTheEffectiveRadiusAndMass) {
  // Chung & Ooi test 4 (different radii, here also different densities): an A sphere at rest
  // struck by a B sphere at 2 m/s, elastic, frictionless. Hertz with R* = 1/(1/R_A + 1/R_B) and
  // m* = 1/(1/m_A + 1/m_B); the momentum is exchanged pairwise (conserved to rounding), and the
  // rebound speeds are an elastic collision's of point masses:
  // v_A' = -2 m_B / (m_A + m_B) v, v_B' = (m_A - m_B) / (m_A + m_B) v (B moving at -v).
  const InteractionSpec table = pairTable(Material::Ribbon, Material::Ribbon, 1.0, 0.0, 0.0);
  const HertzMindlinLaw law = HertzMindlinLaw::between(Material::Ribbon, Material::Ribbon, table);
  const double v = 2.0;
  const double mA = sphereMass(kRadiusA, kRhoA), mB = sphereMass(kRadiusB, kRhoB);
  const double rStar = 1.0 / (1.0 / kRadiusA + 1.0 / kRadiusB);
  const double mStar = 1.0 / (1.0 / mA + 1.0 / mB);
  const Hertz h = hertz(law.e_star, rStar, mStar, v);
  for (int n : kStepsPerContact) {
    const double dt = h.duration / n;
    Rig rig(table, dt);
    Body* a = rig.sphere(kRadiusA, kRhoA, Vector3d::Zero(), Vector3d::Zero(), 0);
    Body* b = rig.sphere(kRadiusB, kRhoB, Vector3d(0, 0, kRadiusA + kRadiusB + 1e-6),
                         Vector3d(0, 0, -v), 1);
    ContactProbe probe(kSphereTag, {kSphereTag}, 2);
    const Record r = runContact(
        rig.world, probe, [&] { return kRadiusA + kRadiusB - (centre(a) - centre(b)).norm(); },
        10 * n);
    ASSERT_TRUE(r.ended) << n << " steps";
    EXPECT_NEAR(r.duration, h.duration, dt + 0.01 * h.duration) << n << " steps";
    EXPECT_NEAR(r.peak_overlap, h.overlap, 0.01 * h.overlap) << n << " steps";
    EXPECT_NEAR(r.peak_force, h.force, 0.01 * h.force) << n << " steps";
    const double p = mA * velocity(a).z() + mB * velocity(b).z();
    EXPECT_NEAR(p, -mB * v, 1e-12 * mB * v) << n << " steps";
    EXPECT_NEAR(velocity(a).z(), -2 * mB / (mA + mB) * v, 0.01 * v) << n << " steps";
    EXPECT_NEAR(velocity(b).z(), (mA - mB) / (mA + mB) * v, 0.01 * v) << n << " steps";
    EXPECT_TRUE(healthy(rig.world)) << n << " steps";
  }
}

// The rebound ratio and the compressive impulse of the normal equation
// m d'' = -k d^1.5 - c d^0.25 d' (the law on a rigid plane, head on) by a classical RK4 at
// 20,000 steps per contact, independently of the code under test (as test_contact_law.cpp).
// Units k = m = v0 = 1 (both are scale free and depend on beta alone): S_n = 3/2 k sqrt(d), so
// c = 2 sqrt(5/6) beta sqrt(3/2). `push` is J+ / (m v0), J+ the impulse of max(F_n, 0).
struct NormalReference {
  double rebound = -1;
  double push = 0;
};
NormalReference referenceNormal(double beta) {
  const double c = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(1.5);
  auto force = [&](double d, double v) {
    return d <= 0 ? 0.0 : std::pow(d, 1.5) + c * std::pow(d, 0.25) * v;
  };
  const double h = 3.2 / 20000;  // the elastic contact lasts ~3.2 time units
  double d = 0, v = 1, p = 0;    // overlap, its rate, compressive impulse
  for (int i = 0; i < 1'000'000; ++i) {
    const double f1 = force(d, v);
    const double k1d = v, k1v = -f1;
    const double f2 = force(d + 0.5 * h * k1d, v + 0.5 * h * k1v);
    const double k2d = v + 0.5 * h * k1v, k2v = -f2;
    const double f3 = force(d + 0.5 * h * k2d, v + 0.5 * h * k2v);
    const double k3d = v + 0.5 * h * k2v, k3v = -f3;
    const double f4 = force(d + h * k3d, v + h * k3v);
    const double k4d = v + h * k3v, k4v = -f4;
    d += h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    p += h / 6 *
         (std::max(f1, 0.0) + 2 * std::max(f2, 0.0) + 2 * std::max(f3, 0.0) + std::max(f4, 0.0));
    if (d <= 0 && v < 0) return {-v, p};
  }
  return {};
}

TEST(HertzWorld, ASphereReboundsFromAStaticWallAtTheRestitution) {
  // Chung & Ooi test 2: a ribbon sphere on a static steel box at 1 m/s, head on, frictionless,
  // for restitutions 0.2, 0.5, 0.8. EDEM's law keeps the damping's pull at the end of the
  // contact, so the rebound ratio is e (the RK4 of the normal equation gives e to 1e-6,
  // asserted). Steps per contact from the elastic duration (R* = R, m* = m: a static wall).
  const double v = 1.0;
  const double m = sphereMass(kRadiusA, kRhoA);
  for (double e : {0.2, 0.5, 0.8}) {
    const InteractionSpec table = pairTable(Material::Ribbon, Material::Steel, e, 0.0, 0.0);
    const HertzMindlinLaw law = HertzMindlinLaw::between(Material::Ribbon, Material::Steel, table);
    EXPECT_NEAR(referenceNormal(law.beta).rebound, e, 1e-6) << "e " << e;
    const Hertz h = hertz(law.e_star, kRadiusA, m, v);
    for (int n : kStepsPerContact) {
      Rig rig(table, h.duration / n);
      rig.floor();
      Body* s = rig.sphere(kRadiusA, kRhoA, Vector3d(0, 0, kRadiusA + 1e-6), Vector3d(0, 0, -v), 0);
      ContactProbe probe(kSphereTag, {kWallTag}, 1);
      const Record r = runContact(
          rig.world, probe, [&] { return kRadiusA - centre(s).z(); }, 10 * n);
      ASSERT_TRUE(r.ended) << "e " << e << ", " << n << " steps";
      EXPECT_NEAR(velocity(s).z() / v, e, 0.01) << "e " << e << ", " << n << " steps";
      EXPECT_NEAR(velocity(s).head<2>().norm(), 0.0, 1e-12 * v) << "e " << e << ", " << n;
      // The impulses written into the manifold are what moved the sphere: m (v' - v).
      EXPECT_NEAR(r.normal_impulse, m * (velocity(s).z() + v), 1e-6 * m * v)
          << "e " << e << ", " << n << " steps";
      EXPECT_TRUE(healthy(rig.world)) << "e " << e << ", " << n << " steps";
    }
  }
}

// The law itself on a sphere meeting the rigid plane z = 0 at normal speed vn and tangential
// speed vt (along x, no spin), by symplectic Euler at the given (vanishing) step: the law's
// curve for the oblique impact, where no closed form exists (the sticking regime). The arm from
// the centre to the contact point is taken as R. Returns the sphere's velocity (x, -, z) and
// its spin w_y times R (w_y > 0 rolls towards +x).
struct Rebound {
  double vt = 0, vn = 0, spin = 0;  // m/s
};
Rebound referenceOblique(const HertzMindlinLaw& law, double m, double r, double vn, double vt,
                         double h) {
  const double inertia = 0.4 * m * r * r;
  double d = 0, vx = vt, vz = -vn, wy = 0;
  Vector3d xi = Vector3d::Zero();
  bool started = false;
  for (long k = 0; k < 100'000'000; ++k) {
    ContactForce f;
    if (d > 0) {
      started = true;
      ContactPoint c;
      c.normal = Vector3d::UnitZ();
      c.overlap = d;
      c.r_star = r;
      c.m_star = m;
      c.velocity = Vector3d(vx - r * wy, 0, vz);  // v + w x (-R z)
      c.angular_velocity = Vector3d(0, wy, 0);
      f = hertzMindlin(law, c, xi, h);
    } else if (started) {
      break;
    }
    vx += f.force.x() / m * h;
    vz += f.force.z() / m * h;
    wy += -r * f.tangential.x() / inertia * h;  // torque (-R z) x (F_t x) = -R F_t y
    d -= vz * h;
  }
  return {vx, vz, wy * r};
}

TEST(HertzWorld, ObliqueImpactsOnAWallFollowTheSlidingRelationsAndTheStickingCurve) {
  // Chung & Ooi test 6 (Maw, Barber & Fawcett): a ribbon sphere on a static steel wall at 1 m/s
  // and angles theta from the normal, e = 0.4, mu = 0.3, no rolling friction. J+ = j+ m v_n is
  // the compressive normal impulse (friction sees max(F_n, 0)), j+ from the RK4 above.
  //   Gross sliding, tan(theta) > 7/2 mu j+ (the contact point's slip, v_t - 7/2 mu J+ / m,
  //   never reaches zero): v_t' = v_t - mu J+ / m, R w' = 5/2 mu J+ / m, v_n' = e v_n, so the
  //   rebound angle atan(v_t' / v_n') and the tangential restitution of the contact point
  //   (v_t' - R w') / v_t = 1 - 7/2 mu j+ v_n / v_t follow.
  //   Sticking regime (smaller angles): the law's own curve at 20,000 steps per contact.
  //   Every regime: the friction force acts at the contact point, so the angular momentum about
  //   it is kept: R_arm m (v_t - v_t') = I w', i.e. R w' = 5/2 (v_t - v_t') R_arm / R.
  // Tolerances: the normal motion as in test 2 (1 % of v_n), so J+ to 1 % and v_t' to 1 % of
  // mu J+ / m; the tangential force is continuous in time (when a contact goes from sticking to
  // sliding or back the spring holds exactly the Coulomb force), so the stick-slip changes cost
  // the step no first-order error and the tangential motion is as accurate as the normal one:
  // 1 % of (mu J+ / m + v_t) in the sticking regime. Spin: 5/2 times that, plus the arm's
  // ambiguity: the contact point lies between R - d and R from the centre, d <= d_max.
  const double e = 0.4, mu = 0.3, speed = 1.0;
  const double m = sphereMass(kRadiusA, kRhoA);
  const InteractionSpec table = pairTable(Material::Ribbon, Material::Steel, e, mu, 0.0);
  const HertzMindlinLaw law = HertzMindlinLaw::between(Material::Ribbon, Material::Steel, table);
  const NormalReference ref = referenceNormal(law.beta);
  ASSERT_NEAR(ref.rebound, e, 1e-6);
  const double critical = std::atan(3.5 * mu * ref.push) * 180 / kPi;
  for (double deg : {10.0, 25.0, 40.0, 65.0, 75.0, 85.0}) {
    const bool sliding = deg > critical + 3;
    if (!sliding) {
      ASSERT_LT(deg, critical - 3) << "keep clear of the regime change";
    }
    const double th = deg * kPi / 180;
    const double vn = speed * std::cos(th), vt = speed * std::sin(th);
    const Hertz h = hertz(law.e_star, kRadiusA, m, vn);
    const double dv = mu * ref.push * vn;  // mu J+ / m
    Rebound expected;
    if (sliding) {
      expected = {vt - dv, e * vn, 2.5 * dv};
    } else {
      expected = referenceOblique(law, m, kRadiusA, vn, vt, h.duration / 20000);
      // The law's sticking-regime curve sits below the sliding line: friction held back.
      EXPECT_LT(vt - expected.vt, dv) << deg << " deg";
    }
    const double tolVt = sliding ? 0.01 * dv : 0.01 * (dv + vt);
    const double tolVn = 0.01 * vn;
    const double tolSpin = 2.5 * tolVt + expected.spin * h.overlap / kRadiusA;
    for (int n : kStepsPerContact) {
      const std::string at = std::to_string(deg) + " deg, " + std::to_string(n) + " steps";
      Rig rig(table, h.duration / n);
      rig.floor();
      Body* s =
          rig.sphere(kRadiusA, kRhoA, Vector3d(0, 0, kRadiusA + 1e-7), Vector3d(vt, 0, -vn), 0);
      ContactProbe probe(kSphereTag, {kWallTag}, 1);
      const Record r = runContact(
          rig.world, probe, [&] { return kRadiusA - centre(s).z(); }, 10 * n);
      ASSERT_TRUE(r.ended) << at;
      const Vector3d v = velocity(s);
      const double wR = spin(s).y() * kRadiusA;
      EXPECT_NEAR(v.x(), expected.vt, tolVt) << at;
      EXPECT_NEAR(v.z(), expected.vn, tolVn) << at;
      EXPECT_NEAR(wR, expected.spin, tolSpin) << at;
      EXPECT_NEAR(wR, 2.5 * (vt - v.x()), 2.5 * (vt - v.x()) * h.overlap / kRadiusA + 1e-9) << at;
      const double tolAngle = (std::fabs(expected.vn) * tolVt + std::fabs(expected.vt) * tolVn) /
                              (expected.vt * expected.vt + expected.vn * expected.vn);
      EXPECT_NEAR(std::atan2(v.x(), v.z()), std::atan2(expected.vt, expected.vn), tolAngle) << at;
      EXPECT_NEAR((v.x() - wR) / vt, (expected.vt - expected.spin) / vt, (tolVt + tolSpin) / vt)
          << at;
      EXPECT_NEAR(v.y(), 0.0, 1e-9 * speed) << at;
      if (sliding) {
        EXPECT_NEAR(r.push, ref.push * m * vn, 0.01 * ref.push * m * vn) << at;
      }
      // The manifold's impulses (normal and lateral) are what moved the sphere.
      EXPECT_NEAR(r.impulse.x(), m * (v.x() - vt), 1e-6 * m * speed) << at;
      EXPECT_NEAR(r.impulse.z(), m * (v.z() + vn), 1e-6 * m * speed) << at;
      EXPECT_TRUE(healthy(rig.world)) << at;
    }
  }
}

TEST(HertzWorld, ARollingSphereDeceleratesAtTheModelsRateAndStops) {
  // A ribbon sphere rolling without slip on a static steel box under gravity, rolling friction
  // mu_r = 0.02: the constant torque mu_r R m g against the rolling and the friction f that keeps
  // it rolling give m a = f, I a / R = -R f - mu_r R m g, so a = -mu_r g / (1 + I / (m R^2))
  // = -5/7 mu_r g (I = 2/5 m R^2), and it stops after t_s = v0 / a, at v0^2 / (2 a).
  // It starts at the static overlap under its weight, d0 = (m g / (4/3 E* sqrt(R)))^(2/3), so
  // the normal spring is settled. Time steps: 10, 20 and 40 per period of the stiffest mode,
  // the contact point's tangential oscillation, w_t = sqrt(S_t / (2/7 m)) (the contact point's
  // mass 1 / (1/m + R^2 / I)), S_t = 8 G* sqrt(R d0); w_t dt <= 0.63.
  // Tolerances: the tangential spring takes up the friction f = 2/7 mu_r m g with a transient
  // of speed mu_r g / w_t ~ 7e-6 m/s (damped, e = 0.4), and the arm R - d0 differs from R by
  // 6e-5: the speed at t_s / 2 and the distance are held to 1 %. Once stopped the constant
  // torque flips with the spin; each step can reverse the spin by at most mu_r R m g dt / I, a
  // surface speed of 5/2 mu_r g dt <= 1e-5 m/s at the largest step: the sphere is at rest if
  // its speed stays under 1e-3 v0 (2e-5 m/s) and it moves under 1e-3 of the rolled distance.
  const double muR = 0.02, g = 9.81, v0 = 0.02;
  const double m = sphereMass(kRadiusA, kRhoA);
  const InteractionSpec table = pairTable(Material::Ribbon, Material::Steel, 0.4, 0.5, muR);
  const HertzMindlinLaw law = HertzMindlinLaw::between(Material::Ribbon, Material::Steel, table);
  const double a = 5.0 / 7.0 * muR * g;
  const double tStop = v0 / a, distance = v0 * v0 / (2 * a);
  const double d0 = std::pow(m * g / (4.0 / 3.0 * law.e_star * std::sqrt(kRadiusA)), 2.0 / 3.0);
  const double wt = std::sqrt(8 * law.g_star * std::sqrt(kRadiusA * d0) / (2.0 / 7.0 * m));
  for (int perPeriod : {10, 20, 40}) {
    const double dt = 2 * kPi / wt / perPeriod;
    Rig rig(table, dt, Vector3d(0, 0, -g));
    rig.floor();
    Body* s = rig.sphere(kRadiusA, kRhoA, Vector3d(0, 0, kRadiusA - d0), Vector3d(v0, 0, 0), 0,
                         Vector3d(0, v0 / kRadiusA, 0));
    const long steps = static_cast<long>(1.5 * tStop / dt);
    double vHalf = -1, xStop = 0, vLate = 0;
    bool stopped = false;
    for (long k = 0; k < steps; ++k) {
      rig.world.step();
      const double t = (k + 1) * dt;
      if (vHalf < 0 && t >= 0.5 * tStop) vHalf = velocity(s).x();
      if (!stopped && t >= 1.2 * tStop) {
        stopped = true;
        xStop = centre(s).x();
      }
      if (stopped) vLate = std::max(vLate, velocity(s).norm());
    }
    const std::string at = std::to_string(perPeriod) + " steps per period";
    EXPECT_NEAR(vHalf, 0.5 * v0, 0.01 * 0.5 * v0) << at;
    EXPECT_NEAR(xStop, distance, 0.01 * distance) << at;
    EXPECT_LT(vLate, 1e-3 * v0) << at;
    EXPECT_LT(std::fabs(centre(s).x() - xStop), 1e-3 * distance) << at;
    EXPECT_NEAR(centre(s).z(), kRadiusA - d0, 0.01 * d0) << at;  // still resting on the box
    EXPECT_TRUE(healthy(rig.world)) << at;
  }
}

// A steel kinematic body moving at V along `dir` strikes a ribbon sphere at rest (no gravity,
// no friction), moved by setKinematicPose to its end-of-step pose before each step. Returns the
// sphere's velocity after the contact.
Vector3d struckBy(Shape* (*make)(PhysicsWorld&), double halfThickness, double rStar,
                  const Vector3d& dir, double V, double e, int n, bool* ended) {
  const InteractionSpec table = pairTable(Material::Ribbon, Material::Steel, e, 0.0, 0.0);
  const HertzMindlinLaw law = HertzMindlinLaw::between(Material::Ribbon, Material::Steel, table);
  const Hertz h = hertz(law.e_star, rStar, sphereMass(kRadiusA, kRhoA), V);
  Rig rig(table, h.duration / n);
  Body* s = rig.sphere(kRadiusA, kRhoA, Vector3d::Zero(), Vector3d::Zero(), 0);
  const Vector3d start = -(halfThickness + kRadiusA + 1e-6) * dir;  // 1 um clear
  Body* k = rig.world.addKinematic(make(rig.world), placed(start),
                                   BodyInfo{nullptr, Material::Steel, kPusherTag, 0});
  ContactProbe probe(kSphereTag, {kPusherTag}, 1);
  int step = 0;
  const double dt = rig.world.timeStep();
  auto face = [&] { return (start.dot(dir) + V * step * dt) + halfThickness; };
  const Record r = runContact(
      rig.world, probe, [&] { return kRadiusA - (centre(s).dot(dir) - face()); },
      [&] {
        ++step;
        PhysicsWorld::setKinematicPose(k, placed(start + V * step * dt * dir));
      },
      20 * n);
  *ended = r.ended;
  EXPECT_TRUE(healthy(rig.world));
  return velocity(s);
}

TEST(HertzWorld, ASphereStruckByAKinematicBodyLeavesAtOnePlusETimesItsSpeed) {
  // In the body's frame this is test 2 (a sphere meeting a wall at V), so the sphere leaves the
  // body at e V and the world at (1 + e) V, to 1 % of V as there. A steel box's face (R* = R)
  // moving along y, and a capsule's side (its axis along y, R* = 1/(1/R + 1/R_c)) moving along x.
  const double V = 0.92, e = 0.4;  // m/s, the mill bars' speed at 50 rpm; Table 3's ribbon-steel
  const double rc = 5e-3;          // m, capsule radius
  for (int n : kStepsPerContact) {
    bool ended = false;
    const Vector3d box =
        struckBy([](PhysicsWorld& w) { return w.boxShape(Vector3d(5e-3, 2e-3, 5e-3), 1e-4); }, 2e-3,
                 kRadiusA, Vector3d::UnitY(), V, e, n, &ended);
    ASSERT_TRUE(ended) << "box, " << n << " steps";
    EXPECT_NEAR(box.y() / V, 1 + e, 0.01) << "box, " << n << " steps";
    EXPECT_NEAR(box.x(), 0.0, 1e-9 * V) << "box, " << n << " steps";
    EXPECT_NEAR(box.z(), 0.0, 1e-9 * V) << "box, " << n << " steps";
    const Vector3d capsule =
        struckBy([](PhysicsWorld& w) { return w.capsuleShape(5e-3, 0.02); }, rc,
                 1.0 / (1.0 / kRadiusA + 1.0 / rc), Vector3d::UnitX(), V, e, n, &ended);
    ASSERT_TRUE(ended) << "capsule, " << n << " steps";
    EXPECT_NEAR(capsule.x() / V, 1 + e, 0.01) << "capsule, " << n << " steps";
    EXPECT_NEAR(capsule.y(), 0.0, 1e-9 * V) << "capsule, " << n << " steps";
    EXPECT_NEAR(capsule.z(), 0.0, 1e-9 * V) << "capsule, " << n << " steps";
  }
}

// A small pile: 48 ribbon spheres (4 x 4 x 3) in a steel box of five static slabs (inner
// 7.4 mm square), Table 3's pairs (friction and rolling friction on), gravity on, thrown at up
// to ~0.9 m/s with spin; the bottom layer rests 1 um into the floor, its rows touching 1 um
// deep, so contacts exist from the first step. dt 2 us: about 40 steps per ribbon-ribbon impact
// at 1 m/s. Returns every sphere's state after `steps` steps, and checks the world's health
// every 50 steps (inside the box, 1 cm of slack).
// `perRow` spheres a row and `layers` layers (4 x 4 x 3 unless given); the box's inner half width
// is side (r + 25 um), 3.7 mm for 4.
std::vector<double> runPile(int threads, int steps, int* contactSteps, int perRow = 4,
                            int layers = 3) {
  const double kPileHalf = perRow * (kRadiusA + 2.5e-5);  // m, inner half width of the box
  Rig rig(InteractionSpec{}, 2e-6, Vector3d(0, 0, -9.81), threads);
  const double t = 1e-3;  // m, slab thickness
  const BodyInfo steel{nullptr, Material::Steel, kWallTag, 0};
  rig.floor();
  for (int side = 0; side < 4; ++side) {
    const bool alongX = side < 2;
    const double sign = side % 2 == 0 ? 1.0 : -1.0;
    const Vector3d half =
        alongX ? Vector3d(0.5 * t, kPileHalf + t, 6e-3) : Vector3d(kPileHalf + t, 0.5 * t, 6e-3);
    const Vector3d at = alongX ? Vector3d(sign * (kPileHalf + 0.5 * t), 0, 6e-3)
                               : Vector3d(0, sign * (kPileHalf + 0.5 * t), 6e-3);
    rig.world.addStatic(rig.world.boxShape(half, 1e-4), placed(at), steel);
  }
  std::vector<Body*> spheres;
  for (int layer = 0; layer < layers; ++layer) {
    const double pitch = layer == 0 ? 2 * kRadiusA - 1e-6 : 2 * kRadiusA + 5e-5;
    const double z = layer == 0 ? kRadiusA - 1e-6 : kRadiusA + layer * (2 * kRadiusA + 1e-4);
    for (int i = 0; i < perRow; ++i) {
      for (int j = 0; j < perRow; ++j) {
        const int id = static_cast<int>(spheres.size());
        const double c = 0.5 * (perRow - 1);
        const Vector3d at((i - c) * pitch, (j - c) * pitch, z);
        const Vector3d v =
            0.5 * Vector3d(std::sin(1.3 * id + 0.7), std::cos(2.1 * id), std::sin(0.9 * id + 0.2));
        const Vector3d w = 300.0 * Vector3d(std::cos(0.7 * id), std::sin(1.7 * id), 0.3);
        spheres.push_back(rig.sphere(kRadiusA, kRhoA, at, v, id, w));
      }
    }
  }
  *contactSteps = 0;
  for (int k = 0; k < steps; ++k) {
    rig.world.step();
    if (rig.world.contactEnergy() > 0) ++*contactSteps;
    if (k % 50 == 49) {
      EXPECT_TRUE(testing::worldHealthy(
          rig.world, Eigen::Vector3d(-kPileHalf, -kPileHalf, 0) - Eigen::Vector3d(0.01, 0.01, 0.01),
          Eigen::Vector3d(kPileHalf, kPileHalf, 0.02)))
          << "step " << k << ", " << threads << " threads";
    }
  }
  std::vector<double> state;
  for (const Body* b : spheres) {
    const Eigen::Isometry3d x = bodyState(b).pose;
    const Eigen::Quaterniond q(x.linear());
    for (double c : {x.translation().x(), x.translation().y(), x.translation().z(), q.x(), q.y(),
                     q.z(), q.w()}) {
      state.push_back(c);
    }
    const Vector3d v = velocity(b), w = spin(b);
    state.insert(state.end(), {v.x(), v.y(), v.z(), w.x(), w.y(), w.z()});
  }
  state.push_back(rig.world.contactEnergy());
  return state;
}

// The first index where two states differ bitwise, or -1.
long firstDifference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return static_cast<long>(i);
  }
  return -1;
}

TEST(HertzWorld, APileIsBitwiseTheSameForAnyThreadCountAndRun) {
  // Forces are summed per body in a fixed order, so one and two threads must give the same
  // bits, and so must two runs of the same setup (no dependence on addresses or timing).
  const int steps = 400;
  int c1 = 0, c2 = 0, c3 = 0;
  const std::vector<double> one = runPile(1, steps, &c1);
  const std::vector<double> two = runPile(2, steps, &c2);
  const std::vector<double> again = runPile(2, steps, &c3);
  EXPECT_GT(c1, steps / 2);  // contacts in most steps: the comparison covers them
  EXPECT_EQ(firstDifference(one, two), -1) << "1 vs 2 threads";
  EXPECT_EQ(firstDifference(two, again), -1) << "two runs at 2 threads";
  EXPECT_EQ(c1, c2);
  EXPECT_EQ(c2, c3);
  // 12 x 12 x 4 = 576 spheres: past the engine's thresholds for parallel loops (512 bodies, 256
  // contact points), so the two-thread run does run the contact and integration loops on two.
  const std::vector<double> big1 = runPile(1, 150, &c1, 12, 4);
  const std::vector<double> big2 = runPile(2, 150, &c2, 12, 4);
  EXPECT_EQ(firstDifference(big1, big2), -1) << "576 spheres, 1 vs 2 threads";
}

TEST(HertzWorld, APileSettlingInItsBoxStaysFiniteAndInside) {
  // The health fixture over a longer run, at every core: 3,000 steps (6 ms), in which a sphere
  // at 0.5 m/s crosses 3 mm, past gaps of 0.05-0.1 mm: every one meets its neighbours or a wall.
  int contacts = 0;
  const std::vector<double> state = runPile(0, 3000, &contacts);
  for (double x : state) ASSERT_TRUE(std::isfinite(x));
  EXPECT_GT(contacts, 1500);
}

// The AABB skin (SolverSpec::aabb_skin) changes when Bullet's broadphase boxes are set, never
// which contacts exist: a sphere falling through 2 mm onto the floor, bouncing and falling
// again crosses its 0.18 mm skin several times, and its path is the same bits as without it.
TEST(HertzWorld, AnAabbSkinChangesNoContact) {
  auto bounce = [](double skin) {
    SolverSpec s = hertzSolver(1e-6);
    s.aabb_skin = skin;
    PhysicsWorld world(InteractionSpec{}, s, Eigen::Vector3d(0, 0, -9.81));
    world.addStatic(world.boxShape(Vector3d(0.05, 0.05, 0.005), 1e-4),
                    placed(Vector3d(0, 0, -0.005)),
                    BodyInfo{nullptr, Material::Steel, kWallTag, 0});
    const double m = sphereMass(kRadiusA, kRhoA);
    Body* b = world.addDynamic(
        world.sphereShape(kRadiusA), m, Vector3d::Constant(0.4 * m * kRadiusA * kRadiusA),
        placed(Vector3d(0, 0, kRadiusA + 2e-3)),
        BodyInfo{nullptr, Material::Ribbon, kSphereTag, 0, kRadiusA}, Vector3d(0.05, 0, -0.3));
    std::vector<double> path;
    int contactSteps = 0;
    for (int k = 0; k < 20000; ++k) {
      world.step();
      if (world.contactEnergy() > 0) ++contactSteps;
      if (k % 100 == 0) {
        path.push_back(centre(b).z());
        path.push_back(velocity(b).x());
      }
    }
    path.push_back(contactSteps);
    return path;
  };
  const std::vector<double> plain = bounce(0), skinned = bounce(0.2 * kRadiusA);
  EXPECT_GT(plain.back(), 0);  // it did touch the floor
  EXPECT_EQ(firstDifference(plain, skinned), -1);
}

}  // namespace
}  // namespace rm

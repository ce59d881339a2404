// The Hertz-Mindlin contact on a backing (engine/contact_law.hpp): a massless Winkler
// foundation of stiffness k_b (N/m, per contact) in series with the Hertz contact, the elastic
// force F satisfying F = 4/3 E* sqrt(R*) d_h^1.5 = k_b d_b, d_h + d_b = d. It is the mill's
// compliant trough (mill.trough_stiffness, notes/bar-sweeps.md "A compliant trough").
//
// Checked here: the law's Hertz share against a bisection of the same equation; a sphere
// pressed on a backed plane in the world, whose static deflection is Hertz's plus F / k_b (the
// closed form), at three time steps; an impact on a backed plane against an RK4 integration of
// the same series law written out here (restitution and contact duration), and its energy;
// k_b -> large recovers plain Hertz; the mill's trough carries the key's backing, and the keys
// refuse it where the contacts are rigid.
//
// Tolerances, fixed from the numerics before running: a settled static contact is the law's
// fixed point, whatever the step (symplectic Euler's equilibrium is exact), and it is reached
// to rounding after hundreds of damped contact periods, so the deflection is held to 1e-6 of
// it, and the backing's share of it (the difference from the unbacked deflection) to 1 %.
// Impacts: as tests/test_hertz_world.cpp, symplectic Euler keeps the energy within a band
// O((w dt)^2), w dt <= pi / 50, i.e. <= 0.4 %: restitution and peaks to 1 %, a duration to one
// step plus 1 %. The RK4 reference runs 20,000 steps per contact (error ~1e-16).
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "clumped_mill/clumped_mill_spec.hpp"
#include "core/config.hpp"
#include "engine/body_state.hpp"
#include "engine/contact_law.hpp"
#include "engine/materials.hpp"
#include "engine/mill.hpp"
#include "engine/physics_world.hpp"

namespace rm {
namespace {

using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kR = 0.9e-3;        // m, formula A sphere
constexpr double kRho = 4000.0;      // kg/m^3
constexpr double kEstimate = 1.2e7;  // N/m, the woven mesh's local stiffness (bar-sweeps.md)
constexpr int kStepsPerContact[] = {50, 100, 200};

double sphereMass() {
  return kRho * 4.0 / 3.0 * kPi * kR * kR * kR;
}

Eigen::Isometry3d placed(const Vector3d& at) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = at;
  return pose;
}

HertzMindlinLaw ribbonSteel(double restitution) {
  ContactPairSpec pair;
  pair.restitution = restitution;
  pair.sliding_friction = 0.5;
  pair.rolling_friction = 0.0;
  return HertzMindlinLaw::between(materialProperties(Material::Ribbon),
                                  materialProperties(Material::Steel), pair);
}

// N/m^1.5: Hertz's coefficient of a sphere on a plane, 4/3 E* sqrt(r).
double hertzCoefficient() {
  return 4.0 / 3.0 * ribbonSteel(0.5).e_star * std::sqrt(kR);
}

// The elastic force of the series law at overlap d (m), by bisection on the force (independent
// of the law's Newton on sqrt(d_h)): d = (F / c)^(2/3) + F / k_b.
double seriesForce(double c, double kb, double d) {
  auto taken = [&](double f) { return std::pow(f / c, 2.0 / 3.0) + (kb > 0 ? f / kb : 0.0); };
  double lo = 0, hi = c * std::pow(d, 1.5);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (taken(mid) < d ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// m: the static deflection of a sphere pressed with F (N) on a plane backed by k_b (0 rigid).
double staticDeflection(double f, double kb) {
  return std::pow(f / hertzCoefficient(), 2.0 / 3.0) + (kb > 0 ? f / kb : 0.0);
}

// The table of a world whose ribbon-steel pair has restitution e.
InteractionSpec table(double e) {
  InteractionSpec t;
  t.pair(Material::Ribbon, Material::Steel).restitution = e;
  t.pair(Material::Ribbon, Material::Steel).rolling_friction = 0.0;
  return t;
}

SolverSpec hertzSolver(double dt) {
  SolverSpec s;
  s.contact_model = ContactModel::Hertz;
  s.time_step = dt;
  s.threads = 1;
  s.broadphase_half_extent = 0.1;
  return s;
}

// A static steel slab whose top face is the plane z = 0, on a backing kb (N/m, 0 rigid).
Body* backedFloor(PhysicsWorld& world, double kb) {
  BodyInfo info{nullptr, Material::Steel, 2, 0};
  info.backing_stiffness = kb;
  return world.addStatic(world.boxShape(Vector3d(0.05, 0.05, 0.005), 1e-4),
                         placed(Vector3d(0, 0, -0.005)), info);
}

double height(const Body* b) {
  return bodyState(b).pose.translation().z();
}
double speedZ(const Body* b) {
  return bodyState(b).velocity.z();
}

Body* sphere(PhysicsWorld& world, const Vector3d& at, const Vector3d& v) {
  const double m = sphereMass();
  return world.addDynamic(world.sphereShape(kR), m, Vector3d::Constant(0.4 * m * kR * kR),
                          placed(at), BodyInfo{nullptr, Material::Ribbon, 1, 0, kR}, v);
}

TEST(BackedContact, TheHertzShareSolvesTheSeriesEquation) {
  const double c = hertzCoefficient();
  // Backings from a thousandth to a million times the contact's stiffness at these overlaps.
  for (const double kb : {1e2, 1e4, 2e5, kEstimate, 1e9, 1e12}) {
    for (const double d : {1e-8, 1e-6, 1e-5, 1e-4, 5e-4}) {
      const double dh = hertzShareOfOverlap(c, kb, d);
      const double f = seriesForce(c, kb, d);
      ASSERT_GT(dh, 0.0);
      ASSERT_LE(dh, d);
      // The force both ways: the Hertz side and the backing side of the same F.
      EXPECT_NEAR(c * std::pow(dh, 1.5), f, 1e-9 * f) << "kb " << kb << " d " << d;
      EXPECT_NEAR(kb * (d - dh), f, 1e-6 * f + 1e-12 * kb * d) << "kb " << kb << " d " << d;
    }
  }
  EXPECT_EQ(seriesBacking(0, 0), 0.0);
  EXPECT_EQ(seriesBacking(3e5, 0), 3e5);
  EXPECT_EQ(seriesBacking(0, 3e5), 3e5);
  EXPECT_DOUBLE_EQ(seriesBacking(2e5, 2e5), 1e5);
}

// The law at one overlap: a stiff backing is plain Hertz (its share F / k_b is 1e-7 of d at
// 1e12 N/m), a soft one takes its share and lowers the force to the series value, and the
// damping sees the series stiffness.
TEST(BackedContact, TheLawOnABackingAndAStiffBackingIsPlainHertz) {
  const HertzMindlinLaw law = ribbonSteel(0.5);
  ContactPoint c;
  c.normal = Vector3d::UnitZ();
  c.overlap = 2e-5;
  c.r_star = kR;
  c.m_star = sphereMass();
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();
  const ContactForce plain = hertzMindlin(law, c, xi, 1e-6);
  c.backing = 1e12;
  xi.setZero();
  const ContactForce stiff = hertzMindlin(law, c, xi, 1e-6);
  EXPECT_NEAR(stiff.normal, plain.normal, 1e-6 * plain.normal);
  EXPECT_NEAR(stiff.hertz_overlap, c.overlap, 1e-6 * c.overlap);

  c.backing = 2e5;
  xi.setZero();
  const ContactForce soft = hertzMindlin(law, c, xi, 1e-6);
  const double f = seriesForce(hertzCoefficient(), 2e5, c.overlap);
  EXPECT_NEAR(soft.normal, f, 1e-9 * f);
  EXPECT_NEAR(soft.backing_deflection, f / 2e5, 1e-9 * f / 2e5);
  EXPECT_NEAR(soft.hertz_overlap + soft.backing_deflection, c.overlap, 1e-12 * c.overlap);

  // Approaching at 0.1 m/s: the damping force is 2 sqrt(5/6) beta sqrt(S m*) v with S the
  // series stiffness.
  c.velocity = Vector3d(0, 0, -0.1);
  xi.setZero();
  const ContactForce moving = hertzMindlin(law, c, xi, 1e-6);
  const double sn = 2.0 * law.e_star * std::sqrt(kR * soft.hertz_overlap);
  const double s = 1.0 / (1.0 / sn + 1.0 / 2e5);
  const double damping = 2.0 * std::sqrt(5.0 / 6.0) * law.beta * std::sqrt(s * c.m_star) * 0.1;
  EXPECT_NEAR(moving.normal - soft.normal, damping, 1e-9 * damping);
}

// A sphere pressed with 10 N onto a backed plane settles at Hertz's deflection plus F / k_b,
// whatever the step. The contact's period at 10 N is 2 pi sqrt(m / S), S = 1.5 F / d_h.
TEST(BackedContact, APressedSphereSettlesAtHertzPlusTheBackingsGive) {
  const double force = 10.0;  // N
  const double dh = std::pow(force / hertzCoefficient(), 2.0 / 3.0);
  const double period = 2 * kPi * std::sqrt(sphereMass() / (1.5 * force / dh));
  for (const int steps : kStepsPerContact) {
    const double dt = period / steps;
    double settled[3] = {0, 0, 0};
    const double backings[3] = {0.0, 2e5, kEstimate};
    for (int b = 0; b < 3; ++b) {
      // The press: a gravity of F / m.
      PhysicsWorld world(table(0.1), hertzSolver(dt), Eigen::Vector3d(0, 0, -force / sphereMass()));
      backedFloor(world, backings[b]);
      Body* s = sphere(world, Vector3d(0, 0, kR), Vector3d::Zero());
      // 300 periods: e = 0.1 damps the release's oscillation by e per half period or so, to
      // rounding long before.
      for (int i = 0; i < 300 * steps; ++i) world.step();
      settled[b] = kR - height(s);
      const double expected = staticDeflection(force, backings[b]);
      EXPECT_NEAR(settled[b], expected, 1e-6 * expected)
          << "k_b " << backings[b] << ", " << steps << " steps per period";
    }
    for (int b = 1; b < 3; ++b) {
      const double give = force / backings[b];
      EXPECT_NEAR(settled[b] - settled[0], give, 0.01 * give)
          << "k_b " << backings[b] << ", " << steps << " steps per period";
    }
  }
}

// The normal impact of the series law, m d'' = -(F_e(d) + 2 sqrt(5/6) beta sqrt(S(d) m) d'),
// by RK4 from d = 0, d' = v: the rebound speed over v and the contact's duration.
struct Impact {
  double restitution = 0, duration = 0;  // -, s
};
Impact rk4Impact(const HertzMindlinLaw& law, double kb, double m, double v) {
  const double c = 4.0 / 3.0 * law.e_star * std::sqrt(kR);
  auto accel = [&](double d, double rate) {
    if (d <= 0) return 0.0;
    const double f = seriesForce(c, kb, d);
    const double dh = std::pow(f / c, 2.0 / 3.0);
    const double sn = 2.0 * law.e_star * std::sqrt(kR * dh);
    const double s = kb > 0 ? 1.0 / (1.0 / sn + 1.0 / kb) : sn;
    return -(f + 2.0 * std::sqrt(5.0 / 6.0) * law.beta * std::sqrt(s * m) * rate) / m;
  };
  // Elastic Hertz's duration as the scale of the step (a backing only lengthens the contact).
  const double dmax = std::pow(15.0 * m * v * v / (16.0 * c * 0.75), 0.4);
  const double h = 2.9432 * dmax / v / 20000;
  double d = 0, rate = v, t = 0;
  Impact out;
  for (int i = 0; i < 10000000; ++i) {
    const double k1d = rate, k1v = accel(d, rate);
    const double k2d = rate + 0.5 * h * k1v, k2v = accel(d + 0.5 * h * k1d, k2d);
    const double k3d = rate + 0.5 * h * k2v, k3v = accel(d + 0.5 * h * k2d, k3d);
    const double k4d = rate + h * k3v, k4v = accel(d + h * k3d, k4d);
    const double nd = d + h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
    const double nrate = rate + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (nd <= 0 && i > 0) {
      const double frac = d / (d - nd);  // the crossing, linearly within the step
      out.duration = t + frac * h;
      out.restitution = -(rate + frac * (nrate - rate)) / v;
      return out;
    }
    d = nd, rate = nrate, t += h;
  }
  return out;
}

// The world's impact on a backed plane at 1 m/s against the RK4 of the same law.
TEST(BackedContact, AnImpactOnABackedPlaneIsTheSeriesLaw) {
  const double v = 1.0, m = sphereMass();
  for (const double e : {0.5, 0.9}) {
    const HertzMindlinLaw law = ribbonSteel(e);
    for (const double kb : {2e4, 2e5, kEstimate}) {
      const Impact ref = rk4Impact(law, kb, m, v);
      for (const int steps : kStepsPerContact) {
        const double dt = ref.duration / steps;
        PhysicsWorld world(table(e), hertzSolver(dt), Eigen::Vector3d(0, 0, 0));
        backedFloor(world, kb);
        // Starts a tenth of a step's travel above the plane.
        Body* s = sphere(world, Vector3d(0, 0, kR + 0.1 * v * dt), Vector3d(0, 0, -v));
        int inContact = 0;  // steps that started with a positive overlap
        bool ended = false;
        for (int i = 0; i < 4 * steps && !ended; ++i) {
          if (kR - height(s) > 0) ++inContact;
          world.step();
          if (inContact > 0 && kR - height(s) <= 0) ended = true;
        }
        ASSERT_TRUE(ended) << "k_b " << kb << " e " << e;
        const double rebound = speedZ(s) / v;
        std::printf(
            "impact 1 m/s, e %.1f, k_b %.2g N/m, %d steps: restitution %.4f (RK4 %.4f), "
            "duration %.2f us (RK4 %.2f us)\n",
            e, kb, steps, rebound, ref.restitution, 1e6 * inContact * dt, 1e6 * ref.duration);
        EXPECT_NEAR(rebound, ref.restitution, 0.01 * ref.restitution)
            << "k_b " << kb << " e " << e << ", " << steps << " steps";
        EXPECT_NEAR(inContact * dt, ref.duration, dt + 0.01 * ref.duration)
            << "k_b " << kb << " e " << e << ", " << steps << " steps";
      }
    }
  }
}

// Elastic (e = 1): at the deepest point the kinetic energy is all in the contact, Hertz's
// 8/15 E* sqrt(R*) d_h^2.5 plus the backing's F^2 / (2 k_b), to the integrator's 0.4 %.
TEST(BackedContact, AnElasticImpactStoresItsEnergyInTheContactAndTheBacking) {
  const double v = 1.0, m = sphereMass(), kb = 2e5;
  const Impact ref = rk4Impact(ribbonSteel(1.0), kb, m, v);
  const double dt = ref.duration / 200;
  PhysicsWorld world(table(1.0), hertzSolver(dt), Eigen::Vector3d(0, 0, 0));
  backedFloor(world, kb);
  Body* s = sphere(world, Vector3d(0, 0, kR + 0.1 * v * dt), Vector3d(0, 0, -v));
  double peak = 0;
  for (int i = 0; i < 400; ++i) {
    world.step();
    peak = std::max(peak, world.contactEnergy());
  }
  const double kinetic = 0.5 * m * v * v;
  EXPECT_NEAR(peak, kinetic, 0.01 * kinetic);
  EXPECT_NEAR(speedZ(s), v, 0.01 * v) << "an elastic rebound";
}

// The mill's trough carries mill.trough_stiffness: a sphere pressed onto the trough's bottom
// settles at Hertz plus F / k_b (the trough's curvature, R_t = 0.186 m, is taken as flat by the
// contacts, as for a rigid trough).
TEST(BackedContact, TheMillsTroughCarriesTheKeysBacking) {
  const double force = 10.0, kb = 2e5;
  const double dh = std::pow(force / hertzCoefficient(), 2.0 / 3.0);
  const double dt = 2 * kPi * std::sqrt(sphereMass() / (1.5 * force / dh)) / 100;
  for (const double k : {0.0, kb}) {
    SolverSpec solver = hertzSolver(dt);
    solver.broadphase_half_extent = 0.5;
    PhysicsWorld world(table(0.1), solver, Eigen::Vector3d(0, 0, -force / sphereMass()));
    MillSpec spec;
    spec.bar_trough_gap = 1e-3;
    if (k > 0) spec.trough_stiffness = k;
    Mill mill(spec, world, 0.0);
    const double bottom = -spec.troughRadius();
    Body* s = sphere(world, Vector3d(0, 0, bottom + kR), Vector3d::Zero());
    for (int i = 0; i < 300 * 100; ++i) world.step();
    const double settled = height(s) - (bottom + kR);
    const double expected = staticDeflection(force, k);
    EXPECT_NEAR(-settled, expected, 1e-6 * expected) << "trough stiffness " << k;
  }
}

// The keys: unset, mill.trough_stiffness is written as a comment (a rigid mill's resolved
// configuration keeps its keys); the Mill refuses it under rigid contacts, and the clumped
// mill (rigid clump contacts) refuses it with a message naming the key.
TEST(BackedContact, TheKeyIsRefusedWhereTheContactsAreRigid) {
  {
    MillSpec spec;
    ParamSet p;
    spec.registerParams(p, "mill");
    p.apply();
    EXPECT_NE(p.toYaml("t").find("# trough_stiffness: 0"), std::string::npos);
    EXPECT_EQ(spec.troughStiffness(), 0.0);
  }
  {
    MillSpec spec;
    ParamSet p;
    spec.registerParams(p, "mill");
    p.readAssignment("mill.trough_stiffness=1.2e7");
    p.apply();
    EXPECT_EQ(spec.troughStiffness(), 1.2e7);
    EXPECT_NE(p.toYaml("t").find("\n  trough_stiffness: "), std::string::npos);
  }
  MillSpec spec;
  spec.trough_stiffness = kEstimate;
  SolverSpec rigid;
  rigid.contact_model = ContactModel::Rigid;
  PhysicsWorld world(table(0.5), rigid);
  try {
    Mill mill(spec, world, 0.0);
    ADD_FAILURE() << "a backed trough under rigid contacts was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mill.trough_stiffness"), std::string::npos) << e.what();
  }

  ClumpedMillSpec clumped;
  EXPECT_NO_THROW(clumped.validate());
  clumped.mill.trough_stiffness = 0.0;
  EXPECT_NO_THROW(clumped.validate());
  clumped.mill.trough_stiffness = kEstimate;
  try {
    clumped.validate();
    ADD_FAILURE() << "the clumped mill accepted a trough stiffness";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mill.trough_stiffness"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rm

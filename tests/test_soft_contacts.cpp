// The explicit Hertz-Mindlin sphere-capsule contact (engine/soft_contacts.hpp) against Hertz's
// closed forms for a head-on impact: an elastic sphere (restitution 1) on a fixed capsule,
// without gravity, at several time steps.
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "engine/body_state.hpp"
#include "engine/materials.hpp"
#include "engine/physics_world.hpp"
#include "engine/soft_contacts.hpp"

namespace rm {
namespace {

constexpr double kR = 0.9e-3;    // m, formula A sphere
constexpr double kBar = 10e-3;   // m, bar radius
constexpr double kRho = 4000.0;  // kg/m^3

struct Impact {
  double duration = 0;    // s, of positive normal force
  double peak = 0;        // N
  double rebound = 0;     // m/s, normal speed after
  double tangential = 0;  // m/s, x speed after
  int steps = 0;
};

Impact impact(double v, double dt, double restitution, double friction = 0.5,
              const Eigen::Vector3d& tangential = Eigen::Vector3d::Zero()) {
  InteractionSpec contact;
  contact.pair(Material::Ribbon, Material::Steel).restitution = restitution;
  contact.pair(Material::Ribbon, Material::Steel).sliding_friction = friction;
  contact.pair(Material::Ribbon, Material::Steel).rolling_friction = 0;
  SolverSpec solver;
  solver.time_step = dt;
  PhysicsWorld world(contact, solver, Eigen::Vector3d(0, 0, 0));
  BodyInfo steel;
  steel.material = Material::Steel;
  // The capsule turned from y onto x, as the soft contact's segment below.
  Body* bar = world.addKinematic(
      world.capsuleShape(kBar, 0.02),
      Eigen::Isometry3d(Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ())),
      steel);
  BodyInfo ribbon;
  ribbon.material = Material::Ribbon;
  const double m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double I = 0.4 * m * kR * kR;
  // Starts 2 um clear of the bar's top, moving down.
  Body* s = world.addDynamic(world.sphereShape(kR), m, Eigen::Vector3d(I, I, I),
                             Eigen::Isometry3d(Eigen::Translation3d(0, 0, kBar + kR + 2e-6)),
                             ribbon, Eigen::Vector3d(tangential.x(), tangential.y(), -v));
  SoftCapsuleContacts soft(world, {bar}, Material::Steel, [](int, double) {
    CapsuleState c;
    c.a = Eigen::Vector3d(-0.01, 0, 0);
    c.b = Eigen::Vector3d(0.01, 0, 0);
    c.radius = kBar;
    return c;
  });
  soft.addSphere(s, kR, Material::Ribbon);
  Impact out;
  bool started = false;
  for (int k = 0; k < 200000; ++k) {
    world.step();
    const SoftContactReading& r = soft.readings()[0];
    if (r.contacts > 0) {
      started = true;
      ++out.steps;
      out.peak = std::max(out.peak, r.normal_force);
    } else if (started && bodyState(s).pose.translation().z() > kBar + kR) {
      break;  // clear of the bar (the damping's pull can outlast the push)
    }
  }
  out.duration = out.steps * dt;
  out.rebound = bodyState(s).velocity.z();
  out.tangential = bodyState(s).velocity.x();
  return out;
}

// Hertz: E* from Table 2 (ribbon G 0.1 GPa, steel 182 GPa, nu 0.25), R* = (1/r + 1/R_bar)^-1,
// m* = m. Maximum overlap d = (15 m v^2 / (16 E* sqrt(R*)))^(2/5), peak force
// 4/3 E* sqrt(R*) d^(3/2), duration 2.9432 d / v (the exact integral of the elastic impact).
struct Hertz {
  double overlap, peak, duration;
};
Hertz hertz(double v) {
  const MaterialSpec& a = materialProperties(Material::Ribbon);
  const MaterialSpec& b = materialProperties(Material::Steel);
  const double e = 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngsModulus() +
                          (1 - b.poisson_ratio * b.poisson_ratio) / b.youngsModulus());
  const double rs = 1.0 / (1.0 / kR + 1.0 / kBar);
  const double m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double d = std::pow(15.0 * m * v * v / (16.0 * e * std::sqrt(rs)), 0.4);
  return {d, 4.0 / 3.0 * e * std::sqrt(rs) * std::pow(d, 1.5), 2.9432 * d / v};
}

// At 2 and 4 m/s and time steps of 1.2, 2.4 and 4.8 us (the bonded mill's A step is 4.8 us):
// the duration to one step plus 2 % (the contact is counted in whole steps), the peak to 2 %,
// and the rebound to 1 % of the impact speed (symplectic Euler conserves energy to O(dt^2)).
TEST(SoftContacts, ElasticImpactMatchesHertz) {
  for (double v : {2.0, 4.0}) {
    const Hertz h = hertz(v);
    for (double dt : {1.2e-6, 2.4e-6, 4.8e-6}) {
      const Impact i = impact(v, dt, 1.0);
      EXPECT_NEAR(i.duration, h.duration, dt + 0.02 * h.duration) << "v " << v << ", dt " << dt;
      EXPECT_NEAR(i.peak, h.peak, 0.02 * h.peak) << "v " << v << ", dt " << dt;
      EXPECT_NEAR(i.rebound, v, 0.01 * v) << "v " << v << ", dt " << dt;
    }
  }
}

// Damping takes energy out, and in EDEM's form (no clamp at F_n = 0) exactly as much as the
// restitution says: the rebound tends to e v as dt -> 0. The damping force is taken from the
// start-of-step velocity, an error first order in dt: per step it misses about half a step's
// change of the damping force, and summed over the contact that is of order beta omega dt of
// the impact speed (omega = pi / T, T the contact's duration), the bound checked here at three
// steps. The clamped law gave 0.472 v for e = 0.4 at every step.
TEST(SoftContacts, RestitutionDampsTheRebound) {
  const double v = 2.0;
  const double omega = std::numbers::pi / hertz(v).duration;
  for (double e : {0.8, 0.4, 0.2}) {
    const double lne = std::log(e);
    const double beta = -lne / std::sqrt(lne * lne + std::numbers::pi * std::numbers::pi);
    for (double dt : {2.4e-6, 1.2e-6, 0.6e-6}) {
      EXPECT_NEAR(impact(v, dt, e).rebound / v, e, beta * omega * dt) << "e " << e << ", dt " << dt;
    }
  }
}

// A sphere arriving with a large tangential speed slides through the whole contact (a sphere
// sticks only if v_t < 7/2 mu (1 + e) v_n = 7 m/s here), so friction is mu F_n throughout and
// takes out exactly mu times the normal impulse: dv_t = mu (v_n + v_rebound), to 2 %.
TEST(SoftContacts, SlidingFrictionIsCoulomb) {
  const double v = 2.0, mu = 0.5, vt = 10.0;
  const Impact i = impact(v, 2.4e-6, 1.0, mu, Eigen::Vector3d(vt, 0, 0));
  const double expected = mu * (v + i.rebound);
  EXPECT_NEAR(vt - i.tangential, expected, 0.02 * expected);
  EXPECT_NEAR(i.rebound, v, 0.02 * v);
}

}  // namespace
}  // namespace rm

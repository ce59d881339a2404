// The Hertz-Mindlin contact law (engine/contact_law.hpp) on the program's own sphere integrator
// (engine/sphere_integrator.hpp), through the particle-impact benchmarks of Chung & Ooi (2011,
// Granular Matter 13, 643-656) as far as they apply to this law: the elastic normal impact of
// two identical spheres and of two unequal ones against Hertz's closed forms, the normal impact
// of a sphere on a rigid plane at several restitutions, and oblique impacts in the sliding
// regime against the impulse relations; and a sphere rolling to rest under rolling friction.
// Each at three time steps: 50, 100 and 200 steps per contact.
//
// Tolerances, fixed from the numerics before running: symplectic Euler keeps an undamped
// oscillation's energy within a band of relative size O((w dt)^2), with w dt ~ pi / (steps per
// contact) <= 0.063 here, i.e. <= 0.4 %; so speeds and peaks are held to 1 %, and a duration
// to one step plus 1 % (a contact starts and ends between two steps).
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hertz_closed_form.hpp"

#include "engine/contact_law.hpp"
#include "engine/materials.hpp"
#include "engine/sphere_integrator.hpp"

namespace rm {
namespace {

constexpr double kRadiusA = 0.9e-3;  // m, formula A sphere
constexpr double kRhoA = 4000.0;     // kg/m^3, formula A
constexpr double kRadiusB = 0.45e-3;
constexpr double kRhoB = 7000.0;

MaterialSpec ribbon(double density) {
  MaterialSpec m = materialProperties(Material::Ribbon);
  m.density = density;
  return m;
}

ContactPairSpec pairOf(double restitution, double friction = 0.5, double rolling = 0.0) {
  ContactPairSpec p;
  p.restitution = restitution;
  p.sliding_friction = friction;
  p.rolling_friction = rolling;
  return p;
}

// What one contact did, sampled once per step.
struct Record {
  double duration = 0;      // s, steps with positive overlap times dt
  double peak_force = 0;    // N, largest normal force
  double peak_overlap = 0;  // m
  double push = 0;          // N s, impulse of the compressive normal force, max(F_n, 0)
  bool ended = false;
};

// Sphere i against sphere j: geometry and relative motion at the start of the step, the law,
// and the forces and torques applied to both.
double sphereSphere(SphereBodies& s, std::size_t a, std::size_t b, const HertzMindlinLaw& law,
                    Eigen::Vector3d& xi, double dt) {
  const Eigen::Vector3d d = s.position[a] - s.position[b];
  const double dist = d.norm();
  ContactPoint c;
  c.overlap = s.radius[a] + s.radius[b] - dist;
  if (c.overlap <= 0) {
    xi.setZero();
    return 0;
  }
  c.normal = d / dist;
  c.r_star = 1.0 / (1.0 / s.radius[a] + 1.0 / s.radius[b]);
  c.m_star = 1.0 / (1.0 / s.mass[a] + 1.0 / s.mass[b]);
  const double ra = s.radius[a] - 0.5 * c.overlap, rb = s.radius[b] - 0.5 * c.overlap;
  const Eigen::Vector3d armA = -ra * c.normal, armB = rb * c.normal;
  c.velocity = s.velocity[a] + s.angular_velocity[a].cross(armA) -
               (s.velocity[b] + s.angular_velocity[b].cross(armB));
  c.angular_velocity = s.angular_velocity[a] - s.angular_velocity[b];
  const ContactForce f = hertzMindlin(law, c, xi, dt);
  s.force[a] += f.force;
  s.force[b] -= f.force;
  s.torque[a] += armA.cross(f.tangential) - ra * f.rolling_per_radius;
  s.torque[b] += armB.cross(-f.tangential) + rb * f.rolling_per_radius;
  return f.normal;
}

// Sphere i against the rigid plane z = 0 (a steel wall: infinite radius and mass).
double spherePlane(SphereBodies& s, std::size_t i, const HertzMindlinLaw& law, Eigen::Vector3d& xi,
                   double dt) {
  ContactPoint c;
  c.overlap = s.radius[i] - s.position[i].z();
  if (c.overlap <= 0) {
    xi.setZero();
    return 0;
  }
  c.normal = Eigen::Vector3d::UnitZ();
  c.r_star = s.radius[i];
  c.m_star = s.mass[i];
  const double r = s.radius[i] - 0.5 * c.overlap;
  const Eigen::Vector3d arm = -r * c.normal;
  c.velocity = s.velocity[i] + s.angular_velocity[i].cross(arm);
  c.angular_velocity = s.angular_velocity[i];
  const ContactForce f = hertzMindlin(law, c, xi, dt);
  s.force[i] += f.force;
  s.torque[i] += arm.cross(f.tangential) - r * f.rolling_per_radius;
  return f.normal;
}

void sample(Record& rec, double fn, double overlap, double dt) {
  if (overlap > 0) {
    rec.duration += dt;
    rec.peak_force = std::max(rec.peak_force, fn);
    rec.peak_overlap = std::max(rec.peak_overlap, overlap);
    rec.push += std::max(fn, 0.0) * dt;
  } else if (rec.duration > 0) {
    rec.ended = true;
  }
}

using testing::Hertz;
using testing::hertz;

constexpr int kStepsPerContact[] = {50, 100, 200};

// Two spheres flying at each other (no gravity), 1 um apart at the start; returns the record
// and leaves the spheres' final states in `s`.
Record headOn(SphereBodies& s, const HertzMindlinLaw& law, double dt) {
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();
  Record rec;
  for (int step = 0; step < 10'000'000 && !rec.ended; ++step) {
    const double overlap = s.radius[0] + s.radius[1] - (s.position[0] - s.position[1]).norm();
    const double fn = sphereSphere(s, 0, 1, law, xi, dt);
    sample(rec, fn, overlap, dt);
    integrate(s, Eigen::Vector3d::Zero(), dt);
  }
  return rec;
}

TEST(ChungOoi, TwoIdenticalSpheresMeetAsHertzSays) {
  // Test 1: elastic normal impact of two identical spheres, each at 1 m/s (2 m/s closing).
  const HertzMindlinLaw law =
      HertzMindlinLaw::between(ribbon(kRhoA), ribbon(kRhoA), pairOf(1.0, 0.0));
  const double v = 1.0;
  SphereBodies probe;
  probe.add(Eigen::Vector3d::Zero(), kRadiusA, kRhoA);
  const double m = probe.mass[0];
  const Hertz h = hertz(law.e_star, 0.5 * kRadiusA, 0.5 * m, 2 * v);
  for (int n : kStepsPerContact) {
    const double dt = h.duration / n;
    SphereBodies s;
    const double gap = 2 * kRadiusA + 1e-6;
    s.add(Eigen::Vector3d(0, 0, 0.5 * gap), kRadiusA, kRhoA, Eigen::Vector3d(0, 0, -v));
    s.add(Eigen::Vector3d(0, 0, -0.5 * gap), kRadiusA, kRhoA, Eigen::Vector3d(0, 0, v));
    const Record r = headOn(s, law, dt);
    ASSERT_TRUE(r.ended);
    EXPECT_NEAR(r.duration, h.duration, dt + 0.01 * h.duration) << n << " steps";
    EXPECT_NEAR(r.peak_overlap, h.overlap, 0.01 * h.overlap) << n << " steps";
    EXPECT_NEAR(r.peak_force, h.force, 0.01 * h.force) << n << " steps";
    EXPECT_NEAR(s.velocity[0].z(), v, 0.01 * v) << n << " steps";
    EXPECT_NEAR(s.velocity[1].z(), -v, 0.01 * v) << n << " steps";
  }
}

TEST(ChungOoi, UnequalSpheresUseTheEffectiveRadiusAndMass) {
  // Test 4 (spheres of different radii, here also of different materials' densities): an A
  // sphere at rest struck by a B sphere at 2 m/s. Hertz with R* and m*; the momentum is
  // exchanged pairwise, so it is conserved to rounding; and the elastic rebound speeds are
  // those of an elastic collision of point masses.
  const HertzMindlinLaw law =
      HertzMindlinLaw::between(ribbon(kRhoA), ribbon(kRhoB), pairOf(1.0, 0.0));
  const double v = 2.0;
  SphereBodies probe;
  probe.add(Eigen::Vector3d::Zero(), kRadiusA, kRhoA);
  probe.add(Eigen::Vector3d::Zero(), kRadiusB, kRhoB);
  const double mA = probe.mass[0], mB = probe.mass[1];
  const double rStar = 1.0 / (1.0 / kRadiusA + 1.0 / kRadiusB);
  const double mStar = 1.0 / (1.0 / mA + 1.0 / mB);
  const Hertz h = hertz(law.e_star, rStar, mStar, v);
  for (int n : kStepsPerContact) {
    const double dt = h.duration / n;
    SphereBodies s;
    s.add(Eigen::Vector3d::Zero(), kRadiusA, kRhoA);
    s.add(Eigen::Vector3d(0, 0, kRadiusA + kRadiusB + 1e-6), kRadiusB, kRhoB,
          Eigen::Vector3d(0, 0, -v));
    const Record r = headOn(s, law, dt);
    ASSERT_TRUE(r.ended);
    EXPECT_NEAR(r.duration, h.duration, dt + 0.01 * h.duration) << n << " steps";
    EXPECT_NEAR(r.peak_overlap, h.overlap, 0.01 * h.overlap) << n << " steps";
    EXPECT_NEAR(r.peak_force, h.force, 0.01 * h.force) << n << " steps";
    const double p = mA * s.velocity[0].z() + mB * s.velocity[1].z();
    EXPECT_NEAR(p, -mB * v, 1e-12 * mB * v) << n << " steps";
    EXPECT_NEAR(s.velocity[0].z(), -2 * mB / (mA + mB) * v, 0.01 * v) << n << " steps";
    EXPECT_NEAR(s.velocity[1].z(), (mA - mB) / (mA + mB) * v, 0.01 * v) << n << " steps";
  }
}

// A sphere falling onto the plane at v (no gravity: the impact alone); returns the rebound
// velocity and fills the record.
Eigen::Vector3d onPlane(const HertzMindlinLaw& law, const Eigen::Vector3d& velocity, double dt,
                        Record& rec, Eigen::Vector3d* spin = nullptr) {
  SphereBodies s;
  s.add(Eigen::Vector3d(0, 0, kRadiusA + 1e-6), kRadiusA, kRhoA, velocity);
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();
  for (int step = 0; step < 10'000'000 && !rec.ended; ++step) {
    const double overlap = kRadiusA - s.position[0].z();
    const double fn = spherePlane(s, 0, law, xi, dt);
    sample(rec, fn, overlap, dt);
    integrate(s, Eigen::Vector3d::Zero(), dt);
  }
  if (spin) *spin = s.angular_velocity[0];
  return s.velocity[0];
}

// The rebound ratio of the normal equation m d'' = -k d^1.5 - c d^0.25 d' (the law on a plane,
// head on) by a classical RK4 at 20,000 steps per contact, independently of the code under
// test. The ratio depends on beta alone; `limitTension` clamps the force at zero.
double referenceRebound(double beta, bool limitTension) {
  // Units: k = m = v0 = 1 (the ratio is scale free). S_n = 3/2 k sqrt(d).
  const double c = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(1.5);
  auto acc = [&](double d, double v) {
    if (d <= 0) return 0.0;
    double f = std::pow(d, 1.5) + c * std::pow(d, 0.25) * v;
    if (limitTension) f = std::max(f, 0.0);
    return -f;
  };
  const double h = 3.2 / 20000;  // the elastic contact lasts ~3.2 time units
  double d = 0, v = 1;
  for (int i = 0; i < 1'000'000; ++i) {
    const double k1d = v, k1v = acc(d, v);
    const double k2d = v + 0.5 * h * k1v, k2v = acc(d + 0.5 * h * k1d, v + 0.5 * h * k1v);
    const double k3d = v + 0.5 * h * k2v, k3v = acc(d + 0.5 * h * k2d, v + 0.5 * h * k2v);
    const double k4d = v + h * k3v, k4v = acc(d + h * k3d, v + h * k3v);
    d += h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (d <= 0 && v < 0) return -v;
  }
  return -1;
}

TEST(ChungOoi, ASphereReboundsFromAPlaneAtTheRestitution) {
  // Test 2: normal impact on a rigid plane at 2 m/s for restitutions 0.1-0.9. EDEM's law keeps
  // the damping's pull at the end of the contact; the rebound is then e (the RK4 reference
  // agrees with e to 1e-6, asserted, so the reference checks the law's claim, not only our
  // integration of it). Clamped at zero it is faster: the measured figures are the RK4's.
  const MaterialSpec steel = materialProperties(Material::Steel);
  const double v = 2.0;
  for (double e : {0.1, 0.3, 0.4, 0.5, 0.7, 0.9}) {
    for (bool clamp : {false, true}) {
      HertzMindlinLaw law = HertzMindlinLaw::between(ribbon(kRhoA), steel, pairOf(e));
      law.limit_tension = clamp;
      const double expected = referenceRebound(law.beta, clamp);
      if (!clamp) {
        EXPECT_NEAR(expected, e, 1e-6) << "e " << e;
      } else {
        // Dropping a pull can only make the rebound faster.
        EXPECT_GT(expected, e + 1e-3) << "e " << e;
      }
      SphereBodies probe;
      probe.add(Eigen::Vector3d::Zero(), kRadiusA, kRhoA);
      const Hertz h = hertz(law.e_star, kRadiusA, probe.mass[0], v);
      for (int n : kStepsPerContact) {
        Record r;
        const Eigen::Vector3d after = onPlane(law, Eigen::Vector3d(0, 0, -v), h.duration / n, r);
        ASSERT_TRUE(r.ended);
        EXPECT_NEAR(after.z() / v, expected, 0.01)
            << "e " << e << (clamp ? " clamped" : "") << ", " << n << " steps";
      }
    }
  }
}

TEST(ChungOoi, ObliqueImpactsInTheSlidingRegimeFollowTheImpulseRelations) {
  // Tests 6-7 where the sphere slides throughout: when tan(theta) > 7/2 mu (1 + e) (theta
  // from the normal), the contact point never stops slipping and the tangential impulse is mu
  // times the compressive normal impulse J+ (friction sees max(F_n, 0)), so exactly
  //   v_t' = v_t - mu J+ / m,    w' r = 5/2 mu J+ / m,
  // whatever the normal law. Clamped, J+ is the whole normal impulse m (v_n + v_n'); with
  // EDEM's pull at the end of the contact the net impulse is less than J+, and the sphere
  // leaves with more spin and less tangential speed than the net impulse alone would say.
  const MaterialSpec steel = materialProperties(Material::Steel);
  const double e = 0.4, mu = 0.5, speed = 2.0;
  ASSERT_GT(std::tan(70.0 * std::numbers::pi / 180), 3.5 * mu * (1 + e));
  SphereBodies probe;
  probe.add(Eigen::Vector3d::Zero(), kRadiusA, kRhoA);
  const double m = probe.mass[0];
  for (bool clamp : {false, true}) {
    HertzMindlinLaw law = HertzMindlinLaw::between(ribbon(kRhoA), steel, pairOf(e, mu));
    law.limit_tension = clamp;
    const double rebound = referenceRebound(law.beta, clamp);
    for (double deg : {70.0, 75.0, 80.0, 85.0}) {
      const double th = deg * std::numbers::pi / 180;
      const double vn = speed * std::cos(th), vt = speed * std::sin(th);
      const Hertz h = hertz(law.e_star, kRadiusA, m, vn);
      for (int n : kStepsPerContact) {
        Record r;
        Eigen::Vector3d w;
        const Eigen::Vector3d after =
            onPlane(law, Eigen::Vector3d(vt, 0, -vn), h.duration / n, r, &w);
        ASSERT_TRUE(r.ended);
        const std::string at = std::to_string(deg) + " deg, " + std::to_string(n) + " steps" +
                               (clamp ? ", clamped" : "");
        const double dv = mu * r.push / m;
        EXPECT_NEAR(after.x(), vt - dv, 0.01 * dv) << at;
        // Rolling +x on z = 0 turns about +y.
        EXPECT_NEAR(w.y() * kRadiusA, 2.5 * dv, 0.01 * 2.5 * dv) << at;
        EXPECT_NEAR(after.z(), rebound * vn, 0.01 * vn) << at;
        if (clamp) {
          EXPECT_NEAR(r.push, m * (vn + after.z()), 1e-3 * m * vn) << at;
        }
      }
    }
  }
}

TEST(RollingFriction, ARollingSphereDeceleratesAtTheModelsRateAndStops) {
  // A sphere rolling without slip on a steel plane under gravity, rolling friction mu_r: the
  // constant torque mu_r r m g and the friction that keeps it rolling give the deceleration
  // 5/7 mu_r g (I = 2/5 m r^2), so it stops after v0 / (5/7 mu_r g). Held to 2 % (the contact
  // spring's small oscillations about rolling average out over the run), and once stopped it
  // stays: each step can reverse the spin by at most mu_r r m g dt / I, a surface speed of
  // 2.5 mu_r g dt (2.5e-6 m/s at dt 1e-5), so 1e-3 v0 is a generous bound on what is left.
  const MaterialSpec steel = materialProperties(Material::Steel);
  const double muR = 0.01, g = 9.81, v0 = 0.05;
  const HertzMindlinLaw law = HertzMindlinLaw::between(ribbon(kRhoA), steel, pairOf(0.4, 0.5, muR));
  const double a = 5.0 / 7.0 * muR * g;
  const double tStop = v0 / a;
  for (double dt : {5e-6, 1e-5, 2e-5}) {
    SphereBodies s;
    // Resting at its static overlap under its weight (Hertz), so that it starts settled.
    s.add(Eigen::Vector3d::Zero(), kRadiusA, kRhoA);
    const double weight = s.mass[0] * g;
    const double d0 = std::pow(weight / (4.0 / 3.0 * law.e_star * std::sqrt(kRadiusA)), 2.0 / 3.0);
    s.position[0] = Eigen::Vector3d(0, 0, kRadiusA - d0);
    s.velocity[0] = Eigen::Vector3d(v0, 0, 0);
    s.angular_velocity[0] = Eigen::Vector3d(0, v0 / kRadiusA, 0);
    Eigen::Vector3d xi = Eigen::Vector3d::Zero();
    const long long steps = static_cast<long long>(1.5 * tStop / dt);
    double vHalf = -1, xStop = 0, vLate = 0;
    for (long long k = 0; k < steps; ++k) {
      spherePlane(s, 0, law, xi, dt);
      integrate(s, Eigen::Vector3d(0, 0, -g), dt);
      const double t = (k + 1) * dt;
      if (vHalf < 0 && t >= 0.5 * tStop) vHalf = s.velocity[0].x();
      if (xStop == 0 && t >= 1.2 * tStop) xStop = s.position[0].x();
      if (t >= 1.2 * tStop) vLate = std::max(vLate, std::fabs(s.velocity[0].x()));
    }
    EXPECT_NEAR(vHalf, 0.5 * v0, 0.02 * 0.5 * v0) << "dt " << dt;
    EXPECT_LT(vLate, 1e-3 * v0) << "dt " << dt;
    // Distance rolled: v0^2 / 2a; none of it after the stop.
    EXPECT_NEAR(xStop, v0 * v0 / (2 * a), 0.02 * v0 * v0 / (2 * a)) << "dt " << dt;
    EXPECT_LT(std::fabs(s.position[0].x() - xStop), 1e-3 * v0 * v0 / (2 * a)) << "dt " << dt;
  }
}

}  // namespace
}  // namespace rm

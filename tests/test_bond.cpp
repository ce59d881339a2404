// Bonds on one, two and ten spheres against the beam-bond formulas and the exact statics of
// the discrete chain, at several time steps, for both bond backends (the kernel and the
// constraint bonds it replaces).
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "engine/body_state.hpp"
#include "engine/bond.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/physics_world.hpp"
#include "world_health.hpp"

namespace rm {
namespace {

// Formula A's sphere and bond (paper Table 6's calibrated E). Stable time steps: the stiffest
// mode of a bonded pair is the shear spring acting at the contact point, which also turns the
// spheres: effective inverse mass 2/m + 2 r^2/(2/5 m r^2) = 7/m, omega = sqrt(7 k_t/m) =
// 1.5e5 rad/s here, so an explicit spring needs dt < 2/omega = 1.3e-5 s for a pair and about
// half that in a chain. We test at 1, 2 and 4 us.
constexpr double kRadius = 0.9e-3;   // m
constexpr double kDensity = 4000.0;  // kg/m^3
const double kSteps[] = {1e-6, 2e-6, 4e-6};
const BondBackend kBackends[] = {BondBackend::Kernel, BondBackend::Constraint};

std::string backendName(BondBackend b) {
  return b == BondBackend::Kernel ? "kernel" : "constraint";
}

BondSpec formulaABond(BondBackend backend = BondBackend::Kernel) {
  BondSpec s;
  s.backend = backend;
  s.youngs_modulus = 60e6;
  s.poisson_ratio = 0.25;
  s.tensile_strength = s.shear_strength = s.compressive_strength = 1e12;  // unbreakable
  return s;
}

// A line of spheres along x, sphere 0 optionally fixed, in a world without gravity.
struct Chain {
  InteractionSpec contact;
  std::unique_ptr<PhysicsWorld> world;
  std::vector<Body*> spheres;
  std::unique_ptr<BondNetwork> bonds;
  double mass = 0, inertia = 0;

  Chain(int n, bool clamped, double dt, const BondSpec& spec, std::uint64_t seed = 1) {
    SolverSpec solver;
    solver.time_step = dt;
    world = std::make_unique<PhysicsWorld>(contact, solver, Eigen::Vector3d(0, 0, 0));
    mass = kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
    inertia = 0.4 * mass * kRadius * kRadius;
    BodyInfo info;
    info.material = Material::Ribbon;
    info.tag = kBondedSphereTag;
    info.rolling_radius = kRadius;
    Shape* shape = world->sphereShape(kRadius);
    for (int i = 0; i < n; ++i) {
      const Eigen::Isometry3d pose(Eigen::Translation3d(2 * kRadius * i, 0, 0));
      info.index = i;
      spheres.push_back(
          i == 0 && clamped
              ? world->addStatic(shape, pose, info)
              : world->addDynamic(shape, mass, Eigen::Vector3d::Constant(inertia), pose, info));
    }
    bonds = std::make_unique<BondNetwork>(*world, spec, seed);
    for (int i = 0; i + 1 < n; ++i) {
      bonds->add(spheres[i], i, kRadius, spheres[i + 1], i + 1, kRadius);
    }
  }
  double dt() const { return world->timeStep(); }
};

// Smooth ramp 0 -> 1 over [0, T] (half cosine), then 1.
double ramp(double t, double T) {
  return t >= T ? 1.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * t / T));
}

// Loads the chain's last sphere with `load(scale)` (ramped over `rampTime`), holds for
// `holdTime`, and returns the time average over the hold of `measure()`. The average of an
// undamped oscillation about the static state is that state, so this reads the static
// response without needing heavy damping.
double staticResponse(Chain& c, const std::function<void(double)>& load,
                      const std::function<double()>& measure, double rampTime, double holdTime) {
  double t = 0, sum = 0;
  long long n = 0;
  while (t < rampTime + holdTime) {
    load(ramp(t, rampTime));
    c.world->step();
    c.bonds->checkBreakage(t);
    t += c.dt();
    if (t > rampTime) {
      sum += measure();
      ++n;
    }
  }
  EXPECT_TRUE(
      testing::worldHealthy(*c.world, Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1)));
  return sum / static_cast<double>(n);
}

Eigen::Vector3d centre(const Body* body) {
  return bodyState(body).pose.translation();
}

// The body's ZYX Euler angle about `axis` (0: roll about x, 1: pitch about y, 2: yaw about z),
// from its rotation matrix as Bullet's btMatrix3x3::getEulerZYX computes it, away from a pitch
// of +-90 degrees (the loads here turn a sphere by a hundredth of a radian at most).
double angleAbout(const Body* body, int axis) {
  const Eigen::Matrix3d r = bodyState(body).pose.linear();
  const double pitch = -std::asin(r(2, 0));
  const double c = std::cos(pitch);
  const double roll = std::atan2(r(2, 1) / c, r(2, 2) / c);
  const double yaw = std::atan2(r(1, 0) / c, r(0, 0) / c);
  return axis == 0 ? roll : (axis == 1 ? pitch : yaw);
}

TEST(BondSection, BeamFormulas) {
  BondSpec s = formulaABond();
  s.radius_multiplier = 0.8;
  const BondSection b = bondSection(s, kRadius, 2 * kRadius);
  const double R = 0.8 * kRadius, L = 2 * kRadius, E = 60e6, G = E / 2.5;
  const double A = std::numbers::pi * R * R, I = std::numbers::pi * std::pow(R, 4) / 4;
  EXPECT_DOUBLE_EQ(b.radius, R);
  EXPECT_NEAR(b.k_normal, E * A / L, 1e-9 * E * A / L);
  EXPECT_NEAR(b.k_shear, G * A / L, 1e-9 * G * A / L);
  EXPECT_NEAR(b.k_bend, E * I / L, 1e-9 * E * I / L);
  EXPECT_NEAR(b.k_twist, G * 2 * I / L, 1e-9 * G * 2 * I / L);
}

TEST(BondStress, MaximumStressRule) {
  const BondSection s = bondSection(formulaABond(), kRadius, 2 * kRadius);
  BondLoad l;
  l.normal = 1.0;
  l.bending = 1e-4;
  l.shear = 0.5;
  l.torsion = 2e-4;
  const BondStress st = bondStress(s, l);
  EXPECT_NEAR(st.tensile, 1.0 / s.area + 1e-4 * s.radius / s.inertia, 1e-6);
  EXPECT_NEAR(st.compressive, -1.0 / s.area + 1e-4 * s.radius / s.inertia, 1e-6);
  EXPECT_NEAR(st.shear, 0.5 / s.area + 2e-4 * s.radius / s.polar, 1e-6);
  BreakMode m;
  EXPECT_FALSE(bondFails(st, {st.tensile * 1.01, st.shear * 1.01, st.compressive * 1.01}, &m));
  EXPECT_TRUE(bondFails(st, {st.tensile * 0.99, st.shear * 2, st.compressive * 2}, &m));
  EXPECT_EQ(m, BreakMode::Tension);
  EXPECT_TRUE(bondFails(st, {st.tensile * 2, st.shear * 0.99, st.compressive * 2}, &m));
  EXPECT_EQ(m, BreakMode::Shear);
  l.normal = -1.0;
  const BondStress sc = bondStress(s, l);
  EXPECT_TRUE(bondFails(sc, {sc.tensile * 2, sc.shear * 2, sc.compressive * 0.99}, &m));
  EXPECT_EQ(m, BreakMode::Compression);
}

// One bond, sphere 0 fixed, a force or torque on sphere 1: every stiffness of the bond and
// the load read back from joint feedback. Static answers for the pair (bond midpoint at r
// from each centre): axial u = F/k_n; transverse force at the centre gives shear F at the
// midpoint and moment F r, so w = F/k_t + F r^2/k_b and the sphere turns by F r/k_b;
// torque T about the axis turns it by T/k_tw; torque M about y turns it by M/k_b.
using BackendAndStep = std::tuple<BondBackend, double>;
std::string backendAndStepName(const ::testing::TestParamInfo<BackendAndStep>& info) {
  return backendName(std::get<0>(info.param)) + "_" +
         std::to_string(static_cast<int>(std::lround(std::get<1>(info.param) * 1e6))) + "us";
}
std::string backendOnlyName(const ::testing::TestParamInfo<BondBackend>& info) {
  return backendName(info.param);
}

class SingleBond : public ::testing::TestWithParam<BackendAndStep> {};

TEST_P(SingleBond, StiffnessesAndFeedback) {
  const auto [backend, dt] = GetParam();
  const BondSpec spec = formulaABond(backend);
  const BondSection s = bondSection(spec, kRadius, 2 * kRadius);
  const double rampT = 2e-3, holdT = 2e-3;
  const double tol = 0.01;  // 1 %: small-deformation statics; strains here are ~1e-3
  {
    Chain c(2, true, dt, spec);
    const double F = 0.05;  // N
    const double u = staticResponse(
        c, [&](double a) { applyBodyForce(c.spheres[1], Eigen::Vector3d(F * a, 0, 0)); },
        [&] { return centre(c.spheres[1]).x() - 2 * kRadius; }, rampT, holdT);
    EXPECT_NEAR(u, F / s.k_normal, tol * F / s.k_normal) << "axial, dt " << dt;
    EXPECT_NEAR(c.bonds->load(0).normal, F, 0.02 * F) << "feedback tension";
  }
  {
    Chain c(2, true, dt, spec);
    const double F = 0.01;
    const double w = staticResponse(
        c, [&](double a) { applyBodyForce(c.spheres[1], Eigen::Vector3d(0, 0, F * a)); },
        [&] { return centre(c.spheres[1]).z(); }, rampT, holdT);
    const double expected = F / s.k_shear + F * kRadius * kRadius / s.k_bend;
    EXPECT_NEAR(w, expected, tol * expected) << "shear, dt " << dt;
    const BondLoad l = c.bonds->load(0);
    EXPECT_NEAR(l.shear, F, 0.02 * F);
    EXPECT_NEAR(l.bending, F * kRadius, 0.02 * F * kRadius);
  }
  {
    Chain c(2, true, dt, spec);
    const double T = 2e-5;  // N m
    const double phi = staticResponse(
        c, [&](double a) { applyBodyTorque(c.spheres[1], Eigen::Vector3d(T * a, 0, 0)); },
        [&] { return angleAbout(c.spheres[1], 0); }, rampT, holdT);
    EXPECT_NEAR(phi, T / s.k_twist, tol * T / s.k_twist) << "torsion, dt " << dt;
    EXPECT_NEAR(c.bonds->load(0).torsion, T, 0.02 * T);
  }
  {
    Chain c(2, true, dt, spec);
    const double M = 2e-5;
    const double phi = staticResponse(
        c, [&](double a) { applyBodyTorque(c.spheres[1], Eigen::Vector3d(0, M * a, 0)); },
        [&] { return angleAbout(c.spheres[1], 1); }, rampT, holdT);
    EXPECT_NEAR(phi, M / s.k_bend, tol * M / s.k_bend) << "bending, dt " << dt;
    EXPECT_NEAR(c.bonds->load(0).bending, M, 0.02 * M);
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, SingleBond,
                         ::testing::Combine(::testing::ValuesIn(kBackends),
                                            ::testing::ValuesIn(kSteps)),
                         backendAndStepName);

// A straight chain of 11 spheres (10 bonds) clamped at sphere 0, transverse tip load P on the
// last centre. Exact statics of this discrete chain: bond j (midpoint at distance d_j from the
// load point) carries shear P and moment P d_j, turns by P d_j/k_b about its midpoint and
// shears by P/k_t, so the tip deflects by w = P (sum_j d_j^2)/k_b + N P/k_t and turns by
// P (sum_j d_j)/k_b. (The continuous cantilever, P l^3/(3 EI), differs from the first sum by
// the midpoint rule's l L^2/12 and by the shear term.)
class ClampedChain : public ::testing::TestWithParam<BackendAndStep> {};

TEST_P(ClampedChain, TipDeflectionMatchesDiscreteStatics) {
  const auto [backend, dt] = GetParam();
  const int nBonds = 10;
  Chain c(nBonds + 1, true, dt, formulaABond(backend));
  const BondSection s = bondSection(formulaABond(backend), kRadius, 2 * kRadius);
  const double P = 1e-3;  // N: tip deflection ~0.15 mm over 18 mm, rotation 0.01 rad
  double sumD = 0, sumD2 = 0;
  for (int j = 1; j <= nBonds; ++j) {
    const double d = (nBonds - j + 0.5) * 2 * kRadius;
    sumD += d;
    sumD2 += d * d;
  }
  const double wExact = P * sumD2 / s.k_bend + nBonds * P / s.k_shear;
  const double phiExact = P * sumD / s.k_bend;
  Body* tip = c.spheres.back();
  // Lowest mode of this cantilever: ~730 rad/s (period 8.6 ms). Ramp over 4 periods and
  // average over 4 more.
  double phi = 0;
  const double w = staticResponse(
      c, [&](double a) { applyBodyForce(tip, Eigen::Vector3d(0, 0, P * a)); },
      [&] {
        phi += angleAbout(tip, 1);
        return centre(tip).z();
      },
      35e-3, 35e-3);
  phi /= std::round(35e-3 / dt);
  // 2 %: geometric nonlinearity at a 0.01 rad tip rotation is ~1e-4; the rest is the
  // residual oscillation left in the hold average.
  EXPECT_NEAR(w, wExact, 0.02 * wExact) << "dt " << dt;
  EXPECT_NEAR(-phi, phiExact, 0.02 * phiExact) << "dt " << dt;
  // And it is near the continuous cantilever (no shear), within the discrete corrections.
  const double l = nBonds * 2 * kRadius;
  const double EI = s.k_bend * s.length;
  EXPECT_NEAR(w, P * l * l * l / (3 * EI), 0.03 * w);
}

INSTANTIATE_TEST_SUITE_P(Backends, ClampedChain,
                         ::testing::Combine(::testing::ValuesIn(kBackends),
                                            ::testing::ValuesIn(kSteps)),
                         backendAndStepName);

// Sub-cycled kernel bonds (bond.substeps): without contacts the sub-cycled trajectory is the
// kernel's own symplectic Euler at the bond step, so the same closed forms hold at a world
// step 2 and 4 times the bond step (4 us), to the same 2 % as above, and a bond breaks at the
// same load. At 16 us a single step would be past the pair's explicit limit
// (2 / sqrt(7 k_t/m) = 14 us): that case only passes if the bonds are really sub-cycled.
class SubSteppedKernel : public ::testing::TestWithParam<int> {};

TEST_P(SubSteppedKernel, ClampedChainAndCantileverBreak) {
  const int n = GetParam();
  const double bondStep = 4e-6;
  BondSpec spec = formulaABond(BondBackend::Kernel);
  spec.substeps = n;
  {
    const int nBonds = 10;
    Chain c(nBonds + 1, true, n * bondStep, spec);
    const BondSection s = bondSection(spec, kRadius, 2 * kRadius);
    const double P = 1e-3;
    double sumD2 = 0;
    for (int j = 1; j <= nBonds; ++j) {
      const double d = (nBonds - j + 0.5) * 2 * kRadius;
      sumD2 += d * d;
    }
    const double wExact = P * sumD2 / s.k_bend + nBonds * P / s.k_shear;
    Body* tip = c.spheres.back();
    const double w = staticResponse(
        c, [&](double a) { applyBodyForce(tip, Eigen::Vector3d(0, 0, P * a)); },
        [&] { return centre(tip).z(); }, 35e-3, 35e-3);
    EXPECT_NEAR(w, wExact, 0.02 * wExact) << "substeps " << n;
  }
  {
    spec.tensile_strength = spec.shear_strength = spec.compressive_strength = 2.9e6;
    Chain c(2, true, n * bondStep, spec);
    const double Pstar = spec.tensile_strength * std::numbers::pi * kRadius * kRadius / 4;
    const double rate = Pstar / 5e-3;
    double t = 0, Pbreak = -1;
    while (t < 10e-3 && c.bonds->liveCount() > 0) {
      applyBodyForce(c.spheres[1], Eigen::Vector3d(0, 0, rate * t));
      c.world->step();
      t += c.dt();
      if (c.bonds->checkBreakage(t) > 0) Pbreak = rate * (t - c.dt());
    }
    // 2 % as for one sub-step; the load is held constant over a world step (n bond steps).
    EXPECT_NEAR(Pbreak, Pstar, 0.02 * Pstar) << "substeps " << n;
  }
}

INSTANTIATE_TEST_SUITE_P(Substeps, SubSteppedKernel, ::testing::Values(2, 4));

// Two-sphere cantilever under a slowly rising tip load: at the midpoint the shear is P and
// the moment P r, so the tensile stress P r R_b/I = 4 P/(pi r^2) (R_b = r) reaches the
// strength first (the shear stress is a quarter of it): P* = sigma pi r^2 / 4.
class BondBreakage : public ::testing::TestWithParam<BondBackend> {};

TEST_P(BondBreakage, TwoSphereCantileverBreaksAtPredictedLoad) {
  for (double dt : kSteps) {
    BondSpec spec = formulaABond(GetParam());
    spec.tensile_strength = spec.shear_strength = spec.compressive_strength = 2.9e6;
    Chain c(2, true, dt, spec);
    const double Pstar = spec.tensile_strength * std::numbers::pi * kRadius * kRadius / 4;
    const double rate = Pstar / 5e-3;  // N/s: P* in 5 ms, ~100 periods of the pair
    double t = 0, Pbreak = -1;
    while (t < 10e-3 && c.bonds->liveCount() > 0) {
      applyBodyForce(c.spheres[1], Eigen::Vector3d(0, 0, rate * t));
      c.world->step();
      t += dt;
      if (c.bonds->checkBreakage(t) > 0) Pbreak = rate * (t - dt);
    }
    ASSERT_GT(Pbreak, 0) << "bond never broke, dt " << dt;
    // 2 %: the pair lags the load by ~1/omega^2 of its rate, and feedback is per step.
    EXPECT_NEAR(Pbreak, Pstar, 0.02 * Pstar) << "dt " << dt;
    ASSERT_EQ(c.bonds->broken().size(), 1u);
    EXPECT_EQ(c.bonds->broken()[0].mode, BreakMode::Tension);
    EXPECT_NEAR(c.bonds->broken()[0].position.x(), kRadius, 0.05 * kRadius);
  }
}

TEST_P(BondBreakage, AxialPullBreaksInTensionAndPushInCompression) {
  BondSpec spec = formulaABond(GetParam());
  spec.tensile_strength = spec.shear_strength = spec.compressive_strength = 2.9e6;
  for (double sign : {1.0, -1.0}) {
    Chain c(2, true, 2e-6, spec);
    const double Fstar = 2.9e6 * std::numbers::pi * kRadius * kRadius;
    double t = 0;
    while (t < 10e-3 && c.bonds->liveCount() > 0) {
      applyBodyForce(c.spheres[1], Eigen::Vector3d(sign * Fstar * t / 5e-3, 0, 0));
      c.world->step();
      t += 2e-6;
      c.bonds->checkBreakage(t);
    }
    ASSERT_EQ(c.bonds->broken().size(), 1u);
    EXPECT_EQ(c.bonds->broken()[0].mode, sign > 0 ? BreakMode::Tension : BreakMode::Compression);
    EXPECT_NEAR(c.bonds->broken()[0].time, 5e-3, 0.02 * 5e-3);
  }
}

// Same seed: the same strengths and the same trajectory to the last bit; another seed: other
// strengths.
TEST_P(BondBreakage, SameSeedSameResult) {
  BondSpec spec = formulaABond(GetParam());
  spec.tensile_strength = spec.shear_strength = spec.compressive_strength = 2.9e6;
  spec.strength_cov = 0.25;
  auto run = [&](std::uint64_t seed, std::vector<double>* strengths) {
    Chain c(8, true, 2e-6, spec, seed);
    for (int i = 0; i < c.bonds->size(); ++i) strengths->push_back(c.bonds->strength(i).tensile);
    for (int k = 0; k < 3000; ++k) {
      applyBodyForce(c.spheres.back(), Eigen::Vector3d(0, 0.01, 0.02));
      c.world->step();
      c.bonds->checkBreakage(k * 2e-6);
    }
    return centre(c.spheres.back());
  };
  std::vector<double> s1, s2, s3;
  const Eigen::Vector3d p1 = run(7, &s1), p2 = run(7, &s2);
  run(8, &s3);
  EXPECT_EQ(s1, s2);
  EXPECT_NE(s1, s3);
  EXPECT_EQ(p1.x(), p2.x());
  EXPECT_EQ(p1.y(), p2.y());
  EXPECT_EQ(p1.z(), p2.z());
}

// The strength draws follow their distribution: 2000 bonds with a 25 % coefficient of
// variation have a mean within 3 standard errors (0.25 / sqrt(2000) = 0.56 %) of the nominal
// strength, an sd within 5 % of 25 % (sampling 1.6 % sd, truncation at +-3 sd -1.1 %), and none
// under the 5 % floor; all three strengths of a bond scale together.
TEST(BondStrengths, DrawsFollowTheirDistribution) {
  BondSpec spec = formulaABond(BondBackend::Kernel);
  spec.tensile_strength = spec.shear_strength = spec.compressive_strength = 2.9e6;
  spec.strength_cov = 0.25;
  Chain c(2001, false, 2e-6, spec, 5);
  const int n = c.bonds->size();
  double mean = 0, var = 0, lowest = 1e300;
  for (int i = 0; i < n; ++i) {
    const BondStrength& b = c.bonds->strength(i);
    EXPECT_EQ(b.shear, b.tensile);
    EXPECT_EQ(b.compressive, b.tensile);
    mean += b.tensile / n;
    lowest = std::min(lowest, b.tensile);
  }
  for (int i = 0; i < n; ++i) var += std::pow(c.bonds->strength(i).tensile - mean, 2) / (n - 1);
  EXPECT_NEAR(mean, 2.9e6, 3 * 0.25 * 2.9e6 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(var) / mean, 0.25, 0.05 * 0.25);
  EXPECT_GE(lowest, 0.05 * 2.9e6);
}

TEST_P(BondBreakage, FragmentsAreComponentsOverLiveBonds) {
  BondSpec spec = formulaABond(GetParam());
  spec.tensile_strength = spec.shear_strength = spec.compressive_strength = 2.9e6;
  Chain c(5, false, 2e-6, spec);
  int n = 0;
  std::vector<int> label = fragmentLabels(*c.bonds, 5, &n);
  EXPECT_EQ(n, 1);
  // Pull the last sphere away hard: its bond breaks, two fragments.
  for (int k = 0; k < 2000 && c.bonds->liveCount() == 4; ++k) {
    applyBodyForce(c.spheres[4], Eigen::Vector3d(20.0, 0, 0));
    applyBodyForce(c.spheres[0], Eigen::Vector3d(-20.0, 0, 0));
    c.world->step();
    c.bonds->checkBreakage(k * 2e-6);
  }
  label = fragmentLabels(*c.bonds, 5, &n);
  EXPECT_GE(n, 2);
  EXPECT_EQ(label[0], 0);
}

// Bonded spheres do not collide while bonded; once the bond breaks, their contact holds them
// apart. Two free spheres are pushed together with a force that breaks the bond in
// compression (at F* = sigma A, an overlap of sigma/E = 4.8 % of 2r) and then keeps pushing
// at 2 F*: without a contact they would pass through each other; with it the split impulse
// removes the overlap within a few steps, and 2,000 steps later the centres are 2r apart to
// 1 % of r.
TEST_P(BondBreakage, BrokenPairCollides) {
  BondSpec spec = formulaABond(GetParam());
  spec.tensile_strength = spec.shear_strength = spec.compressive_strength = 2.9e6;
  Chain c(2, false, 2e-6, spec);
  // The pair's contact points the collision detection kept (the world holds nothing else).
  auto points = [&c] { return c.world->contactPoints(c.spheres[0], c.spheres[1]); };
  const double Fstar = 2.9e6 * std::numbers::pi * kRadius * kRadius;
  double gap = 0;
  for (int k = 0; k < 5000; ++k) {
    const double F = 2.0 * Fstar * std::min(1.0, k / 2500.0);
    applyBodyForce(c.spheres[0], Eigen::Vector3d(F, 0, 0));
    applyBodyForce(c.spheres[1], Eigen::Vector3d(-F, 0, 0));
    c.world->step();
    c.bonds->checkBreakage(c.world->time());
    if (c.bonds->liveCount() == 1) {
      EXPECT_EQ(points(), 0) << "bonded spheres in contact, step " << k;
    } else {
      gap = (centre(c.spheres[1]) - centre(c.spheres[0])).norm() - 2 * kRadius;
    }
  }
  ASSERT_EQ(c.bonds->broken().size(), 1u);
  EXPECT_EQ(c.bonds->broken()[0].mode, BreakMode::Compression);
  EXPECT_GT(points(), 0);
  EXPECT_GT(gap, -0.01 * kRadius);
}

// A ribbon placed at a tilted pose, moving and spinning as one rigid body: its spheres start
// at pose * (the grid's centres) with v + omega x r, and in free flight (no gravity) the bonds
// carry it as a rigid body, so after 0.01 s every sphere is where the rigid motion puts it.
// Spin at 2 rad/s needs a centripetal bond force m omega^2 r (r <= 30 mm): a stretch of
// m omega^2 r / k_n ~ 2e-11 m, so 1 um is a loose bound for the integration of the rotation.
TEST_P(BondBreakage, RibbonPlacedAtAnyPoseMovesRigidly) {
  InteractionSpec contact;
  SolverSpec solver;
  solver.time_step = 2e-6;
  PhysicsWorld world(contact, solver, Eigen::Vector3d(0, 0, 0));
  RibbonSpec spec;
  spec.length = 10.8e-3;
  spec.width = 5.4e-3;  // 6 x 3 spheres
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.01, -0.02, 0.03);
  const Eigen::Vector3d v(0.3, -0.2, -1.0), w(0, 2.0, 0);
  BondedRibbon ribbon(world, spec, formulaABond(GetParam()), pose, 1, v, w);
  const std::vector<Eigen::Vector3d> local = spec.centres();
  ASSERT_EQ(ribbon.sphereCount(), 18);
  ASSERT_EQ(ribbon.bonds().size(), 6 * 2 + 5 * 3);
  for (int i = 0; i < ribbon.sphereCount(); ++i) {
    EXPECT_LT((ribbon.position(i) - pose * local[i]).norm(), 1e-12);
  }
  const int steps = 5000;
  for (int k = 0; k < steps; ++k) {
    world.step();
    ribbon.bonds().checkBreakage(world.time());
  }
  const double t = steps * solver.time_step;
  Eigen::Isometry3d later = Eigen::Isometry3d::Identity();
  later.linear() = Eigen::AngleAxisd(w.norm() * t, w.normalized()) * pose.linear();
  later.translation() = pose.translation() + v * t;
  for (int i = 0; i < ribbon.sphereCount(); ++i) {
    EXPECT_LT((ribbon.position(i) - later * local[i]).norm(), 1e-6) << "sphere " << i;
  }
  EXPECT_EQ(ribbon.bonds().liveCount(), ribbon.bonds().size());
}

INSTANTIATE_TEST_SUITE_P(Backends, BondBreakage, ::testing::ValuesIn(kBackends), backendOnlyName);

// The explicit stability limit of bond.hpp (bondStableTimeStep) against the kernel itself: an
// 8 x 8 formula A grid, no gravity or contacts, every sphere spun at 1 rad/s about the grid's
// normal (the shear-rotation mode the limit says is the stiffest). At 0.9 of the limit the spin
// stays bounded (the bonds' damping takes it out); at 1.1 of it the mode grows without bound.
// The closed form is 0.604 sqrt(m / k_n) for this bond; the 8 x 8 lattice's own spectral limit
// is a little higher (0.609 for 10 x 6), inside the 10 % either side.
TEST(BondStability, ClosedFormLimitSeparatesStableFromUnstable) {
  RibbonSpec r;
  r.width = r.length = 8 * r.sphereDiameter();
  BondSpec bond = formulaABond();
  bond.damping_ratio = 0.05;
  const BondStepLimit limit =
      gridBondStepLimit(bond, r.sphere_radius, r.sphereMass(), r.spheresLong(), r.spheresWide());
  const BondSection sec = bondSection(bond, r.sphere_radius, 2 * r.sphere_radius);
  EXPECT_NEAR(limit.time_step / std::sqrt(r.sphereMass() / sec.k_normal), 0.604, 0.002);
  EXPECT_STREQ(limit.mode, "shear-rotation");
  auto largestSpin = [&](double dt) {
    InteractionSpec contact;
    SolverSpec solver;
    solver.time_step = dt;
    PhysicsWorld world(contact, solver, Eigen::Vector3d(0, 0, 0));
    BondedRibbon ribbon(world, r, bond, Eigen::Isometry3d::Identity(), 1);
    // The ribbon frame's y (its thickness) is the grid's normal.
    for (int i = 0; i < ribbon.sphereCount(); ++i) {
      Body* s = ribbon.sphere(i);
      setBodyVelocity(s, bodyState(s).velocity, Eigen::Vector3d(0, 1, 0));
    }
    double spin = 0;
    for (int k = 0; k < 1500; ++k) {
      world.step();
      for (int i = 0; i < ribbon.sphereCount(); ++i) {
        const double w = bodyState(ribbon.sphere(i)).angular_velocity.norm();
        spin = std::isfinite(w) ? std::max(spin, w) : 1e300;
      }
      if (spin > 1e6) break;
    }
    return spin;
  };
  EXPECT_LT(largestSpin(0.9 * limit.time_step), 3.0);  // rad/s: bounded
  EXPECT_GT(largestSpin(1.1 * limit.time_step), 1e6);  // rad/s: grew without bound
}

}  // namespace
}  // namespace rm

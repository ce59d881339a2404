// A bar sweeping a bonded plate along a flat steel floor, through the bonded mill's 1 mm gap:
// the mechanics behind the bonded mill's long "sweep" events (docs/validation/bonded_mill.md),
// measured in isolation.
//
// Set-up: a 5 x 5 plate of formula A spheres (0.9 mm, the calibrated bond) rests on the floor;
// a 20 mm bar (a capsule along y), its underside 1 mm above the floor, comes along x at the
// bar speed of 50 rpm (0.916 m/s), meets the plate's trailing row and pushes it. The bar's
// contacts are the mill's Hertz-Mindlin law, the floor's Bullet's rigid ones (the mill under
// contact.model rigid); the last test puts the floor on Hertz contacts, as the bonded mill's
// default puts its trough, with and without the trough's backing (mill.trough_stiffness); the
// last with the ribbon-steel contacts plastic (contact.ribbon_steel.yield_pressure).
//
// Statics: a 1.8 mm sphere on the floor meets the bar 1 mm above it where the contact normal
// points 68 deg below the horizontal, n = (0.375, -0.927). With the bar's friction T along the
// tangent (0.927, 0.375), the sphere slides on the floor once
//   0.375 F + 0.927 T > mu (0.927 F - 0.375 T + W),
// which needs only T > 0.079 F + 0.45 W for mu = 0.5: far less than the bar's mu F. So the
// plate is swept, not wedged, and every term of the balance but the weight W scales with the
// bar force F: once sliding, any F balances. The force a sweep carries is then not set by the
// load it moves (the plate's friction, mu W, is mN) but left over from how the plate was caught.
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "common/formula_bond.hpp"
#include "engine/body_state.hpp"
#include "engine/bond.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/materials.hpp"
#include "engine/physics_world.hpp"
#include "engine/soft_contacts.hpp"

namespace rm {
namespace {

constexpr double kBarRadius = 0.01;  // m
constexpr double kGap = 1e-3;        // m, bar underside above the floor
constexpr double kBarSpeed = 0.916;  // m/s, 50 rpm at the bar-centre radius 0.175 m

struct Sweep {
  double steady_force = 0;  // N, mean bar normal force over the last 40 ms
  double force_spread = 0;  // -, (max - min) / mean of that force over the last 40 ms
  double plate_speed = 0;   // m/s, mean x speed of the plate over the last 40 ms
  double mass = 0;          // kg, the plate's
  double weight = 0;        // N, the plate's
  int contacts = 0;         // spheres touching the bar at the end
  int bonds_broken = 0;
};

// ramp: the bar's speed rises from 0 to kBarSpeed over this time after it starts (0: it
// arrives at full speed, an impact); approach: its underside's leading point starts this far
// behind the plate's trailing sphere (negative: already pressed into it by that much).
// model: the floor's contacts (Rigid: Bullet's solver; Hertz: the Hertz world's, as the bonded
// mill's trough under its default contact.model hertz); floorBacking (N/m, Hertz only): the
// floor's backing, as mill.trough_stiffness gives the trough (0 rigid).
// yieldPressure (Pa, Hertz only): the ribbon-steel contacts' (bar and floor) plastic limit,
// contact.ribbon_steel.yield_pressure (0 elastic).
Sweep sweep(double ramp, double approach, ContactModel model = ContactModel::Rigid,
            double floorBacking = 0, double yieldPressure = 0) {
  InteractionSpec contact;  // Table 3: ribbon-steel mu 0.5, floor and bar alike
  contact.pair(Material::Ribbon, Material::Steel).yield_pressure = yieldPressure;
  SolverSpec solver;
  solver.contact_model = model;
  solver.threads = 1;
  const RibbonSpec formula = formulaBondedRibbon(Formula::A);
  RibbonSpec plate = formula;
  plate.length = 5 * plate.sphereDiameter();
  plate.width = 5 * plate.sphereDiameter();
  const BondSpec bond = resolveFormulaBond(BondSpec{}, BondOverrides{}, Formula::A);
  const BondSection section = bondSection(bond, plate.sphere_radius, plate.sphereDiameter());
  // The bonded mill's automatic step (bonded_mill.hpp): 0.4 sqrt(m / k_n).
  solver.time_step = 0.4 * std::sqrt(plate.sphereMass() / section.k_normal);
  solver.broadphase_half_extent = 0.15;
  PhysicsWorld world(contact, solver, Eigen::Vector3d(0, 0, -9.81));
  const double r = plate.sphere_radius, dt = solver.time_step;

  BodyInfo steel;
  steel.material = Material::Steel;
  BodyInfo floorInfo = steel;
  floorInfo.backing_stiffness = floorBacking;
  // The floor's top face is z = 0; its margin is Bullet's default for a box, 4 cm.
  world.addStatic(world.boxShape(Eigen::Vector3d(0.3, 0.1, 0.01), 0.04),
                  Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.01)), floorInfo);
  Body* bar = world.addKinematic(world.capsuleShape(kBarRadius, 0.04),  // along y
                                 Eigen::Isometry3d::Identity(), steel);

  // Plate: ribbon frame (x across, y through, z along) to world (y, z, x); trailing row at
  // x = 0, resting on the floor.
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitY();
  R.col(1) = Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = R;
  pose.translation() = Eigen::Vector3d(0.5 * plate.length - r, 0, r);
  BondedRibbon ribbon(world, plate, bond, pose, 1);

  // The bar: centre 1 mm + R above the floor; its underside meets a resting sphere where
  // |x_bar - x_sphere| = sqrt((R + r)^2 - (R + gap - r)^2).
  const double zc = kGap + kBarRadius;
  const double reach = std::sqrt(std::pow(kBarRadius + r, 2) - std::pow(zc - r, 2));
  const double settle = 0.01;  // s, the plate settles on the floor first
  const double x0 = -reach - approach;
  auto barX = [=](double t) {
    const double s = std::max(0.0, t - settle);
    if (ramp <= 0) return x0 + kBarSpeed * s;
    if (s < ramp) return x0 + 0.5 * kBarSpeed * s * s / ramp;
    return x0 + kBarSpeed * (s - 0.5 * ramp);
  };
  auto barV = [=](double t) {
    const double s = std::max(0.0, t - settle);
    if (t < settle) return 0.0;
    return ramp > 0 && s < ramp ? kBarSpeed * s / ramp : kBarSpeed;
  };
  SoftCapsuleContacts soft(world, {bar}, Material::Steel, [&](int, double t) {
    CapsuleState c;
    c.a = Eigen::Vector3d(barX(t), -0.02, zc);
    c.b = Eigen::Vector3d(barX(t), 0.02, zc);
    c.radius = kBarRadius;
    c.velocity = Eigen::Vector3d(barV(t), 0, 0);
    return c;
  });
  for (int i = 0; i < ribbon.sphereCount(); ++i)
    soft.addSphere(ribbon.sphere(i), r, Material::Ribbon);

  const double end = settle + ramp + 0.08;
  const int steps = static_cast<int>(end / dt);
  std::vector<double> force;
  double speedSum = 0;
  int speedN = 0;
  Sweep out;
  for (int k = 0; k < steps; ++k) {
    world.step();
    ribbon.bonds().checkBreakage(k * dt);
    const double t = (k + 1) * dt;
    if (t > end - 0.04) {
      force.push_back(soft.readings()[0].normal_force);
      double vx = 0;
      for (int i = 0; i < ribbon.sphereCount(); ++i) vx += bodyState(ribbon.sphere(i)).velocity.x();
      speedSum += vx / ribbon.sphereCount();
      ++speedN;
    }
  }
  double sum = 0, lo = 1e300, hi = 0;
  for (double f : force) {
    sum += f;
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  out.steady_force = sum / force.size();
  out.force_spread = out.steady_force > 0 ? (hi - lo) / out.steady_force : 0;
  out.plate_speed = speedSum / speedN;
  out.mass = ribbon.sphereCount() * plate.sphereMass();
  out.weight = out.mass * 9.81;
  out.contacts = soft.readings()[0].contacts;
  out.bonds_broken = static_cast<int>(ribbon.bonds().broken().size());
  std::printf(
      "sweep ramp %.3f s approach %+.1f um, floor %s backed by %.3g N/m, yield %.3g Pa: steady "
      "force %.4g N (spread %.2f), plate speed %.3f m/s, weight %.3g N, %d contacts, %d bonds "
      "broken\n",
      ramp, 1e6 * approach, model == ContactModel::Hertz ? "hertz" : "rigid", floorBacking,
      yieldPressure, out.steady_force, out.force_spread, out.plate_speed, out.weight, out.contacts,
      out.bonds_broken);
  return out;
}

// E* of a ribbon sphere on steel (Pa).
double ribbonSteelModulus() {
  const MaterialSpec& a = materialProperties(Material::Ribbon);
  const MaterialSpec& b = materialProperties(Material::Steel);
  return 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngsModulus() +
                (1 - b.poisson_ratio * b.poisson_ratio) / b.youngsModulus());
}

// Hertz's normal force on one sphere at overlap d against the bar (soft_contacts.hpp).
double hertzForce(double d) {
  const double r = formulaBondedRibbon(Formula::A).sphere_radius;
  const double rs = 1.0 / (1.0 / r + 1.0 / kBarRadius);
  return 4.0 / 3.0 * ribbonSteelModulus() * std::sqrt(rs) * std::pow(d, 1.5);
}

constexpr double kRamp = 0.02;      // s, the gentle capture's speed-up
constexpr double kNormalX = 0.375;  // the contact normal's x component at the 1 mm gap

// Caught gently (the bar touches the resting plate, then speeds up over 20 ms), the plate is
// swept along at the bar's speed, as the statics above say, and the force that stays is of
// the order of what the capture needed: the push m a + mu W of the speed-up, delivered with
// at least the normal's x share, 0.375 (the bar's friction adds to it).
TEST(BarSweep, APlateCaughtGentlyIsSweptAtTheBarSpeedWithALightForce) {
  const Sweep s = sweep(kRamp, 0.0);
  EXPECT_NEAR(s.plate_speed, kBarSpeed, 0.02 * kBarSpeed);
  EXPECT_EQ(s.contacts, 5) << "the trailing row, one sphere per column";
  EXPECT_EQ(s.bonds_broken, 0);
  const double push = s.mass * kBarSpeed / kRamp + 0.5 * s.weight;
  EXPECT_LT(s.steady_force, push / kNormalX);
  EXPECT_GT(s.steady_force, 0.0);
}

// The same plate, the same bar and speed, but caught with the bar already pressed 10 or 20 um
// (along x) into its trailing row: the normal overlap 0.375 x that is kept for the whole sweep
// (neutral equilibrium: nothing in the balance restores it), so the force is Hertz's for it
// on the 5 spheres of the row, steady, and 10-40 times the gently caught plate's. Tolerance:
// 25 % for the floor's own contact compliance, which shares the squeeze.
TEST(BarSweep, TheSweepForceIsTheSqueezeLeftByTheCapture) {
  const Sweep gentle = sweep(kRamp, 0.0);
  for (double squeeze : {10e-6, 20e-6}) {
    const Sweep s = sweep(kRamp, -squeeze);
    const double hertz = 5 * hertzForce(kNormalX * squeeze);
    EXPECT_NEAR(s.steady_force, hertz, 0.25 * hertz) << "squeeze " << squeeze;
    EXPECT_LT(s.force_spread, 0.05) << "squeeze " << squeeze << ": the force did not hold";
    EXPECT_NEAR(s.plate_speed, kBarSpeed, 0.02 * kBarSpeed);
    EXPECT_GT(s.steady_force, 10 * gentle.steady_force) << "squeeze " << squeeze;
  }
}

// The floor on Hertz contacts (the bonded mill's trough), caught at capture depths 0 (gentle),
// 5, 10 and 20 um, with the floor rigidly backed, backed at the woven mesh's local stiffness
// (1.2e7 N/m, notes/bar-sweeps.md "A compliant trough") and at 2e5 N/m (the soft end of what
// the whole screen gives under a point load there).
//
// What the physics says, before running: the held squeeze is shared, in series, by the bar's
// contact, the floor's and the backing's give F_f / k_b, F_f ~ 0.93 of a trailing sphere's bar
// force. At 20 um that force is ~0.2 N: the floor's Hertz overlap is ~7 um, the bar's ~7.5 um,
// and the mesh's give 17 nm, a change of 0.3 % in the path's compliance. So at the mesh's
// stiffness the sweep force is the unbacked one: to 1 % when pressed; to 5 % when gentle,
// whose force is the 40 ms mean of a push 10 times smaller, whose fluctuations a 1e-3 change
// of the floor's compliance can shift. At 2e5 N/m the give is ~1 um, comparable with the
// overlaps: the force is lower at every pressed depth and, since the series stiffness is
// below Hertz's and the backing's share grows with the force, it grows less from 5 to 20 um.
TEST(BarSweep, TheSweepForceAgainstCaptureDepthOnABackedFloor) {
  constexpr double kMesh = 1.2e7, kSoft = 2e5;  // N/m
  const double depths[] = {0.0, 5e-6, 10e-6, 20e-6};
  double unbacked[4], mesh[4], soft[4];
  for (int i = 0; i < 4; ++i) {
    unbacked[i] = sweep(kRamp, -depths[i], ContactModel::Hertz, 0.0).steady_force;
    mesh[i] = sweep(kRamp, -depths[i], ContactModel::Hertz, kMesh).steady_force;
    soft[i] = sweep(kRamp, -depths[i], ContactModel::Hertz, kSoft).steady_force;
    std::printf(
        "capture %4.1f um: sweep force %.4g N unbacked, %.4g N at %.2g N/m, %.4g N at %.2g "
        "N/m\n",
        1e6 * depths[i], unbacked[i], mesh[i], kMesh, soft[i], kSoft);
    const double tolerance = depths[i] > 0 ? 0.01 : 0.05;
    EXPECT_NEAR(mesh[i], unbacked[i], tolerance * unbacked[i]) << "capture " << depths[i];
    if (depths[i] > 0) {
      EXPECT_LT(soft[i], unbacked[i]) << "capture " << depths[i];
    }
  }
  EXPECT_LT(soft[3] - soft[1], unbacked[3] - unbacked[1]);
  EXPECT_GT(unbacked[3], 10 * unbacked[0]) << "the capture still sets the sweep force";
}

// Both ribbon-steel contacts plastic (contact.ribbon_steel.yield_pressure 2.9 MPa, formula
// A's bond strength: the lowest pressure the compact is known to carry), caught at the same
// depths on the Hertz floor.
//
// The first prediction, written before the first run, was wrong and is kept here with why. It
// held the squeeze as the elastic test does, shared in series by two yielded, linear contacts
// (k = pi p_y R*: the bar's, R* 0.83 mm, 7.5e3 N/m; the floor's, R* = r, 8.2e3 N/m; the floor's
// force ~0.90 F and its overlap 0.927 of itself along the bar's normal): 0.157 N for the row
// at 20 um, 0.076 N at 10 um. Measured: 0.022-0.023 N at every depth, the gently caught
// plate's force. What the series missed is the path. The bar's contact is loaded first, to the
// whole 7.5 um (0.28 N for the row in the first step, Thornton's curve); the floor's then takes
// its share, and the bar's contact gives it back along its unloading curve, whose stiffness is
// the elastic one of the flattened contact, many times pi p_y R*: 0.7 um of the plate's motion
// drops the row's force to 0.047 N. During the sweep, each small relative motion of the
// neutral equilibrium unloads steeply and reloads only at the plastic stiffness, so the held
// squeeze decays to what the motion itself needs. The capture's excess becomes permanent
// indentation instead of a stored spring: the sweep force no longer remembers the capture.
// Tolerance: 5 %, the gentle force's own, as in the test above (a 40 ms mean of a small push).
TEST(BarSweep, PlasticContactsForgetTheCaptureDepth) {
  constexpr double kYield = 2.9e6;  // Pa
  const double depths[] = {0.0, 5e-6, 10e-6, 20e-6};
  double plastic[4], elastic[4];
  for (int i = 0; i < 4; ++i) {
    plastic[i] = sweep(kRamp, -depths[i], ContactModel::Hertz, 0.0, kYield).steady_force;
    elastic[i] = sweep(kRamp, -depths[i], ContactModel::Hertz, 0.0).steady_force;
    std::printf("capture %4.1f um: sweep force %.4g N plastic, %.4g N elastic\n", 1e6 * depths[i],
                plastic[i], elastic[i]);
    EXPECT_NEAR(plastic[i], plastic[0], 0.05 * plastic[0]) << "capture " << depths[i];
  }
  EXPECT_GT(elastic[3], 10 * elastic[0]) << "the elastic law still remembers the capture";
}

}  // namespace
}  // namespace rm

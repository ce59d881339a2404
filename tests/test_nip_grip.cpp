// A loose sphere in the nip between a bar and the floor under it (and the spring mount that
// lets the floor give, engine/spring_mount.hpp, or a backing behind the floor's contacts,
// engine/contact_law.hpp): is it drawn in and pressed
// through the gap, or pushed ahead? The mill's 1 mm bar-trough gap meets single spheres chipped
// off the ribbons; which of the two happens sets the force such a sphere puts on a bar.
//
// Set-up: one formula A sphere (r = 0.9 mm) resting on a flat steel floor; a 20 mm bar (a
// capsule along y) whose underside passes 1 mm above the floor comes along x at the bar speed of
// 50 rpm (0.916 m/s). The bar meets the sphere where the bar's contact normal is at the nip angle
// alpha from the floor's: cos(alpha) = (R + g - r) / (R + r), alpha = 22.1 deg.
//
// Closed form (the gripping condition of roll crushers; e.g. Gupta & Yan, Mineral Processing
// Design and Operations, ch. 7): a sphere free to rotate carries equal tangential forces at its
// two contacts (moment balance), and the force balance then gives equal normal forces N and a
// tangential force N tan(alpha / 2) at each. It is gripped, i.e. held at the floor and drawn
// under the bar, when tan(alpha / 2) < mu (0.195 < 0.5 with Table 3's ribbon-steel friction),
// and pushed ahead when tan(alpha / 2) > mu. A gripped 1.8 mm sphere cannot pass a 1 mm gap
// unless the contacts give: at the narrowest point its two Hertz contacts share the 0.8 mm of
// interference, each carrying the same normal force N*, 4/3 E* sqrt(R_i*) d_i^1.5 with
// d_bar + d_floor = 2 r - g.
//
// Tolerances, fixed from the physics before running: the squeeze is quasi-static (it lasts
// ~10 ms, the contacts' period is ~50 us), the damping adds < 1 N (beta sqrt(S_n m*) v_n with
// v_n < 0.5 m/s) and the rolling friction (mu_r = 0.01) shifts the tangential forces by 1 % of
// N; the peak normal force on the bar is held to 10 % of N*. "Drawn in" is the sphere behind
// the bar's axis once it has passed it; "pushed ahead" is the sphere still ahead of it after
// 40 mm of bar travel (over four contact chords) and never loaded by more than a tenth of N*.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "engine/body_state.hpp"
#include "engine/contact_law.hpp"
#include "engine/materials.hpp"
#include "engine/physics_world.hpp"
#include "engine/soft_contacts.hpp"
#include "engine/spring_mount.hpp"

namespace rm {
namespace {

using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kBarRadius = 0.01;  // m
constexpr double kGap = 1e-3;        // m, bar underside above the floor
constexpr double kBarSpeed = 0.916;  // m/s, 50 rpm at the bar-centre radius 0.175 m
constexpr double kR = 0.9e-3;        // m, formula A sphere
constexpr double kRho = 4000.0;      // kg/m^3, formula A (Table 2)

Eigen::Isometry3d placed(const Vector3d& at) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = at;
  return pose;
}

double nipAngle() {
  return std::acos((kBarRadius + kGap - kR) / (kBarRadius + kR));
}

// N, the normal force at the narrowest point: the bar's and the floor's Hertz contacts in
// series, with the floor on a spring of stiffness k (N/m; infinite: a rigid floor). The two
// overlaps and the floor's give share the interference, d_bar(N) + d_floor(N) + N / k =
// 2 r - g; solved by bisection between 0 and the force of the bar's contact taking it all.
double squeezeForce(double eStar, double k = std::numeric_limits<double>::infinity()) {
  const double rBar = 1.0 / (1.0 / kR + 1.0 / kBarRadius), rFloor = kR;
  const double kBar = 4.0 / 3.0 * eStar * std::sqrt(rBar);
  const double kFloor = 4.0 / 3.0 * eStar * std::sqrt(rFloor);
  const double interference = 2 * kR - kGap;
  auto taken = [&](double n) {
    return std::pow(n / kBar, 2.0 / 3.0) + std::pow(n / kFloor, 2.0 / 3.0) + n / k;
  };
  double lo = 0, hi = kBar * std::pow(interference, 1.5);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (taken(mid) < interference ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// N, the same squeeze on two plastic contacts (Thornton, contact_law.hpp) of limiting
// pressure p_y: each overlap is Hertz's up to its yield point (d_y, F_y) and d_y + (N - F_y) /
// (pi p_y R*) beyond, and the two share 2 r - g. Bisection as above.
double plasticSqueezeForce(double eStar, double yieldPressure) {
  const double interference = 2 * kR - kGap;
  auto overlap = [&](double n, double rStar) {
    const YieldPoint y = yieldPoint(eStar, rStar, yieldPressure);
    if (n <= y.force) return std::pow(n / (4.0 / 3.0 * eStar * std::sqrt(rStar)), 2.0 / 3.0);
    return y.overlap + (n - y.force) / (kPi * yieldPressure * rStar);
  };
  const double rBar = 1.0 / (1.0 / kR + 1.0 / kBarRadius), rFloor = kR;
  double lo = 0, hi = squeezeForce(eStar);  // the elastic squeeze is the stiffer
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (overlap(mid, rBar) + overlap(mid, rFloor) < interference ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Nip {
  double peak_force = 0;  // N, largest normal force of the bar on the sphere
  double end_x = 0;       // m, the sphere's x minus the bar axis's x at the end
  double floor_give = 0;  // m, the spring-mounted floor's largest displacement (down)
  bool finite = true;
};

// The bar passes the sphere; `friction` is the ribbon-steel sliding friction (floor and bar).
// contact.model hertz: the floor is the Hertz world's, the bar the mill's soft capsule law (as
// in the bonded mill); rigid: both are Bullet's rigid contacts (the bar a kinematic capsule).
// floorStiffness > 0: the floor is a 2 g body on a spring of that stiffness (N/m), critically
// damped, along z (engine/spring_mount.hpp): a surface that gives, as the mill's mesh does.
// floorBacking > 0: the floor stays put, but its contacts have a massless backing of that
// stiffness (N/m, BodyInfo::backing_stiffness, contact_law.hpp), as the mill's trough under
// mill.trough_stiffness.
// yieldPressure > 0: both contacts are Thornton's plastic ones (contact_law.hpp) at that p_y
// (Pa), and `restitution` is the ribbon-steel pair's (Table 3: 0.4).
Nip pass(ContactModel model, double friction, double dt = 3.46e-6, double floorStiffness = 0,
         double floorBacking = 0, double yieldPressure = 0, double restitution = 0.4) {
  InteractionSpec table;  // Table 3, with the friction under test
  table.pair(Material::Ribbon, Material::Steel).sliding_friction = friction;
  table.pair(Material::Ribbon, Material::Steel).yield_pressure = yieldPressure;
  table.pair(Material::Ribbon, Material::Steel).restitution = restitution;
  SolverSpec solver;
  solver.contact_model = model;
  // By default the bonded mill's step for A (its pinch limit, 3.46 us), well under the contacts'
  // Rayleigh step (19.5 us) and resolving the squeeze's ~50 us contact period by ~15 steps.
  solver.time_step = dt;
  solver.threads = 1;
  solver.broadphase_half_extent = 0.1;
  PhysicsWorld world(table, solver, Eigen::Vector3d(0, 0, -9.81));

  BodyInfo steel;
  steel.material = Material::Steel;
  steel.interactions = &table;
  BodyInfo floorInfo = steel;
  floorInfo.backing_stiffness = floorBacking;
  std::unique_ptr<SpringMount> mount;
  if (floorStiffness > 0) {
    // 2 g: light enough that its period on the spring (2 pi sqrt(m / k), 2 ms at 2e4 N/m) is a
    // fifth of the squeeze's ~10 ms, so the squeeze stays quasi-static.
    const double floorMass = 2e-3;
    Body* floor = world.addDynamic(world.boxShape(Vector3d(0.08, 0.03, 0.005), 1e-4), floorMass,
                                   Vector3d::Constant(1e-6), placed(Vector3d(0, 0, -0.005)), steel);
    mount = std::make_unique<SpringMount>(world, floor, SpringMountSpec{2, floorStiffness, 1.0});
  } else {
    world.addStatic(world.boxShape(Vector3d(0.08, 0.03, 0.005), 1e-4),
                    placed(Vector3d(0, 0, -0.005)), floorInfo);
  }
  const double m = kRho * 4.0 / 3.0 * kPi * kR * kR * kR;
  Body* sphere =
      world.addDynamic(world.sphereShape(kR), m, Vector3d::Constant(0.4 * m * kR * kR),
                       placed(Vector3d(0, 0, kR)), BodyInfo{&table, Material::Ribbon, 1, 0, kR});

  // The bar: its axis 1 mm + R above the floor, starting 2 mm short of touching the sphere.
  const double zc = kGap + kBarRadius;
  const double reach = std::sqrt(std::pow(kBarRadius + kR, 2) - std::pow(zc - kR, 2));
  const double x0 = -reach - 2e-3;
  const double settle = 2e-3;  // s, the sphere settles on the floor first
  auto barX = [=](double t) { return x0 + kBarSpeed * std::max(0.0, t - settle); };
  auto barV = [=](double t) { return t < settle ? 0.0 : kBarSpeed; };
  Eigen::Isometry3d barPose = Eigen::Isometry3d::Identity();
  // capsuleShape's axis is the body's y: the bar lies across x, as in the mill.
  barPose.translation() = Vector3d(barX(0), 0, zc);
  Body* bar = world.addKinematic(world.capsuleShape(kBarRadius, 0.04), barPose, steel);

  std::unique_ptr<SoftCapsuleContacts> soft;
  if (model == ContactModel::Hertz) {
    soft = std::make_unique<SoftCapsuleContacts>(world, std::vector<Body*>{bar}, Material::Steel,
                                                 [&](int, double t) {
                                                   CapsuleState c;
                                                   c.a = Vector3d(barX(t), -0.02, zc);
                                                   c.b = Vector3d(barX(t), 0.02, zc);
                                                   c.radius = kBarRadius;
                                                   c.velocity = Vector3d(barV(t), 0, 0);
                                                   return c;
                                                 });
    soft->addSphere(sphere, kR, Material::Ribbon);
  }

  // Until the sphere is out behind the bar (its centre a reach behind the axis) or the bar has
  // travelled 40 mm. A gripped sphere rolls through the gap at about half the bar's speed
  // (rolling on the still floor under the moving bar), so it needs about twice the bar travel
  // of the contact's chord (2 reach, 9 mm) to come out.
  const double end = settle + 0.04 / kBarSpeed;
  Nip nip;
  while (world.time() < end &&
         bodyState(sphere).pose.translation().x() - barX(world.time()) > -reach - kR) {
    const double t = world.time() + world.timeStep();
    barPose.translation() = Vector3d(barX(t), 0, zc);
    PhysicsWorld::setKinematicPose(bar, barPose);
    world.step();
    const BodyState s = bodyState(sphere);
    if (!s.pose.translation().allFinite()) {
      nip.finite = false;
      break;
    }
    // The bar's normal force on the sphere, as the soft capsule law reports it.
    if (soft) nip.peak_force = std::max(nip.peak_force, soft->readings()[0].normal_force);
    if (mount) nip.floor_give = std::max(nip.floor_give, -mount->displacement());
  }
  nip.end_x = bodyState(sphere).pose.translation().x() - barX(world.time());
  return nip;
}

HertzMindlinLaw ribbonSteel() {
  return HertzMindlinLaw::between(Material::Ribbon, Material::Steel, InteractionSpec{});
}

TEST(NipGrip, TheGeometryIsTheMills) {
  EXPECT_NEAR(nipAngle() * 180 / kPi, 22.1, 0.05);
  EXPECT_NEAR(std::tan(0.5 * nipAngle()), 0.195, 0.001);
  EXPECT_LT(std::tan(0.5 * nipAngle()), InteractionSpec{}
                                            .pair(Material::Ribbon, Material::Steel)
                                            .sliding_friction);  // Table 3: gripped
}

// Table 3's friction (0.5 > 0.195): the sphere is gripped, drawn under the bar and pressed
// through the gap at the two contacts' series squeeze force.
TEST(NipGrip, HertzGripsAtTableThreeFrictionAndPressesThroughTheGap) {
  const double expected = squeezeForce(ribbonSteel().e_star);
  for (const double dt : {3.46e-6, 1.73e-6}) {  // the mill's step and half of it
    const Nip nip = pass(ContactModel::Hertz, 0.5, dt);
    std::printf(
        "Hertz, mu 0.5, dt %.3g s: peak bar force %.1f N (closed-form squeeze %.1f N), "
        "sphere ends %.2f mm from the bar axis\n",
        dt, nip.peak_force, expected, 1e3 * nip.end_x);
    ASSERT_TRUE(nip.finite);
    EXPECT_LT(nip.end_x, 0.0) << "the sphere was pushed ahead, not drawn in (dt " << dt << ")";
    EXPECT_NEAR(nip.peak_force, expected, 0.10 * expected) << "dt " << dt;
  }
}

// Below the gripping friction (0.1 < 0.195) the same sphere is pushed ahead of the bar.
TEST(NipGrip, HertzPushesAheadBelowTheGrippingFriction) {
  const double squeeze = squeezeForce(ribbonSteel().e_star);
  const Nip nip = pass(ContactModel::Hertz, 0.1);
  std::printf("Hertz, mu 0.1: peak bar force %.2f N, sphere ends %.2f mm from the bar axis\n",
              nip.peak_force, 1e3 * nip.end_x);
  ASSERT_TRUE(nip.finite);
  EXPECT_GT(nip.end_x, 0.0) << "the sphere was drawn in below the gripping friction";
  EXPECT_LT(nip.peak_force, 0.1 * squeeze);
}

// A floor that gives (on a spring, as the mill's mesh is pushed away by its load): the gripped
// sphere is still drawn through, but the force is now shared with the spring's give, and for a
// soft mount it is about k (2 r - g). The closed form is quasi-static: at the narrowest point
// the floor is at its lowest (the damper's force is zero there) and the 2 g floor's inertia is
// 1e-4 of the spring's force at the squeeze's pace, so 10 % again.
TEST(NipGrip, AFloorThatGivesSetsTheSqueezeForce) {
  const double eStar = ribbonSteel().e_star;
  for (const double k : {2e4, 2e5}) {  // N/m
    const double expected = squeezeForce(eStar, k);
    const Nip nip = pass(ContactModel::Hertz, 0.5, 3.46e-6, k);
    std::printf(
        "Hertz, mu 0.5, floor on %.0e N/m: peak bar force %.1f N (closed form %.1f N; "
        "rigid floor %.1f N), floor gave %.3f mm, sphere ends %.2f mm from the bar\n",
        k, nip.peak_force, expected, squeezeForce(eStar), 1e3 * nip.floor_give, 1e3 * nip.end_x);
    ASSERT_TRUE(nip.finite);
    EXPECT_LT(nip.end_x, 0.0) << "k " << k << ": the sphere was pushed ahead, not drawn in";
    EXPECT_NEAR(nip.peak_force, expected, 0.10 * expected) << "k " << k;
  }
}

// A floor on a backing (the compliant trough's law, a massless Winkler foundation per contact):
// the closed form is the spring floor's, d_bar + d_floor + N / k_b = 2 r - g, now without a
// floor mass at all. At the peak both overlaps stop growing, so the damping is zero there; the
// peak is sampled every 3.2 um of bar travel, which misses the narrowest point's interference
// by ~1e-10 m; the rolling friction (mu_r = 0.01) shifts the tangential forces by 1 % of N and
// so the normal balance by about sin(alpha / 2) of that, 0.2 %. So 1 % of the closed form. At
// the woven mesh's local stiffness (1.2e7 N/m, notes/bar-sweeps.md) the backing lowers the
// squeeze by only 1.3 %, within reach of that tolerance; so the drop from the rigid floor's
// simulated peak, where those errors largely cancel, is held to 25 % of the closed form's drop.
TEST(NipGrip, ABackedFloorSetsTheSqueezeForce) {
  const double eStar = ribbonSteel().e_star;
  const Nip rigid = pass(ContactModel::Hertz, 0.5);
  for (const double k : {2e5, 1.2e7}) {  // N/m
    const double expected = squeezeForce(eStar, k);
    const Nip nip = pass(ContactModel::Hertz, 0.5, 3.46e-6, 0, k);
    std::printf(
        "Hertz, mu 0.5, floor backed by %.2g N/m: peak bar force %.2f N (closed form %.2f N; "
        "rigid floor %.2f N, simulated %.2f N), sphere ends %.2f mm from the bar\n",
        k, nip.peak_force, expected, squeezeForce(eStar), rigid.peak_force, 1e3 * nip.end_x);
    ASSERT_TRUE(nip.finite);
    EXPECT_LT(nip.end_x, 0.0) << "k_b " << k << ": the sphere was pushed ahead, not drawn in";
    EXPECT_NEAR(nip.peak_force, expected, 0.01 * expected) << "k_b " << k;
    const double drop = squeezeForce(eStar) - expected;
    EXPECT_NEAR(rigid.peak_force - nip.peak_force, drop, 0.25 * drop) << "k_b " << k;
  }
}

// Plastic contacts (contact.ribbon_steel.yield_pressure): the gripping condition is the same
// statics, so the sphere is still drawn in, but the squeeze is capped where the contact
// pressure reaches p_y, at the two plastic contacts' series force. At 2.9 MPa (the A bonds'
// strength) that is ~3 N, not the elastic 83 N. Without damping (restitution 1: the squeeze is
// quasi-static and the closed form has none) the errors left are the rolling friction's 0.2 %
// (above) and the peak's sampling (~1e-10 m of interference): held to 2 %.
TEST(NipGrip, PlasticContactsCapTheSqueeze) {
  const double eStar = ribbonSteel().e_star;
  for (const double py : {2.9e6, 29e6}) {  // Pa
    const double expected = plasticSqueezeForce(eStar, py);
    const Nip nip = pass(ContactModel::Hertz, 0.5, 3.46e-6, 0, 0, py, 1.0);
    std::printf(
        "Hertz, mu 0.5, p_y %.1f MPa: peak bar force %.2f N (closed form %.2f N; elastic %.1f N), "
        "sphere ends %.2f mm from the bar\n",
        py * 1e-6, nip.peak_force, expected, squeezeForce(eStar), 1e3 * nip.end_x);
    ASSERT_TRUE(nip.finite);
    EXPECT_LT(nip.end_x, 0.0) << "p_y " << py << ": the sphere was pushed ahead, not drawn in";
    EXPECT_NEAR(nip.peak_force, expected, 0.02 * expected) << "p_y " << py;
  }
}

// Rigid contacts (Bullet's solver, the bar a kinematic capsule): the gripping condition is the
// same statics, so at Table 3's friction the sphere should be drawn in too. Bullet's solver
// instead pushes it ahead of the bar (measured: 4.1 mm ahead after 40 mm of travel): the
// reference law misses the nip, which is one reason the rigid and Hertz mills differ. Asserted
// as the deviation it is.
TEST(NipGrip, RigidPushesAheadWhatTheStaticsGrip) {
  const Nip nip = pass(ContactModel::Rigid, 0.5);
  std::printf("rigid, mu 0.5: sphere ends %.2f mm from the bar axis\n", 1e3 * nip.end_x);
  ASSERT_TRUE(nip.finite);
  EXPECT_GT(nip.end_x, 0.0) << "Bullet's rigid contacts now grip the sphere: update the comment, "
                               "notes/bar-sweeps.md and this test";
}

// The mount itself: a free 2 g body on 2e4 N/m, undamped, released 0.1 mm from rest, is back
// after one period 2 pi sqrt(m / k) to symplectic Euler's phase error, (w dt)^2 / 24 of a cycle
// (4e-7 at 1,000 steps per period), and its spring energy is the release's; bad mounts are
// refused.
TEST(SpringMount, OscillatesAtItsPeriodAndRefusesBadInput) {
  const double m = 2e-3, k = 2e4, u0 = 1e-4;
  const double period = 2 * kPi * std::sqrt(m / k);
  SolverSpec solver;
  solver.contact_model = ContactModel::Hertz;
  solver.time_step = period / 1000;
  solver.threads = 1;
  InteractionSpec table;
  PhysicsWorld world(table, solver, Eigen::Vector3d(0, 0, -9.81));
  BodyInfo steel;
  steel.material = Material::Steel;
  Body* body = world.addDynamic(world.sphereShape(1e-3), m, Vector3d::Constant(1e-9),
                                placed(Vector3d(0, 0, 0)), steel);
  SpringMount mount(world, body, SpringMountSpec{2, k, 0.0});
  EXPECT_NEAR(mount.period(), period, 1e-12);
  // Displaced by u0 in one step (the spring is relaxed during it), then released at rest.
  setBodyVelocity(body, Vector3d(0, 0, u0 / solver.time_step));
  world.step();
  setBodyVelocity(body, Vector3d::Zero());
  const double start = mount.displacement();
  const double energy = mount.storedEnergy();
  ASSERT_GT(start, 0.9 * u0);
  for (int i = 0; i < 1000; ++i) world.step();
  EXPECT_NEAR(mount.displacement(), start, 1e-3 * start);
  EXPECT_NEAR(mount.storedEnergy(), energy, 1e-2 * energy);  // at the same phase: the same

  Body* fixed = world.addStatic(world.sphereShape(1e-3), placed(Vector3d(1, 0, 0)), steel);
  EXPECT_THROW(SpringMount(world, fixed, SpringMountSpec{2, k, 0}), std::invalid_argument);
  EXPECT_THROW(SpringMount(world, body, SpringMountSpec{3, k, 0}), std::invalid_argument);
  EXPECT_THROW(SpringMount(world, body, SpringMountSpec{2, 0, 0}), std::invalid_argument);
  EXPECT_THROW(SpringMount(world, body, SpringMountSpec{2, k, 2.5}), std::invalid_argument);
}

}  // namespace
}  // namespace rm

// The kernel bonds (bond_kernel.hpp) on one and on two threads give the same bits: a bonded
// ribbon pulled apart at its ends and struck across its middle, so that its bonds vibrate and
// some break, is run with SolverSpec::threads = 1 and = 2, and every sphere's pose and
// velocities, the broken bonds and the bond energies are compared byte for byte (memcmp, not
// a tolerance), at one and at several bond sub-steps per world step.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "engine/body_state.hpp"
#include "engine/bond.hpp"
#include "engine/bonded_ribbon.hpp"
#include "engine/physics_world.hpp"

namespace rm {
namespace {

// Everything compared, as raw doubles: sampled every `every` steps, then the broken bonds.
struct Trace {
  std::vector<double> state;   // per sample: each sphere's x, q, v, w; stored and broken energy
  std::vector<double> broken;  // per broken bond: time, index, spheres, mode, position, load
  int brokenCount = 0;
  int bonds = 0;
};

void push(std::vector<double>* out, const Eigen::Vector3d& v) {
  out->insert(out->end(), {v.x(), v.y(), v.z()});
}

// A formula-A ribbon of `along` x `across` spheres with bond strengths spread 25 % about
// 2.9 MPa. Its two end rows are pulled apart with a force ramped to 12 N a sphere over the
// first 200 steps (a bond holds 7.4 N in tension), and its two middle rows start at 1 m/s out
// of its plane and 0.5 m/s along it, so bonds stretch, bend and ring and some break.
Trace run(int threads, int substeps, int steps, int every, int along, int across) {
  InteractionSpec contact;
  SolverSpec solver;
  solver.threads = threads;
  solver.time_step = 2e-6 * substeps;  // s: bond step 2 us, under the pair limit (test_bond)
  // Past a few hundred spheres, sweep-and-prune: Bullet's default broadphase would pair every
  // two spheres of the ribbon (physics_world.hpp).
  if (along * across > 500) solver.broadphase_half_extent = 0.1;
  PhysicsWorld world(contact, solver, Eigen::Vector3d(0, 0, -9.81));
  RibbonSpec spec;
  spec.length = along * spec.sphereDiameter();
  spec.width = across * spec.sphereDiameter();
  BondSpec bond;
  bond.strength_cov = 0.25;
  bond.substeps = substeps;
  BondedRibbon ribbon(world, spec, bond, Eigen::Isometry3d::Identity(), 3);
  const int nl = spec.spheresLong(), nw = spec.spheresWide();
  EXPECT_EQ(nl * nw, along * across);
  for (int i = nl / 2 - 1; i <= nl / 2; ++i) {
    for (int j = 0; j < nw; ++j) {
      Body* s = ribbon.sphere(ribbon.id(i, j));
      setBodyVelocity(s, Eigen::Vector3d(0, 1.0, 0.5), bodyState(s).angular_velocity);
    }
  }
  Trace t;
  t.bonds = ribbon.bonds().size();
  for (int k = 0; k < steps; ++k) {
    const double f = 12.0 * std::min(1.0, k / 200.0);  // N
    for (int j = 0; j < nw; ++j) {
      applyBodyForce(ribbon.sphere(ribbon.id(0, j)), Eigen::Vector3d(0, 0, -f));
      applyBodyForce(ribbon.sphere(ribbon.id(nl - 1, j)), Eigen::Vector3d(0, 0, f));
    }
    world.step();
    ribbon.bonds().checkBreakage(world.time());
    if ((k + 1) % every != 0) continue;
    for (int i = 0; i < ribbon.sphereCount(); ++i) {
      const BodyState s = bodyState(ribbon.sphere(i));
      push(&t.state, s.pose.translation());
      const Eigen::Quaterniond q(s.pose.linear());
      t.state.insert(t.state.end(), {q.x(), q.y(), q.z(), q.w()});
      push(&t.state, s.velocity);
      push(&t.state, s.angular_velocity);
    }
    t.state.push_back(ribbon.bonds().storedEnergy());
    t.state.push_back(ribbon.bonds().brokenEnergy());
  }
  for (const BrokenBond& b : ribbon.bonds().broken()) {
    t.broken.insert(t.broken.end(),
                    {b.time, double(b.bond), double(b.a), double(b.b), double(int(b.mode)),
                     b.position.x(), b.position.y(), b.position.z(), b.load.normal, b.load.shear,
                     b.load.bending, b.load.torsion});
  }
  t.brokenCount = static_cast<int>(ribbon.bonds().broken().size());
  return t;
}

// Index of the first double whose bytes differ, or -1.
long long firstDifference(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return static_cast<long long>(i);
  }
  return a.size() == b.size() ? -1 : static_cast<long long>(std::min(a.size(), b.size()));
}

// Returns the number of bonds broken (on one thread).
int expectSameBits(int substeps, int steps, int along, int across) {
  const int every = 10;
  const Trace one = run(1, substeps, steps, every, along, across);
  const Trace two = run(2, substeps, steps, every, along, across);
  EXPECT_LT(one.brokenCount, one.bonds / 2);  // the ribbon still rings
  EXPECT_EQ(one.state.size(), two.state.size());
  EXPECT_EQ(firstDifference(one.state, two.state), -1)
      << "per sample: 13 doubles a sphere, then stored and broken energy";
  EXPECT_EQ(one.brokenCount, two.brokenCount);
  EXPECT_EQ(firstDifference(one.broken, two.broken), -1) << "12 doubles a broken bond";
  return one.brokenCount;
}

// 30 x 8 spheres, 442 bonds: the pass over the bonds runs on two threads (past the kernel's
// kBondThreshold), the loops over bodies on one. About a quarter of the bonds break (105 at
// one sub-step, 90 at two), so breakage is part of what is compared.
TEST(BondThreads, OneAndTwoThreadsGiveTheSameBits) {
  EXPECT_GT(expectSameBits(1, 400, 30, 8), 50);
}

TEST(BondThreads, SubCycledOneAndTwoThreadsGiveTheSameBits) {
  EXPECT_GT(expectSameBits(2, 200, 30, 8), 50);
}

// 34 x 32 spheres (1,088, past kBodyThreshold): the loops over bodies too, for a shorter run.
TEST(BondThreads, LargeRibbonBodyLoopsGiveTheSameBits) {
  expectSameBits(1, 20, 34, 32);
  expectSameBits(2, 20, 34, 32);
}

}  // namespace
}  // namespace rm

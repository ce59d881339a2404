// Explicit beam bonds, computed in one batched pass over all bonds before each world step.
//
// The law is that of BondNetwork's constraint bonds (bond.hpp), written out as forces instead
// of solver rows. Each bond has a frame fixed in each sphere, both at the bond's midpoint
// with x along the bond when it was made. In frame A (the one fixed in sphere a):
//   d     = p_b - p_a, the separation of the two frame origins (x stretch, y/z shear),
//   theta = the rotation vector of frame b relative to frame a (x twist, y/z bending),
// and the bond pulls them back with
//   F = -(k_n d_x, k_t d_y, k_t d_z) - c_lin (relative velocity of the two origins),
//   M = -(k_tw theta_x, k_b theta_y, k_b theta_z) - c_ang (relative angular velocity),
// F and M acting on sphere b at p_b, -F and -M on sphere a at p_a. Damping is a fraction of
// the critical damping of the pair on each axis, as for the constraint bonds.
//
// Time integration, one sub-step (substeps = 1): Bullet's own (symplectic Euler: v += F/m dt,
// then x += v dt). The forces computed from the start-of-step state are applied to the bodies
// and Bullet integrates them with the contacts in the same step. So the explicit limit is
// that of the constraint bonds with exact springs: dt < 2/omega_max (scenes/bend/bend.hpp).
//
// Several sub-steps (multiple time stepping, as LAMMPS's rRESPA sub-cycles stiff forces):
// the world's step Dt is the contact step, and inside it the bonded bodies are advanced
// through `substeps` steps of dt = Dt/substeps under the bond forces (and any force already
// applied to them) alone, by the same symplectic Euler, from (x0, v0) to (x_f, v_f). Bullet
// then gets the force m (v_f - v0)/Dt, so its contact solver sees the end-of-step velocity
// v_f, and returns v' = v_f + (gravity and contact impulses)/m and x' = x0 + v' Dt. After the
// step the kernel moves each body by x_f - x0 - v_f Dt (the part of the sub-cycled path that
// is not a straight line at v_f), so x = x_f + (v' - v_f) Dt; and likewise for orientations.
// Without contacts this is exactly the sub-cycled trajectory; contacts act once per Dt, seen
// through the end-of-step velocity. The bonded bodies must be spheres (isotropic inertia).
//
// The stress check runs in the same pass: a bond whose load exceeds its strength breaks
// before its force is applied, and the world starts testing its two spheres for contact.
//
// Threads (PhysicsWorld::threads(), OpenMP). The pass has two phases. Phase 1, in parallel
// over the bonds: each bond's loads, stress check, force and moments, from the gathered state
// only, into slots of its own (per-bond arrays): nothing is shared, so nothing is locked.
// Phase 2, serial, in bond order: the per-body sums (for bond i: force on b += F, on a -= F,
// torques likewise), the stored and broken energies and the broken-bond records. Floating-
// point addition is not associative, so a per-body sum in an order that followed the threads
// (atomics, per-thread partial sums) would change the last bits with the thread count, and a
// chaotic impact or breakage run would then diverge. In the fixed order the result is the
// same to the bit for any thread count, and the same as the single loop this pass replaces
// (the same operations on the same values in the same order; FMA contraction is off,
// CMakeLists.txt): test_bond_threads checks 1 against 2 threads, and its runs gave the same
// bits before and after the pass was split in two. The world is only touched (a broken pair
// made to collide) in phase 2. Phase 2 is a handful of
// additions a bond; phase 1 is the cost (two 3 x 3 rotations, the rotation vector).
// The loops over bodies (gather, apply, the sub-steps' integration and the correction after
// the step) stay on the calling thread: they touch Bullet's bodies, whose cache lines would
// otherwise move between cores every step (bond_kernel.cpp, forEachBody). Below
// kBondThreshold bonds the pass stays serial too (see there).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "engine/body.hpp"

namespace rm {

class PhysicsWorld;

struct BondLoad;
struct BondSection;
struct BondStrength;
struct BrokenBond;

class BondKernel {
 public:
  // Registers its hooks with the world; the world must outlive the kernel. `substeps` bond
  // steps per world step (>= 1).
  BondKernel(PhysicsWorld& world, int substeps);
  ~BondKernel();
  BondKernel(const BondKernel&) = delete;
  BondKernel& operator=(const BondKernel&) = delete;

  // A bond between bodies a and b at their current poses, its frame at `midpoint` with x
  // along `axis`; damping ratio zeta of each axis's critical damping. Returns its index.
  int add(Body* a, Body* b, const Eigen::Vector3d& midpoint, const Eigen::Vector3d& axis,
          const BondSection& section, const BondStrength& strength, double dampingRatio);

  int size() const { return static_cast<int>(alive_.size()); }
  bool alive(int i) const { return alive_[i] != 0; }
  // Load of the last pass (before it broke, for a broken bond), at the bond's midpoint.
  BondLoad load(int i) const;
  // Midpoint of the two frame origins now.
  Eigen::Vector3d midpoint(int i) const;

  // Bonds broken since the last call, in the order they broke (their time is the world time
  // at the start of the step in which they broke).
  std::vector<BrokenBond> takeBroken();

  int substeps() const { return substeps_; }
  // J, elastic energy in the live bonds in the state the last pass read (the first sub-step's
  // when sub-cycling: the state at the start of the world step), and the energy the broken
  // bonds held in the pass that broke them (BondNetwork::storedEnergy()).
  double storedEnergy() const { return stored_; }
  double brokenEnergy() const { return brokenEnergy_; }

 private:
  int bodyIndex(Body* body);
  void gather();
  // The pass: loads of all live bonds from the state in x_, R_, v_, w_, stress check and
  // breakage (stamped `time`), forces and torques into force_, torque_.
  void forces(double time, bool recordEnergy);
  void beforeStep(double dt);  // pre-step hook
  void afterStep(double dt);   // post-step hook (sub-cycling only)

  // The pass runs on the world's threads only past this size, because starting and joining
  // an OpenMP team is not free. Measured on one thread (formula-A bend-test ribbon: 577 bonds,
  // 308 spheres): the pass 56-66 us, ~0.1 us a bond; gather 5.5 us and apply 4.3 us, under
  // 20 ns a body (B ribbon, 1,624 spheres: gather 52 us, 32 us on two threads). A team costs
  // of the order of 1 us on idle cores (libgomp's usual figure, not measured here), and
  // 30-70 us measured when other jobs share them (a waiting thread has to be
  // scheduled again: the A ribbon's pass then took 79 us on two threads against 56 on one, and
  // milliseconds with libgomp's default spin-waiting; OMP_WAIT_POLICY=passive avoids the
  // latter). So the pass only goes parallel with at least ~20 us of serial work, 256 bonds;
  // smaller ribbons (a one-row strip: 16 spheres, 15 bonds) stay serial.
  static constexpr int kBondThreshold = 256;
  // What phase 1 found for a bond (outcome_).
  static constexpr std::uint8_t kDead = 0, kActs = 1, kBroke = 2;

  PhysicsWorld& world_;
  int substeps_ = 1;
  int preHook_ = -1, postHook_ = -1;

  // Bodies, and their state gathered at the start of each pass.
  std::vector<Body*> bodies_;
  Eigen::Matrix3Xd x_, v_, w_;            // m, m/s, rad/s
  std::vector<Eigen::Matrix3d> R_;        // body rotation
  Eigen::Matrix3Xd force_, torque_;       // N, N m accumulated in the pass
  std::vector<std::uint8_t> bodyBonded_;  // 1 if a live bond acts on it
  // Sub-cycling: inverse mass and (isotropic) inverse inertia, orientation, and what the
  // post-step correction needs: end-of-cycle position offset and orientation, angular velocity.
  Eigen::ArrayXd invMass_, invInertia_;
  std::vector<Eigen::Quaterniond> q_, qEnd_;
  Eigen::Matrix3Xd offset_, wEnd_, vStart_, wStart_, userForce_, userTorque_;

  // Bonds, structure of arrays. Frames: in body a's frame, the origin offset ra_ and the
  // bond frame's axes Qa_ (columns); in body b's frame, the origin offset rb_. dR0_ is
  // R_b0^T R_a0, the bodies' relative rotation when bonded (identity for equally oriented
  // spheres, which skips its product).
  std::vector<int> a_, b_;
  Eigen::Matrix3Xd ra_, rb_;
  std::vector<Eigen::Matrix3d> Qa_, dR0_;
  std::vector<std::uint8_t> identityStart_;
  // Stiffness (N/m, N m/rad) and damping (N s/m, N m s/rad): normal, shear, twist, bend.
  Eigen::Array4Xd k_, c_;
  // Section (radius, area, inertia, polar) and strengths (tensile, shear, compressive).
  Eigen::Array4Xd section_;
  // 1/m^2, 1/m^3, 1/m^3: what turns the loads into stresses: 1/area, radius/inertia (bending),
  // radius/polar (torsion).
  Eigen::Array3Xd stressPerLoad_;
  Eigen::Array3Xd strength_;
  std::vector<std::uint8_t> alive_;
  // Last load: normal (tension positive), |shear|, |bending|, |torsion|.
  Eigen::Array4Xd load_;
  std::vector<BrokenBond> broken_;
  // Phase 1's results per bond, summed in phase 2: force on b (world), torques on b and (to be
  // subtracted) on a about their centres, the elastic energy; for a bond that broke in the
  // pass, fb_ holds its midpoint and energy_ the energy lost with it.
  Eigen::Matrix3Xd fb_, tb_, ta_;         // N, N m
  std::vector<double> energy_;            // J
  std::vector<std::uint8_t> outcome_;     // kDead, kActs, kBroke
  double stored_ = 0, brokenEnergy_ = 0;  // J
};

}  // namespace rm

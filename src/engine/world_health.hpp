// The health checks of every scene and of the tests' fixture.
//
// 1. A run is unstable when a free body's state is not finite or its centre has left the
//    region where it can be (findUnhealthyBody).
// 2. An explicit-integration instability can stay finite and inside the region: bonds
//    overloaded by a growing oscillation break, and their spheres fly apart inside the box,
//    giving plausible-looking fragments. The energy audit (EnergyAudit) catches it from the
//    first law: contacts, friction, damping and breakage only dissipate, so the mechanical
//    energy E = kinetic (translation + rotation) + gravitational potential + elastic energy of
//    the live bonds, plus the energy the broken bonds held when they broke, can only exceed
//    what came in (E of the bodies when they entered, less E of those that left, plus the
//    work W of driven bodies) by the integrator's bounded error. An unstable step makes
//    energy, and that grows exponentially.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "engine/body.hpp"
#include "engine/body_tag.hpp"

namespace rm {

class PhysicsWorld;

struct BodyFault {
  BodyTag tag = kUntagged;
  int index = -1;      // the body's BodyInfo::index
  bool finite = true;  // false: a non-finite position or velocity; true: it left the box
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, centre of mass
};

// The first dynamic body (in the world's order) whose position, velocity or angular velocity
// is not finite, or whose centre of mass lies outside `box`; nothing if all are healthy.
std::optional<BodyFault> findUnhealthyBody(const PhysicsWorld& world,
                                           const Eigen::AlignedBox3d& box);

// J: kinetic energy (1/2 m v^2 + 1/2 w.I w) and gravitational potential (-m g.x, the body's
// own gravity) of a dynamic body, or of every dynamic body in the world. Static, kinematic
// and frozen (removed) bodies count nothing.
double mechanicalEnergy(const Body* body);
double mechanicalEnergy(const PhysicsWorld& world);

// The work Bullet's rigid contacts with kinematic bodies did on dynamic ones in the step just
// taken: per manifold point, the impulse on the dynamic body (normal and friction) . the
// kinematic body's velocity at the contact point. (Rolling-friction rows are not in the
// manifolds; their work, mu_r R F_n times the kinematic body's spin, is left out.)
struct ContactWork {
  double net = 0;    // J
  double gross = 0;  // J, sum of the points' |work|
};
ContactWork kinematicContactWork(const PhysicsWorld& world);

// What the audit found when the excess crossed its tolerance.
struct EnergyExcess {
  double excess = 0;  // J, E + broken - (entered - left + work)
  double scale = 0;   // J, the run's energy scale (see EnergyAudit)
  double fraction() const { return scale > 0 ? excess / scale : 0.0; }
};

// The energy audit. Measured around a step, as the energy symplectic Euler conserves is
// measured: positions (potential, bonds) at the start of the step and the mean of the
// velocities before and after it (for a harmonic mode the measured energy then differs from
// the conserved one by at most (omega dt / 2)^2 of that mode's energy, instead of omega dt / 2
// with the end-of-step velocity). Use: beforeStep(world) just before a world step, then
// afterStep(world, extra) just after it, with nothing added or removed in between.
//
// Tolerance (kEnergyTolerance): a fraction of the run's energy scale S, the energy that can
// flow through it: the energy of every body when it entered above the scene's reference level
// (its kinetic energy plus its potential above the lowest place it can reach, given by the
// scene) and the gross work of the driven bodies. A stable run's measured excess is at most
// the integrator's bounded error, (omega dt / 2)^2 of the energy in bond vibrations: at the
// largest allowed step (kBondStepMargin, omega dt <= 1.14 for the stiffest mode) 0.33 of the
// energy in that mode alone, far less for the rest of the spectrum and for the rigid-body
// motion that carries most of it. An unstable mode's energy grows by a constant factor a step
// and passes any fixed fraction within tens of steps, so the tolerance sets how soon it is
// caught, not whether.
inline constexpr double kEnergyTolerance = 0.25;

class EnergyAudit {
 public:
  explicit EnergyAudit(double tolerance = kEnergyTolerance) : tolerance_(tolerance) {}

  // Bodies entered with energy `energy` J (in afterStep's measure: mechanical + stored +
  // broken, at rest or moving), of which `scale` J is above the reference level.
  void enter(double energy, double scale) {
    entered_ += energy;
    scale_ += scale;
  }
  // Bodies left (sieved out, frozen) with `energy` J.
  void leave(double energy) { left_ += energy; }
  // Work done on the bodies by drives, forces or constraints outside the audited system.
  void addWork(double net, double gross) {
    work_ += net;
    scale_ += gross;
  }

  void beforeStep(const PhysicsWorld& world);
  // The measured energy of the step: kinetic (mean velocity), potential (start positions)
  // plus `extra` J (the scene's: bond energy stored and broken, any potential of an applied
  // force), and the check. Returns the excess if it is above the tolerance.
  std::optional<EnergyExcess> afterStep(const PhysicsWorld& world, double extra);

  double energy() const { return energy_; }  // J, the last measured E (afterStep)
  double excess() const { return energy_ - (entered_ - left_ + work_); }  // J
  double scale() const { return scale_; }                                 // J
  double work() const { return work_; }                                   // J, net
  double maxFraction() const { return maxFraction_; }  // largest excess / scale, or 0

 private:
  struct Before {
    const Body* body;
    Eigen::Vector3d v, w;
  };
  double tolerance_;
  double entered_ = 0, left_ = 0, work_ = 0, scale_ = 0;  // J
  double energy_ = 0;                                     // J
  double potential_ = 0;                                  // J, at beforeStep
  double maxFraction_ = 0;
  std::vector<Before> before_;
};

}  // namespace rm

#include "engine/bond_kernel.hpp"

#include <cmath>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "engine/bond.hpp"
#include "engine/bullet/convert.hpp"
#include "engine/bullet/world.hpp"
#include "engine/parallel_for.hpp"
#include "engine/physics_world.hpp"

namespace rm {
namespace {

// Rotation vector (axis * angle) of a rotation matrix. The bonds' relative rotations are
// small (a bend-test bond turns by < 0.1 rad before it breaks), so the common case uses the
// series theta/sin(theta) = 1 + s^2/6 + 3 s^4/40 (s = sin theta; next term 5 s^6/112, under
// 5e-8 for s < 0.1) instead of an atan2 per bond and step.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d vee(0.5 * (R(2, 1) - R(1, 2)), 0.5 * (R(0, 2) - R(2, 0)),
                            0.5 * (R(1, 0) - R(0, 1)));  // sin(theta) * axis
  const double c = 0.5 * (R.trace() - 1.0);              // cos(theta)
  const double s2 = vee.squaredNorm();
  if (s2 < 1e-2 && c > 0) return vee * (1.0 + s2 / 6.0 + 0.075 * s2 * s2);
  const double s = std::sqrt(s2);
  if (s < 1e-300) return Eigen::Vector3d::Zero();  // theta = pi with no axis: not a bond state
  return vee * (std::atan2(s, c) / s);
}

// The loops over the kernel's bodies run on the calling thread, whatever the world's thread
// count: they read or write the bodies' btRigidBody objects, and a body written by another
// core makes every later serial pass over it (collision detection, contact forces) fetch its
// cache lines from there, which cost more than the loops (PhysicsWorld::stepHertz, step 4).
template <class Fn>
void forEachBody(int n, const Fn& fn) {
  for (int j = 0; j < n; ++j) fn(j);
}

double reduced(double invA, double invB) {
  return 1.0 / (invA + invB);
}

}  // namespace

BondKernel::BondKernel(PhysicsWorld& world, int substeps) : world_(world), substeps_(substeps) {
  if (substeps < 1) throw std::invalid_argument("bond sub-steps must be at least 1");
  preHook_ = world_.addPreStepHook([this](double dt) { beforeStep(dt); });
  if (substeps_ > 1) postHook_ = world_.addPostStepHook([this](double dt) { afterStep(dt); });
}

BondKernel::~BondKernel() {
  world_.removeHook(preHook_);
  if (postHook_ >= 0) world_.removeHook(postHook_);
}

int BondKernel::bodyIndex(Body* body) {
  // Bodies are few per kernel and added once; a linear search from the back finds a ribbon's
  // neighbours at once (bonds are made in grid order).
  for (int i = static_cast<int>(bodies_.size()) - 1; i >= 0; --i) {
    if (bodies_[i] == body) return i;
  }
  bodies_.push_back(body);
  bodyBonded_.push_back(0);
  const int n = static_cast<int>(bodies_.size());
  x_.conservativeResize(3, n);
  v_.conservativeResize(3, n);
  w_.conservativeResize(3, n);
  force_.conservativeResize(3, n);
  torque_.conservativeResize(3, n);
  R_.emplace_back(Eigen::Matrix3d::Identity());
  const btVector3 invI = body->getInvInertiaDiagLocal();
  if (substeps_ > 1 && (invI.x() != invI.y() || invI.x() != invI.z())) {
    throw std::invalid_argument("bond sub-stepping needs bodies with isotropic inertia");
  }
  invMass_.conservativeResize(n);
  invInertia_.conservativeResize(n);
  invMass_(n - 1) = body->getInvMass();
  invInertia_(n - 1) = invI.x();
  q_.emplace_back(Eigen::Quaterniond::Identity());
  qEnd_.emplace_back(Eigen::Quaterniond::Identity());
  for (Eigen::Matrix3Xd* m : {&offset_, &wEnd_, &vStart_, &wStart_, &userForce_, &userTorque_}) {
    m->conservativeResize(3, n);
  }
  return n - 1;
}

int BondKernel::add(Body* a, Body* b, const Eigen::Vector3d& midpoint, const Eigen::Vector3d& axis,
                    const BondSection& section, const BondStrength& strength, double dampingRatio) {
  const int ia = bodyIndex(a), ib = bodyIndex(b);
  if (ia == ib) throw std::invalid_argument("a bond needs two bodies");
  const Eigen::Matrix3d Ra = toEigen(a->getCenterOfMassTransform().getBasis());
  const Eigen::Matrix3d Rb = toEigen(b->getCenterOfMassTransform().getBasis());
  const Eigen::Vector3d xa = toEigen(a->getCenterOfMassPosition());
  const Eigen::Vector3d xb = toEigen(b->getCenterOfMassPosition());
  // Bond frame in the world: x along the axis, any right-handed y, z.
  const Eigen::Vector3d n = axis.normalized();
  const Eigen::Vector3d helper =
      std::fabs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = helper.cross(n).normalized();
  Eigen::Matrix3d E;
  E.col(0) = n;
  E.col(1) = y;
  E.col(2) = n.cross(y);

  const int i = size();
  a_.push_back(ia);
  b_.push_back(ib);
  ra_.conservativeResize(3, i + 1);
  rb_.conservativeResize(3, i + 1);
  ra_.col(i) = Ra.transpose() * (midpoint - xa);
  rb_.col(i) = Rb.transpose() * (midpoint - xb);
  Qa_.push_back(Ra.transpose() * E);
  const Eigen::Matrix3d dR0 = Rb.transpose() * Ra;
  identityStart_.push_back(dR0.isIdentity(1e-14) ? 1 : 0);
  dR0_.push_back(dR0);

  // Damping c = 2 zeta sqrt(k m): m the pair's reduced mass on the linear axes, its reduced
  // moment of inertia on the angular ones (spheres are isotropic, so any axis).
  const double mass = reduced(a->getInvMass(), b->getInvMass());
  const double moment = reduced(a->getInvInertiaDiagLocal().x(), b->getInvInertiaDiagLocal().x());
  k_.conservativeResize(4, i + 1);
  c_.conservativeResize(4, i + 1);
  k_.col(i) << section.k_normal, section.k_shear, section.k_twist, section.k_bend;
  c_.col(i) << 2 * dampingRatio * std::sqrt(section.k_normal * mass),
      2 * dampingRatio * std::sqrt(section.k_shear * mass),
      2 * dampingRatio * std::sqrt(section.k_twist * moment),
      2 * dampingRatio * std::sqrt(section.k_bend * moment);
  section_.conservativeResize(4, i + 1);
  section_.col(i) << section.radius, section.area, section.inertia, section.polar;
  stressPerLoad_.conservativeResize(3, i + 1);
  stressPerLoad_.col(i) << 1.0 / section.area, section.radius / section.inertia,
      section.radius / section.polar;
  strength_.conservativeResize(3, i + 1);
  strength_.col(i) << strength.tensile, strength.shear, strength.compressive;
  load_.conservativeResize(4, i + 1);
  load_.col(i).setZero();
  alive_.push_back(1);
  bodyBonded_[ia] = bodyBonded_[ib] = 1;
  return i;
}

BondLoad BondKernel::load(int i) const {
  BondLoad l;
  l.normal = load_(0, i);
  l.shear = load_(1, i);
  l.bending = load_(2, i);
  l.torsion = load_(3, i);
  return l;
}

Eigen::Vector3d BondKernel::midpoint(int i) const {
  const btRigidBody* a = bodies_[a_[i]];
  const btRigidBody* b = bodies_[b_[i]];
  const Eigen::Vector3d pa = toEigen(a->getCenterOfMassTransform() * toBullet(ra_.col(i)));
  const Eigen::Vector3d pb = toEigen(b->getCenterOfMassTransform() * toBullet(rb_.col(i)));
  return 0.5 * (pa + pb);
}

std::vector<BrokenBond> BondKernel::takeBroken() {
  std::vector<BrokenBond> out;
  out.swap(broken_);
  return out;
}

void BondKernel::gather() {
  const int nb = static_cast<int>(bodies_.size());
  forEachBody(nb, [&](int j) {
    if (!bodyBonded_[j]) return;
    const btRigidBody* body = bodies_[j];
    const btTransform& t = body->getCenterOfMassTransform();
    x_.col(j) = toEigen(t.getOrigin());
    R_[j] = toEigen(t.getBasis());
    v_.col(j) = toEigen(body->getLinearVelocity());
    w_.col(j) = toEigen(body->getAngularVelocity());
  });
}

void BondKernel::forces(double time, bool recordEnergy) {
  const int n = size();
  if (fb_.cols() != n) {
    fb_.resize(3, n);
    tb_.resize(3, n);
    ta_.resize(3, n);
    energy_.resize(n);
    outcome_.resize(n);
  }
  // Phase 1, in parallel: each bond's loads, stress check, force and moments into its own
  // slots (outcome_, energy_, fb_, tb_, ta_), reading only the gathered state.
  parallelFor(n, world_.threads(), kBondThreshold, [&](int i) {
    if (!alive_[i]) {
      outcome_[i] = kDead;
      return;
    }
    const int ia = a_[i], ib = b_[i];
    const Eigen::Matrix3d& Ra = R_[ia];
    const Eigen::Matrix3d& Rb = R_[ib];
    const Eigen::Vector3d la = Ra * ra_.col(i);  // centre of a to its frame origin, world
    const Eigen::Vector3d lb = Rb * rb_.col(i);
    const Eigen::Vector3d pa = x_.col(ia) + la, pb = x_.col(ib) + lb;
    const Eigen::Vector3d va = v_.col(ia) + w_.col(ia).cross(la);
    const Eigen::Vector3d vb = v_.col(ib) + w_.col(ib).cross(lb);
    // Everything in bond frame a: E_a = R_a Q_a.
    const Eigen::Matrix3d Ea = Ra * Qa_[i];
    const Eigen::Vector3d d = Ea.transpose() * (pb - pa);
    const Eigen::Vector3d dv = Ea.transpose() * (vb - va);
    const Eigen::Vector3d dw = Ea.transpose() * (w_.col(ib) - w_.col(ia));
    // Relative rotation of frame b to frame a, in body a's frame: R_a^T R_b (R_b0^T R_a0).
    Eigen::Matrix3d rel = Ra.transpose() * Rb;
    if (!identityStart_[i]) rel = rel * dR0_[i];
    const Eigen::Vector3d theta = Qa_[i].transpose() * rotationVector(rel);

    const Eigen::Vector3d F(-k_(0, i) * d.x() - c_(0, i) * dv.x(),
                            -k_(1, i) * d.y() - c_(1, i) * dv.y(),
                            -k_(1, i) * d.z() - c_(1, i) * dv.z());
    const Eigen::Vector3d M(-k_(2, i) * theta.x() - c_(2, i) * dw.x(),
                            -k_(3, i) * theta.y() - c_(3, i) * dw.y(),
                            -k_(3, i) * theta.z() - c_(3, i) * dw.z());

    // Load on the bond, as BondNetwork reports it (bond.hpp): normal = force on a along the
    // bond, tension positive (a stretched bond pulls a towards b: -F_x > 0).
    const double normal = -F.x();
    const double shear = std::sqrt(F.y() * F.y() + F.z() * F.z());
    const double torsion = std::fabs(M.x());
    const double bending = std::sqrt(M.y() * M.y() + M.z() * M.z());
    load_.col(i) << normal, shear, bending, torsion;
    // Elastic energy of the springs in this state (the energy audit, world_health.hpp).
    const double energy =
        0.5 * (k_(0, i) * d.x() * d.x() + k_(1, i) * (d.y() * d.y() + d.z() * d.z()) +
               k_(2, i) * theta.x() * theta.x() +
               k_(3, i) * (theta.y() * theta.y() + theta.z() * theta.z()));
    // The maximum-stress rule of bondStress() and bondFails(), written out so the pass
    // makes no calls: stress / strength in tension, shear and compression. The section's
    // divisions are made once per bond (stressPerLoad_): a division is ~15 cycles of latency,
    // and these four were a tenth of the pass. They round differently from bondStress()'s
    // quotients by an ulp at most, which moves a bond across its strength only if its stress
    // equals it to 1e-16; the stresses recorded for a broken bond are bondStress()'s own.
    const double invArea = stressPerLoad_(0, i);
    const double bendingStress = bending * stressPerLoad_(1, i);
    const double tensile = normal * invArea + bendingStress;
    const double compressive = -normal * invArea + bendingStress;
    const double shearStress = shear * invArea + torsion * stressPerLoad_(2, i);
    if (tensile > strength_(0, i) || shearStress > strength_(1, i) ||
        compressive > strength_(2, i)) {
      // Breaks before it acts: a bond never carries a load its strength does not allow. The
      // record is made in phase 2; this slot carries what it needs: the midpoint in fb_, and
      // the energy lost with the bond in energy_. That is all the bond held except its
      // compression: a compressed pair is left overlapping, and Bullet's contact then pushes
      // the spheres apart by position correction (split impulse, outside the audit's books),
      // which hands that energy back to the neighbours' bonds. So only the rest counts as
      // dissipated.
      alive_[i] = 0;
      outcome_[i] = kBroke;
      fb_.col(i) = 0.5 * (pa + pb);
      energy_[i] = energy - (d.x() < 0 ? 0.5 * k_(0, i) * d.x() * d.x() : 0.0);
      return;
    }
    outcome_[i] = kActs;
    energy_[i] = energy;
    const Eigen::Vector3d Fw = Ea * F, Mw = Ea * M;  // on b; minus these on a
    fb_.col(i) = Fw;
    tb_.col(i) = Mw + lb.cross(Fw);
    ta_.col(i) = Mw + la.cross(Fw);
  });

  // Phase 2, serial, in bond order: the sums per body and of the energies, and the records of
  // the broken bonds, in the order (and so to the bit) of a plain loop over the bonds.
  force_.setZero();
  torque_.setZero();
  double stored = 0;
  for (int i = 0; i < n; ++i) {
    if (outcome_[i] == kDead) continue;
    const int ia = a_[i], ib = b_[i];
    if (outcome_[i] == kBroke) {
      BondLoad l;
      l.normal = load_(0, i);
      l.shear = load_(1, i);
      l.bending = load_(2, i);
      l.torsion = load_(3, i);
      BondSection s;
      s.radius = section_(0, i);
      s.area = section_(1, i);
      s.inertia = section_(2, i);
      s.polar = section_(3, i);
      const BondStress st = bondStress(s, l);
      BreakMode mode = BreakMode::Tension;
      bondFails(st, {strength_(0, i), strength_(1, i), strength_(2, i)}, &mode);
      brokenEnergy_ += energy_[i];
      BrokenBond r;
      r.time = time;
      r.bond = i;
      r.mode = mode;
      r.position = fb_.col(i);
      r.load = l;
      r.stress = st;
      broken_.push_back(r);
      world_.setPairCollides(bodies_[ia], bodies_[ib], true);
      continue;
    }
    stored += energy_[i];
    force_.col(ib) += fb_.col(i);
    force_.col(ia) -= fb_.col(i);
    torque_.col(ib) += tb_.col(i);
    torque_.col(ia) -= ta_.col(i);
  }
  if (recordEnergy) stored_ = stored;
}

void BondKernel::beforeStep(double Dt) {
  gather();
  const int nb = static_cast<int>(bodies_.size());
  if (substeps_ == 1) {
    forces(world_.time(), true);
    forEachBody(nb, [&](int j) {
      if (!bodyBonded_[j]) return;
      bodies_[j]->applyCentralForce(toBullet(force_.col(j)));
      bodies_[j]->applyTorque(toBullet(torque_.col(j)));
    });
    return;
  }

  // Sub-cycling (see the header): symplectic Euler of the bonded bodies under bond forces and
  // the forces already applied to them (constant over the step), from the state at t.
  const double dt = Dt / substeps_;
  forEachBody(nb, [&](int j) {
    if (!bodyBonded_[j]) return;
    btRigidBody* body = bodies_[j];
    const btQuaternion q = body->getOrientation();
    q_[j] = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
    vStart_.col(j) = v_.col(j);
    wStart_.col(j) = w_.col(j);
    userForce_.col(j) = toEigen(body->getTotalForce());
    userTorque_.col(j) = toEigen(body->getTotalTorque());
  });
  const Eigen::Matrix3Xd x0 = x_;
  for (int s = 0; s < substeps_; ++s) {
    forces(world_.time() + s * dt, s == 0);
    forEachBody(nb, [&](int j) {
      if (!bodyBonded_[j] || invMass_(j) == 0) return;
      v_.col(j) += (dt * invMass_(j)) * (force_.col(j) + userForce_.col(j));
      w_.col(j) += (dt * invInertia_(j)) * (torque_.col(j) + userTorque_.col(j));
      x_.col(j) += dt * v_.col(j);
      // q += dt/2 (0, w) q, renormalised: the rotation per sub-step is ~1e-5 rad, so this
      // first-order exponential is exact to ~1e-10 rad a step.
      const Eigen::Vector3d h = 0.5 * dt * w_.col(j);
      Eigen::Quaterniond& q = q_[j];
      const Eigen::Quaterniond dq(-h.dot(q.vec()), 0, 0, 0);
      Eigen::Quaterniond next;
      next.w() = q.w() + dq.w();
      next.vec() = q.vec() + q.w() * h + h.cross(q.vec());
      q = next.normalized();
      R_[j] = q.toRotationMatrix();
    });
  }
  // Bullet gets the force and torque that take v0 to v_f over Dt (replacing the ones already
  // applied, which the sub-steps used), and the correction for after its step.
  forEachBody(nb, [&](int j) {
    if (!bodyBonded_[j] || invMass_(j) == 0) return;
    btRigidBody* body = bodies_[j];
    body->clearForces();
    body->applyCentralForce(toBullet((v_.col(j) - vStart_.col(j)) / (Dt * invMass_(j))));
    body->applyTorque(toBullet((w_.col(j) - wStart_.col(j)) / (Dt * invInertia_(j))));
    offset_.col(j) = x_.col(j) - x0.col(j) - Dt * v_.col(j);
    wEnd_.col(j) = w_.col(j);
    qEnd_[j] = q_[j];
  });
}

void BondKernel::afterStep(double Dt) {
  // x = x_f + (v' - v_f) Dt = Bullet's x' + offset; q = exp((w' - w_f) Dt) q_f.
  const int nb = static_cast<int>(bodies_.size());
  forEachBody(nb, [&](int j) {
    if (!bodyBonded_[j] || invMass_(j) == 0) return;
    btRigidBody* body = bodies_[j];
    const btVector3 x = body->getCenterOfMassPosition() + toBullet(offset_.col(j));
    const Eigen::Vector3d dphi = Dt * (toEigen(body->getAngularVelocity()) - wEnd_.col(j));
    const double angle = dphi.norm();
    Eigen::Quaterniond q = qEnd_[j];
    if (angle > 0) q = Eigen::Quaterniond(Eigen::AngleAxisd(angle, dphi / angle)) * q;
    q.normalize();
    body->setCenterOfMassTransform(btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), x));
  });
}

}  // namespace rm

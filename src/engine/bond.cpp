#include "engine/bond.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>
#include <btBulletDynamicsCommon.h>

#include "core/config.hpp"
#include "core/random.hpp"
#include "engine/bond_kernel.hpp"
#include "engine/bullet/convert.hpp"
#include "engine/bullet/world.hpp"
#include "engine/physics_world.hpp"

namespace rm {
namespace {

// Bullet's six-spring constraint with access to its flags. With
// BT_6DOF_FLAGS_USE_INFINITE_ERROR a spring row asks for an infinite relative velocity and
// its impulse is clamped to the spring-damper impulse (k x + c v) dt, so the row delivers
// exactly that impulse whatever the other rows do: an explicit spring-damper, solved with
// the contacts. Without the flag the row aims at a finite velocity and is only bounded by
// that impulse, so within the bound it holds the relative velocity like a rigid joint.
class BondConstraint : public btGeneric6DofSpring2Constraint {
 public:
  using btGeneric6DofSpring2Constraint::btGeneric6DofSpring2Constraint;
  void setExactSprings(bool on) {
    if (on) {
      m_flags |= BT_6DOF_FLAGS_USE_INFINITE_ERROR;
    } else {
      m_flags &= ~BT_6DOF_FLAGS_USE_INFINITE_ERROR;
    }
  }
};

// Any right-handed basis with x along n.
btMatrix3x3 basisAlong(const btVector3& n) {
  btVector3 helper = std::fabs(n.z()) < 0.9 ? btVector3(0, 0, 1) : btVector3(1, 0, 0);
  btVector3 y = helper.cross(n).normalized();
  btVector3 z = n.cross(y);
  return btMatrix3x3(n.x(), y.x(), z.x(), n.y(), y.y(), z.y(), n.z(), y.z(), z.z());
}

// Mass (or moment of inertia) of a body along a direction as seen by a relative motion with
// another: the reduced value, or the free body's own if the other is fixed.
double reduced(double invA, double invB) {
  return 1.0 / (invA + invB);
}

}  // namespace

BondNetwork::BondNetwork(PhysicsWorld& world, const BondSpec& spec, std::uint64_t seed)
    : world_(world), spec_(spec), seed_(seed), drawState_(seed) {
  if (!(spec.youngs_modulus > 0) || !(spec.tensile_strength > 0) || !(spec.shear_strength > 0) ||
      !(spec.compressive_strength > 0)) {
    throw std::invalid_argument("bond modulus and strengths must be positive");
  }
  checkStrengthDistribution(spec);
  if (spec.strength_distribution == StrengthDistribution::Weibull && spec.strength_cov > 0) {
    weibullModulus_ = weibullModulusForCov(spec.strength_cov);
  }
  if (spec.backend == BondBackend::Kernel) {
    kernel_ = std::make_unique<BondKernel>(world, spec.substeps);
  } else if (spec.substeps != 1) {
    throw std::invalid_argument("bond.substeps > 1 needs bond.backend: kernel");
  }
}

BondNetwork::~BondNetwork() {
  for (int i = 0; i < size(); ++i) {
    Bond& b = bonds_[i];
    if (b.constraint) bulletWorld(world_).removeConstraint(b.constraint.get());
    if (kernel_ && kernel_->alive(i)) world_.setPairCollides(b.a, b.b, true);
  }
}

bool BondNetwork::alive(int i) const {
  return kernel_ ? kernel_->alive(i) : bonds_[i].constraint != nullptr;
}

int BondNetwork::add(Body* a, int idA, double ra, Body* b, int idB, double rb) {
  const btVector3 xa = a->getCenterOfMassPosition();
  const btVector3 xb = b->getCenterOfMassPosition();
  const btVector3 d = xb - xa;
  const double length = d.length();
  if (!(length > 0)) throw std::invalid_argument("bonded spheres at the same position");
  const btVector3 n = d / length;

  Bond bond;
  bond.a = a;
  bond.b = b;
  bond.idA = idA;
  bond.idB = idB;
  bond.section = bondSection(spec_, std::min(ra, rb), length);

  // Strengths: one draw per bond (in creation order, so a seed fixes them all), by
  // spec_.strength_distribution (drawStrengthFactor).
  double factor = 1.0;
  if (spec_.strength_cov > 0) {
    Rng rng(drawState_);
    drawState_ = rng.next();
    factor = drawStrengthFactor(spec_, weibullModulus_, rng);
  }
  bond.strength = {spec_.tensile_strength * factor, spec_.shear_strength * factor,
                   spec_.compressive_strength * factor};
  const btVector3 mid = xa + n * (length * ra / (ra + rb));

  if (kernel_) {
    kernel_->add(a, b, toEigen(mid), toEigen(n), bond.section, bond.strength, spec_.damping_ratio);
    // Bonded spheres do not collide (as below): filtered in the broadphase.
    if (!spec_.bonded_spheres_collide) world_.setPairCollides(a, b, false);
    bonds_.push_back(std::move(bond));
    ++live_;
    return static_cast<int>(bonds_.size()) - 1;
  }

  // Both frames at the contact point of the two spheres (the bond's midpoint for equal
  // radii), x along the bond. Relative motion of the frames is then the bond's deformation:
  // linear x stretch, y/z shear at the midpoint; angular x twist, y/z bending.
  const btTransform bondPose(basisAlong(n), mid);
  const btTransform inA = a->getCenterOfMassTransform().inverse() * bondPose;
  const btTransform inB = b->getCenterOfMassTransform().inverse() * bondPose;
  auto c = std::make_unique<BondConstraint>(*a, *b, inA, inB, RO_XYZ);
  c->setExactSprings(spec_.exact_springs);
  // Free on all six axes (lower > upper): the springs alone carry the load.
  c->setLinearLowerLimit(btVector3(1, 1, 1));
  c->setLinearUpperLimit(btVector3(-1, -1, -1));
  c->setAngularLowerLimit(btVector3(1, 1, 1));
  c->setAngularUpperLimit(btVector3(-1, -1, -1));

  // Damping c = 2 zeta sqrt(k m) with m the pair's reduced mass (linear axes) or moment of
  // inertia (angular axes; spheres are isotropic, so any axis).
  const double invMa = a->getInvMass(), invMb = b->getInvMass();
  const double invIa = a->getInvInertiaDiagLocal().x(), invIb = b->getInvInertiaDiagLocal().x();
  const double mass = reduced(invMa, invMb);
  const double moment = reduced(invIa, invIb);
  const BondSection& s = bond.section;
  const double k[6] = {s.k_normal, s.k_shear, s.k_shear, s.k_twist, s.k_bend, s.k_bend};
  for (int i = 0; i < 6; ++i) {
    const double m = i < 3 ? mass : moment;
    c->enableSpring(i, true);
    // Not "limited": Bullet would otherwise lower a stiffness it finds too high for the step.
    c->setStiffness(i, k[i], false);
    c->setDamping(i, 2.0 * spec_.damping_ratio * std::sqrt(k[i] * m), false);
  }
  c->setEquilibriumPoint();
  bond.feedback = std::make_unique<btJointFeedback>();
  c->setJointFeedback(bond.feedback.get());
  c->enableFeedback(true);
  // Bonded spheres do not collide: the bond carries their interaction (they are touching,
  // and a contact in parallel would make the bond rigid in compression and add friction
  // at the very point the shear spring acts). Collision returns when the bond breaks.
  bulletWorld(world_).addConstraint(c.get(), !spec_.bonded_spheres_collide);
  bond.constraint = std::move(c);
  bonds_.push_back(std::move(bond));
  ++live_;
  return static_cast<int>(bonds_.size()) - 1;
}

Eigen::Vector3d BondNetwork::midpoint(int i) const {
  if (kernel_) return kernel_->midpoint(i);
  const Bond& b = bonds_[i];
  btVector3 pa, pb;
  if (b.constraint) {
    pa = b.a->getCenterOfMassTransform() * b.constraint->getFrameOffsetA().getOrigin();
    pb = b.b->getCenterOfMassTransform() * b.constraint->getFrameOffsetB().getOrigin();
  } else {
    pa = b.a->getCenterOfMassPosition();
    pb = b.b->getCenterOfMassPosition();
  }
  return toEigen((pa + pb) * 0.5);
}

BondLoad BondNetwork::load(int i) const {
  if (kernel_) return kernel_->load(i);
  const Bond& b = bonds_[i];
  BondLoad out;
  if (!b.constraint) return out;
  // Force and torque (about its centre of mass) that the bond applied to sphere a in the
  // last step: the solver's row impulses / dt. Moved to the bond midpoint p:
  // M_p = T_a - (p - x_a) x F_a. Then split along the current bond axis n (a to b): the force
  // on a points towards b when the bond is stretched, so N = F_a . n is tension positive.
  const btVector3 F = b.feedback->m_appliedForceBodyA;
  const btVector3 T = b.feedback->m_appliedTorqueBodyA;
  const btVector3 xa = b.a->getCenterOfMassPosition();
  const btVector3 xb = b.b->getCenterOfMassPosition();
  const btVector3 n = (xb - xa).normalized();
  const Eigen::Vector3d mid = midpoint(i);
  const btVector3 p(mid.x(), mid.y(), mid.z());
  const btVector3 M = T - (p - xa).cross(F);
  out.normal = F.dot(n);
  out.shear = (F - out.normal * n).length();
  const double twist = M.dot(n);
  out.torsion = std::fabs(twist);
  out.bending = (M - twist * n).length();
  return out;
}

namespace {
// J, 1/2 F^2 / k per axis of a load (the constraint backend's measure of stored energy).
double loadEnergy(const BondSection& s, const BondLoad& l) {
  return 0.5 * (l.normal * l.normal / s.k_normal + l.shear * l.shear / s.k_shear +
                l.bending * l.bending / s.k_bend + l.torsion * l.torsion / s.k_twist);
}
}  // namespace

double BondNetwork::storedEnergy() const {
  if (kernel_) return kernel_->storedEnergy();
  double e = 0;
  for (int i = 0; i < size(); ++i) {
    if (bonds_[i].constraint) e += loadEnergy(bonds_[i].section, load(i));
  }
  return e;
}

double BondNetwork::brokenEnergy() const {
  return kernel_ ? kernel_->brokenEnergy() : brokenEnergy_;
}

void BondNetwork::breakBond(int i) {
  Bond& b = bonds_[i];
  // As the kernel's (bond_kernel.cpp): a compressed pair's overlap is left to the contact.
  const BondLoad l = load(i);
  brokenEnergy_ += loadEnergy(b.section, l) -
                   (l.normal < 0 ? 0.5 * l.normal * l.normal / b.section.k_normal : 0.0);
  bulletWorld(world_).removeConstraint(b.constraint.get());
  b.constraint.reset();
  b.feedback.reset();
  --live_;
}

int BondNetwork::checkBreakage(double time) {
  if (kernel_) {
    std::vector<BrokenBond> newly = kernel_->takeBroken();
    for (BrokenBond& r : newly) {
      r.a = bonds_[r.bond].idA;
      r.b = bonds_[r.bond].idB;
      broken_.push_back(r);
    }
    live_ -= static_cast<int>(newly.size());
    return static_cast<int>(newly.size());
  }
  int count = 0;
  for (int i = 0; i < size(); ++i) {
    if (!bonds_[i].constraint) continue;
    const BondLoad l = load(i);
    const BondStress st = bondStress(bonds_[i].section, l);
    BreakMode mode;
    if (!bondFails(st, bonds_[i].strength, &mode)) continue;
    BrokenBond r;
    r.time = time;
    r.bond = i;
    r.a = bonds_[i].idA;
    r.b = bonds_[i].idB;
    r.mode = mode;
    r.position = midpoint(i);
    r.load = l;
    r.stress = st;
    broken_.push_back(r);
    breakBond(i);
    ++count;
  }
  return count;
}

std::vector<int> fragmentLabels(const BondNetwork& bonds, int nSpheres, int* count) {
  std::vector<int> parent(nSpheres);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int i = 0; i < bonds.size(); ++i) {
    if (!bonds.alive(i)) continue;
    const int ra = find(bonds.sphereA(i)), rb = find(bonds.sphereB(i));
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
  std::vector<int> label(nSpheres, -1), rootLabel(nSpheres, -1);
  int n = 0;
  for (int s = 0; s < nSpheres; ++s) {
    const int r = find(s);
    if (rootLabel[r] < 0) rootLabel[r] = n++;
    label[s] = rootLabel[r];
  }
  if (count != nullptr) *count = n;
  return label;
}

}  // namespace rm

#include "engine/annular_cell.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "engine/bullet/world.hpp"
#include "engine/physics_world.hpp"

namespace rm {

namespace {
// Bullet rounds a box's edges by its margin (4 cm by default, larger than a ridge): 2 um keeps
// the ridges and plates sharp to well under a sphere's size.
constexpr double kBoxMargin = 2e-6;

btTransform polar(double angle, double radius, double z) {
  btQuaternion q(btVector3(0, 0, 1), angle);
  return btTransform(q, btVector3(radius * std::cos(angle), radius * std::sin(angle), z));
}
}  // namespace

AnnularCellRig::AnnularCellRig(PhysicsWorld& world, const AnnularCellGeometry& g, BodyTag baseTag,
                               BodyTag lidTag, double lidMass, double lidRidgeTipZ)
    : world_(world), geometry_(g), lidMass_(lidMass) {
  if (!(g.outer_radius > g.inner_radius) || g.inner_radius <= 0) {
    throw std::invalid_argument("cell: outer radius must exceed inner radius > 0");
  }
  auto box = [this](double hx, double hy, double hz) {
    boxes_.push_back(std::make_unique<btBoxShape>(btVector3(hx, hy, hz)));
    boxes_.back()->setMargin(std::min(kBoxMargin, 0.5 * std::min({hx, hy, hz})));
    return boxes_.back().get();
  };
  const double ri = g.inner_radius, ro = g.outer_radius, rm = g.medianRadius();
  const double halfSpan = 0.5 * (ro - ri);
  const int nRidges = g.ridgeCount();
  const int nSeg = g.wall_segments;
  const double segAngle = 2 * std::numbers::pi / nSeg;
  const double wallT = 2e-3;  // m, wall thickness (outside the annulus)

  // Base: floor (a box under the whole cell, top at z = 0), ridges, walls.
  baseShape_ = std::make_unique<btCompoundShape>(true, 2 * nRidges + 2 * nSeg + 1);
  const double floorHalf = ro + wallT + 1e-3;
  baseShape_->addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -1e-3)),
                            box(floorHalf, floorHalf, 1e-3));
  btBoxShape* ridge = box(halfSpan, 0.5 * g.ridges.width, 0.5 * g.ridges.height);
  for (int k = 0; k < nRidges; ++k) {
    const double a = 2 * std::numbers::pi * k / nRidges;
    baseShape_->addChildShape(polar(a, rm, 0.5 * g.ridges.height), ridge);
  }
  // Wall segments: boxes tangent to the circle, long enough to close the polygon's corners.
  for (int w = 0; w < 2; ++w) {
    const double rc = w == 0 ? ri - 0.5 * wallT : ro + 0.5 * wallT;
    const double halfLen = (rc + 0.5 * wallT) * std::tan(0.5 * segAngle) * 1.05;
    btBoxShape* seg = box(0.5 * wallT, halfLen, 0.5 * g.wall_height);
    for (int k = 0; k < nSeg; ++k) {
      baseShape_->addChildShape(polar(segAngle * k, rc, 0.5 * g.wall_height), seg);
    }
  }
  BodyInfo steel;
  steel.material = Material::Steel;
  steel.tag = baseTag;
  steel.index = 0;
  base_ = addKinematic(world, baseShape_.get(), btTransform::getIdentity(), steel);

  // Lid: plate segments between the walls (less the clearance) and ridges below, in the lid
  // frame whose origin is the plate's underside at the axis.
  const double li = ri + g.lid_clearance, lo = ro - g.lid_clearance;
  lidShape_ = std::make_unique<btCompoundShape>(true, nRidges + nSeg);
  {
    const double halfLen = lo * std::tan(0.5 * segAngle) * 1.02;
    btBoxShape* plate = box(0.5 * (lo - li), halfLen, 0.5 * g.lid_thickness);
    for (int k = 0; k < nSeg; ++k) {
      lidShape_->addChildShape(polar(segAngle * k, 0.5 * (li + lo), 0.5 * g.lid_thickness), plate);
    }
  }
  btBoxShape* lidRidge = box(0.5 * (lo - li), 0.5 * g.ridges.width, 0.5 * g.ridges.height);
  for (int k = 0; k < nRidges; ++k) {
    // Offset by half a pitch from the base's ridges at the start (tips between tips).
    const double a = 2 * std::numbers::pi * (k + 0.5) / nRidges;
    lidShape_->addChildShape(polar(a, 0.5 * (li + lo), -0.5 * g.ridges.height), lidRidge);
  }
  lidTipOffset_ = g.ridges.height;
  // Inertia is irrelevant (no rotation); a plate's, to keep Bullet's numbers sane.
  const double I = 0.5 * lidMass * (ri * ri + ro * ro) / 2;
  steel.tag = lidTag;
  lid_ = addDynamic(
      world, lidShape_.get(), lidMass, btVector3(I, I, 2 * I),
      btTransform(btQuaternion::getIdentity(), btVector3(0, 0, lidRidgeTipZ + lidTipOffset_)),
      steel);
  lid_->setLinearFactor(btVector3(0, 0, 1));
  lid_->setAngularFactor(btVector3(0, 0, 0));
  world.setPairCollides(lid_, base_, false);
}

AnnularCellRig::~AnnularCellRig() {
  if (lid_ != nullptr) world_.removeBody(lid_);
  if (base_ != nullptr) world_.removeBody(base_);
}

double AnnularCellRig::lidRidgeTipZ() const {
  return lid_->getWorldTransform().getOrigin().z() - lidTipOffset_;
}

double AnnularCellRig::lidVelocityZ() const {
  return lid_->getLinearVelocity().z();
}

void AnnularCellRig::pressLid(double force) const {
  lid_->applyCentralForce(btVector3(0, 0, -force));
}

bool AnnularCellRig::stopLid() const {
  const double tip = lidRidgeTipZ();
  const double stop = geometry_.ridges.height;
  if (tip >= stop) return false;
  btTransform t = lid_->getWorldTransform();
  t.getOrigin().setZ(stop + lidTipOffset_);
  lid_->setWorldTransform(t);
  if (lid_->getLinearVelocity().z() < 0) lid_->setLinearVelocity(btVector3(0, 0, 0));
  return true;
}

double AnnularCellRig::baseTorqueZ(double dt) const {
  const btCollisionDispatcher* d =
      static_cast<const btCollisionDispatcher*>(bulletWorld(world_).getDispatcher());
  double torque = 0;
  const int n = d->getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
    const bool onA = pm->getBody0() == base_;
    const bool onB = pm->getBody1() == base_;
    if (!onA && !onB) continue;
    for (int c = 0; c < pm->getNumContacts(); ++c) {
      const btManifoldPoint& p = pm->getContactPoint(c);
      // Bullet's normal points from B to A; the impulses act on A along +normal (and the
      // friction directions), on B opposite.
      btVector3 impulse = p.m_normalWorldOnB * p.m_appliedImpulse +
                          p.m_lateralFrictionDir1 * p.m_appliedImpulseLateral1 +
                          p.m_lateralFrictionDir2 * p.m_appliedImpulseLateral2;
      if (onB) impulse = -impulse;
      const btVector3& at = onA ? p.getPositionWorldOnA() : p.getPositionWorldOnB();
      torque += (at.x() * impulse.y() - at.y() * impulse.x()) / dt;
    }
  }
  return torque;
}

std::vector<double> AnnularCellRig::ridgeAngles() const {
  std::vector<double> a;
  const int n = geometry_.ridgeCount();
  for (int k = 0; k < n; ++k) a.push_back(2 * std::numbers::pi * k / n);
  return a;
}

void retireBody(PhysicsWorld& world, Body* body) {
  world.freeze(body);
}

}  // namespace rm

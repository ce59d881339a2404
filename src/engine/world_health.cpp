#include "engine/world_health.hpp"

#include <algorithm>
#include <cmath>

#include <btBulletDynamicsCommon.h>

#include "engine/bullet/convert.hpp"
#include "engine/bullet/world.hpp"
#include "engine/physics_world.hpp"

namespace rm {

std::optional<BodyFault> findUnhealthyBody(const PhysicsWorld& world,
                                           const Eigen::AlignedBox3d& box) {
  const auto& objects = bulletWorld(world).getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btRigidBody* body = btRigidBody::upcast(objects[i]);
    if (body == nullptr || body->isStaticOrKinematicObject()) continue;
    const btVector3 p = body->getCenterOfMassPosition();
    const btVector3 v = body->getLinearVelocity();
    const btVector3 w = body->getAngularVelocity();
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      finite = finite && std::isfinite(p[k]) && std::isfinite(v[k]) && std::isfinite(w[k]);
    }
    const Eigen::Vector3d x(p.x(), p.y(), p.z());
    if (finite && box.contains(x)) continue;
    const BodyInfo& info = bodyInfo(body);
    return BodyFault{info.tag, info.index, finite, x};
  }
  return std::nullopt;
}

namespace {

// J, 1/2 m v^2 + 1/2 w.I w for velocities v, w of a dynamic body (inertia from its local
// inverse diagonal: an axis Bullet holds fixed, inverse 0, carries nothing).
double kinetic(const btRigidBody* body, const btVector3& v, const btVector3& w) {
  const double invM = body->getInvMass();
  double e = invM > 0 ? 0.5 * v.length2() / invM : 0.0;
  const btVector3 wl = body->getCenterOfMassTransform().getBasis().transpose() * w;
  const btVector3 invI = body->getInvInertiaDiagLocal();
  for (int k = 0; k < 3; ++k) {
    if (invI[k] > 0) e += 0.5 * wl[k] * wl[k] / invI[k];
  }
  return e;
}

double potential(const btRigidBody* body) {
  const double invM = body->getInvMass();
  return invM > 0 ? -body->getGravity().dot(body->getCenterOfMassPosition()) / invM : 0.0;
}

bool audited(const btRigidBody* body) {
  return body != nullptr && !body->isStaticOrKinematicObject() && body->getInvMass() > 0;
}

}  // namespace

double mechanicalEnergy(const Body* body) {
  if (!audited(body)) return 0;
  return kinetic(body, body->getLinearVelocity(), body->getAngularVelocity()) + potential(body);
}

double mechanicalEnergy(const PhysicsWorld& world) {
  const auto& objects = bulletWorld(world).getCollisionObjectArray();
  double e = 0;
  for (int i = 0; i < objects.size(); ++i) e += mechanicalEnergy(asBody(objects[i]));
  return e;
}

ContactWork kinematicContactWork(const PhysicsWorld& world) {
  ContactWork w;
  btDispatcher* dispatcher = const_cast<btDispatcher*>(bulletWorld(world).getDispatcher());
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* man = dispatcher->getManifoldByIndexInternal(m);
    const btRigidBody* b0 = btRigidBody::upcast(man->getBody0());
    const btRigidBody* b1 = btRigidBody::upcast(man->getBody1());
    if (b0 == nullptr || b1 == nullptr) continue;
    const bool k0 = b0->isKinematicObject(), k1 = b1->isKinematicObject();
    if (k0 == k1) continue;  // neither (or both) driven
    const btRigidBody* driven = k0 ? b0 : b1;
    for (int p = 0; p < man->getNumContacts(); ++p) {
      // m_normalWorldOnB points from body 1 to body 0; the impulses act on body 0 along it
      // (and the friction directions), on body 1 opposite (contact_probe.cpp).
      const btManifoldPoint& pt = man->getContactPoint(p);
      const btVector3 on0 = pt.m_normalWorldOnB * pt.m_appliedImpulse +
                            pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                            pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
      const btVector3 onDynamic = k0 ? -on0 : on0;
      const btVector3 at = k0 ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
      const btVector3 v = driven->getVelocityInLocalPoint(at - driven->getCenterOfMassPosition());
      const double dw = onDynamic.dot(v);
      w.net += dw;
      w.gross += std::fabs(dw);
    }
  }
  return w;
}

void EnergyAudit::beforeStep(const PhysicsWorld& world) {
  before_.clear();
  potential_ = 0;
  const auto& objects = bulletWorld(world).getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const Body* body = asBody(objects[i]);
    if (!audited(body)) continue;
    before_.push_back(
        {body, toEigen(body->getLinearVelocity()), toEigen(body->getAngularVelocity())});
    potential_ += potential(body);
  }
}

std::optional<EnergyExcess> EnergyAudit::afterStep(const PhysicsWorld& world, double extra) {
  (void)world;  // the bodies are those of beforeStep: nothing enters or leaves in a step
  double kin = 0;
  for (const Before& b : before_) {
    const btVector3 v =
        toBullet(Eigen::Vector3d(0.5 * (b.v + toEigen(b.body->getLinearVelocity()))));
    const btVector3 w =
        toBullet(Eigen::Vector3d(0.5 * (b.w + toEigen(b.body->getAngularVelocity()))));
    kin += kinetic(b.body, v, w);
  }
  energy_ = kin + potential_ + extra;
  const double x = excess();
  if (scale_ > 0) maxFraction_ = std::max(maxFraction_, x / scale_);
  if (std::isfinite(x) && x <= tolerance_ * scale_) return std::nullopt;
  return EnergyExcess{x, scale_};
}

}  // namespace rm

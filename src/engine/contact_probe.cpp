#include "engine/contact_probe.hpp"

#include <algorithm>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "engine/bullet/convert.hpp"
#include "engine/bullet/world.hpp"
#include "engine/physics_world.hpp"

namespace rm {

ContactProbe::ContactProbe(BodyTag probed, std::vector<BodyTag> partners, int count)
    : probed_(probed), partners_(std::move(partners)), readings_(count) {
  if (count < 1) throw std::invalid_argument("ContactProbe: probe at least one body");
  if (partners_.empty()) throw std::invalid_argument("ContactProbe: name at least one partner tag");
}

bool ContactProbe::isPartner(BodyTag t) const {
  return std::find(partners_.begin(), partners_.end(), t) != partners_.end();
}

void ContactProbe::measure(const PhysicsWorld& world) {
  std::fill(readings_.begin(), readings_.end(), ContactReading());
  const double dt = world.timeStep();
  // Bullet's dispatcher has no const access to its manifolds; this only reads them.
  btDispatcher* dispatcher = const_cast<btDispatcher*>(bulletWorld(world).getDispatcher());
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* man = dispatcher->getManifoldByIndexInternal(m);
    // Most manifolds are pairs whose boxes overlap but which do not touch (a ribbon's diagonal
    // neighbours): no point, nothing to read, and no need to look at their bodies.
    if (man->getNumContacts() == 0) continue;
    const BodyInfo& i0 = bodyInfo(man->getBody0());
    const BodyInfo& i1 = bodyInfo(man->getBody1());
    bool probedIs0;
    if (i0.tag == probed_ && isPartner(i1.tag)) {
      probedIs0 = true;
    } else if (i1.tag == probed_ && isPartner(i0.tag)) {
      probedIs0 = false;
    } else {
      continue;
    }
    const int index = probedIs0 ? i0.index : i1.index;
    if (index < 0 || index >= static_cast<int>(readings_.size())) continue;
    ContactReading& r = readings_[index];
    bool touching = false;
    for (int p = 0; p < man->getNumContacts(); ++p) {
      // In a manifold, m_normalWorldOnB points from body 1 to body 0, and the impulses are
      // those the solver applied to body 0.
      const btManifoldPoint& pt = man->getContactPoint(p);
      const btVector3 on0 = pt.m_normalWorldOnB * pt.m_appliedImpulse +
                            pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                            pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
      const btVector3 onProbed = probedIs0 ? on0 : -on0;
      r.force += toEigen(onProbed) / dt;
      r.normal_force += pt.m_appliedImpulse / dt;
      const btCollisionObject* partner = probedIs0 ? man->getBody1() : man->getBody0();
      r.partner_centre +=
          toEigen(partner->getWorldTransform().getOrigin()) * (pt.m_appliedImpulse / dt);
      touching = touching || pt.m_appliedImpulse > 0;
    }
    if (touching) ++r.contacts;
  }
  for (ContactReading& r : readings_) {
    r.partner_centre = r.normal_force > 0 ? Eigen::Vector3d(r.partner_centre / r.normal_force)
                                          : Eigen::Vector3d::Zero();
  }
}

std::vector<StrongestContact> strongestContacts(const PhysicsWorld& world, BodyTag tag,
                                                const std::vector<char>& wanted) {
  std::vector<StrongestContact> hits;
  auto record = [&](const btCollisionObject* self, const btCollisionObject* other,
                    const btManifoldPoint& cp, const btVector3& point) {
    const BodyInfo& si = bodyInfo(self);
    if (si.tag != tag || si.index < 0 || si.index >= static_cast<int>(wanted.size()) ||
        !wanted[si.index]) {
      return;
    }
    StrongestContact* slot = nullptr;
    for (auto& h : hits) {
      if (h.index == si.index) slot = &h;
    }
    if (slot != nullptr && cp.getAppliedImpulse() <= slot->impulse) return;
    if (slot == nullptr) slot = &hits.emplace_back();
    const BodyInfo& oi = bodyInfo(other);
    slot->index = si.index;
    slot->partner_tag = oi.tag;
    slot->partner_index = oi.index;
    slot->point = toEigen(point);
    slot->partner_velocity.setZero();
    if (const btRigidBody* rb = btRigidBody::upcast(other)) {
      slot->partner_velocity =
          toEigen(rb->getVelocityInLocalPoint(point - rb->getCenterOfMassPosition()));
    }
    slot->impulse = cp.getAppliedImpulse();
  };
  const btDispatcher* dispatcher = bulletWorld(world).getDispatcher();
  const int n = dispatcher->getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* manifold =
        const_cast<btDispatcher*>(dispatcher)->getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& cp = manifold->getContactPoint(c);
      if (!(cp.getAppliedImpulse() > 0)) continue;
      record(a, b, cp, cp.getPositionWorldOnA());
      record(b, a, cp, cp.getPositionWorldOnB());
    }
  }
  return hits;
}

ContactReading ContactProbe::total() const {
  ContactReading t;
  for (const ContactReading& r : readings_) {
    t.force += r.force;
    t.normal_force += r.normal_force;
    t.contacts += r.contacts;
  }
  return t;
}

}  // namespace rm

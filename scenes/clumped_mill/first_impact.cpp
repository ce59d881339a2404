#include "clumped_mill/first_impact.hpp"

#include <btBulletDynamicsCommon.h>

#include "engine/mill.hpp"
#include "engine/physics_world.hpp"

namespace rm {

const char* partnerName(Partner p) {
  switch (p) {
    case Partner::None:
      return "none";
    case Partner::Bar:
      return "bar";
    case Partner::Trough:
      return "trough";
    case Partner::EndWall:
      return "end_wall";
    case Partner::SideWall:
      return "side_wall";
    case Partner::Ribbon:
      return "ribbon";
  }
  return "?";
}

const char* zoneName(Zone z) {
  return z == Zone::Top ? "top" : "bottom";
}

namespace {
Partner partnerOf(BodyTag t) {
  if (t == mill_tag::bar) return Partner::Bar;
  if (t == mill_tag::trough) return Partner::Trough;
  if (t == mill_tag::end_wall) return Partner::EndWall;
  if (t == mill_tag::side_wall) return Partner::SideWall;
  if (t == kClumpTag) return Partner::Ribbon;
  return Partner::None;
}
}  // namespace

std::vector<ContactHit> scanRibbonContacts(btDispatcher& dispatcher,
                                           const std::vector<char>& wanted) {
  std::vector<ContactHit> hits;
  auto record = [&](const btCollisionObject* self, const btCollisionObject* other,
                    const btManifoldPoint& cp, const btVector3& point) {
    const BodyInfo& si = bodyInfo(self);
    if (si.tag != kClumpTag || si.index < 0 || si.index >= static_cast<int>(wanted.size()) ||
        !wanted[si.index]) {
      return;
    }
    ContactHit* slot = nullptr;
    for (auto& h : hits) {
      if (h.ribbon == si.index) slot = &h;
    }
    if (slot != nullptr && cp.getAppliedImpulse() <= slot->impulse) return;
    if (slot == nullptr) slot = &hits.emplace_back();
    const BodyInfo& oi = bodyInfo(other);
    slot->ribbon = si.index;
    slot->partner = partnerOf(oi.tag);
    slot->partner_index = oi.index;
    slot->point = Eigen::Vector3d(point.x(), point.y(), point.z());
    slot->partner_velocity.setZero();
    if (const btRigidBody* rb = btRigidBody::upcast(other)) {
      const btVector3 v = rb->getVelocityInLocalPoint(point - rb->getCenterOfMassPosition());
      slot->partner_velocity = Eigen::Vector3d(v.x(), v.y(), v.z());
    }
    slot->impulse = cp.getAppliedImpulse();
  };
  const int n = dispatcher.getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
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

}  // namespace rm

#include "engine/world_health.hpp"

#include <cmath>

#include <btBulletDynamicsCommon.h>

#include "engine/physics_world.hpp"

namespace rm {

std::optional<BodyFault> findUnhealthyBody(const PhysicsWorld& world,
                                           const Eigen::AlignedBox3d& box) {
  const auto& objects = world.bullet().getCollisionObjectArray();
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

}  // namespace rm

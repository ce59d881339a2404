// Test fixture helpers: fail on NaN or escaped bodies.
#pragma once

#include <cmath>
#include <string>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "engine/physics_world.hpp"

namespace rm::testing {

// Every dynamic body of the world has a finite state and lies inside the box [lo, hi].
inline ::testing::AssertionResult worldHealthy(const PhysicsWorld& world, const btVector3& lo,
                                               const btVector3& hi) {
  const auto& objects = world.bullet().getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btRigidBody* body = btRigidBody::upcast(objects[i]);
    if (body == nullptr || body->isStaticOrKinematicObject()) continue;
    const btVector3 p = body->getCenterOfMassPosition();
    const btVector3 v = body->getLinearVelocity();
    const btVector3 w = body->getAngularVelocity();
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p[k]) || !std::isfinite(v[k]) || !std::isfinite(w[k])) {
        return ::testing::AssertionFailure() << "body " << i << " has a non-finite state";
      }
      if (p[k] < lo[k] || p[k] > hi[k]) {
        return ::testing::AssertionFailure() << "body " << i << " escaped: (" << p.x() << ", "
                                             << p.y() << ", " << p.z() << ") m outside the box";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace rm::testing

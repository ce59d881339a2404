#include "engine/body_state.hpp"

#include <btBulletDynamicsCommon.h>

#include "engine/bullet_convert.hpp"

namespace rm {

BodyState bodyState(const btRigidBody* body) {
  BodyState s;
  s.pose = toEigen(body->getCenterOfMassTransform());
  s.velocity = toEigen(body->getLinearVelocity());
  s.angular_velocity = toEigen(body->getAngularVelocity());
  return s;
}

}  // namespace rm

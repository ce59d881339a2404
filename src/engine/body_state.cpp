#include "engine/body_state.hpp"

#include "engine/bullet/world.hpp"

#include "engine/bullet/convert.hpp"

namespace rm {

BodyState bodyState(const Body* body) {
  BodyState s;
  s.pose = toEigen(body->getCenterOfMassTransform());
  s.velocity = toEigen(body->getLinearVelocity());
  s.angular_velocity = toEigen(body->getAngularVelocity());
  return s;
}

void setBodyVelocity(Body* body, const Eigen::Vector3d& velocity,
                     const Eigen::Vector3d& angularVelocity) {
  body->setLinearVelocity(toBullet(velocity));
  body->setAngularVelocity(toBullet(angularVelocity));
}

}  // namespace rm

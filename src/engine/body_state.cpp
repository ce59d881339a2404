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

void setBodyPose(Body* body, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  btTransform t;
  t.setOrigin(toBullet(Eigen::Vector3d(pose.translation())));
  t.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
  body->setCenterOfMassTransform(t);
}

void applyBodyForce(Body* body, const Eigen::Vector3d& force) {
  body->applyCentralForce(toBullet(force));
}

void applyBodyTorque(Body* body, const Eigen::Vector3d& torque) {
  body->applyTorque(toBullet(torque));
}

}  // namespace rm

#include "engine/body_state.hpp"

#include <btBulletDynamicsCommon.h>

namespace rm {

BodyState bodyState(const btRigidBody* body) {
  const btTransform& x = body->getCenterOfMassTransform();
  const btMatrix3x3& R = x.getBasis();
  BodyState s;
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R[i][j];
  s.pose.linear() = m;
  s.pose.translation() = Eigen::Vector3d(x.getOrigin().x(), x.getOrigin().y(), x.getOrigin().z());
  const btVector3 v = body->getLinearVelocity(), w = body->getAngularVelocity();
  s.velocity = Eigen::Vector3d(v.x(), v.y(), v.z());
  s.angular_velocity = Eigen::Vector3d(w.x(), w.y(), w.z());
  return s;
}

}  // namespace rm

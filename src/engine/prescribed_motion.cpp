#include "engine/prescribed_motion.hpp"

#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "engine/physics_world.hpp"

namespace rm {
namespace {

btTransform toBullet(const Eigen::Isometry3d& p) {
  const Eigen::Matrix3d R = p.rotation();
  const Eigen::Vector3d x = p.translation();
  return btTransform(
      btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
      btVector3(x.x(), x.y(), x.z()));
}

}  // namespace

PrescribedMotion::PrescribedMotion(btRigidBody* body, Path path)
    : body_(body), path_(std::move(path)) {
  if (body_ == nullptr || !body_->isKinematicObject()) {
    throw std::invalid_argument("PrescribedMotion: the body must be kinematic");
  }
  if (!path_) throw std::invalid_argument("PrescribedMotion: no path");
}

void PrescribedMotion::place(double t, double dt) {
  const btTransform now = toBullet(path_(t));
  body_->setWorldTransform(now);
  body_->setInterpolationWorldTransform(toBullet(path_(t - dt)));
  PhysicsWorld::setKinematicPose(body_, now);
}

void PrescribedMotion::drive(double t) {
  PhysicsWorld::setKinematicPose(body_, toBullet(path_(t)));
}

}  // namespace rm

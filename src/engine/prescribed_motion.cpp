#include "engine/prescribed_motion.hpp"

#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "engine/bullet_convert.hpp"
#include "engine/physics_world.hpp"

namespace rm {

PrescribedMotion::PrescribedMotion(btRigidBody* body, Path path)
    : body_(body), path_(std::move(path)) {
  if (body_ == nullptr || !body_->isKinematicObject()) {
    throw std::invalid_argument("PrescribedMotion: the body must be kinematic");
  }
  if (!path_) throw std::invalid_argument("PrescribedMotion: no path");
}

void PrescribedMotion::place(double t, double dt) {
  const btTransform now = toBulletTransform(path_(t));
  body_->setWorldTransform(now);
  body_->setInterpolationWorldTransform(toBulletTransform(path_(t - dt)));
  PhysicsWorld::setKinematicPose(body_, now);
}

void PrescribedMotion::drive(double t) {
  PhysicsWorld::setKinematicPose(body_, toBulletTransform(path_(t)));
}

}  // namespace rm

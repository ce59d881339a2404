#include "engine/prescribed_motion.hpp"

#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "engine/bullet/convert.hpp"
#include "engine/bullet/world.hpp"
#include "engine/physics_world.hpp"

namespace rm {

PrescribedMotion::PrescribedMotion(Body* body, Path path) : body_(body), path_(std::move(path)) {
  if (body_ == nullptr || !body_->isKinematicObject()) {
    throw std::invalid_argument("PrescribedMotion: the body must be kinematic");
  }
  if (!path_) throw std::invalid_argument("PrescribedMotion: no path");
}

void PrescribedMotion::place(double t, double dt) {
  const btTransform now = toBulletTransform(path_(t));
  body_->setWorldTransform(now);
  body_->setInterpolationWorldTransform(toBulletTransform(path_(t - dt)));
  rm::setKinematicPose(body_, now);
}

void PrescribedMotion::drive(double t) {
  rm::setKinematicPose(body_, toBulletTransform(path_(t)));
}

}  // namespace rm

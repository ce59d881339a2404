#include "engine/spring_mount.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "engine/bullet/world.hpp"
#include "engine/physics_world.hpp"

namespace rm {

SpringMount::SpringMount(PhysicsWorld& world, Body* body, const SpringMountSpec& spec)
    : world_(world), body_(body), spec_(spec) {
  if (body == nullptr || body->isStaticOrKinematicObject() || body->getInvMass() <= 0) {
    throw std::invalid_argument("SpringMount: the body must be a dynamic body of finite mass");
  }
  if (spec.axis < 0 || spec.axis > 2) {
    throw std::invalid_argument("SpringMount: axis must be 0 (x), 1 (y) or 2 (z)");
  }
  if (!(spec.stiffness > 0)) throw std::invalid_argument("SpringMount: stiffness must be > 0");
  if (!(spec.damping_ratio >= 0 && spec.damping_ratio <= 2)) {
    throw std::invalid_argument("SpringMount: damping_ratio must be in [0, 2]");
  }
  btVector3 along(0, 0, 0);
  along[spec.axis] = 1;
  body->setLinearFactor(along);
  body->setAngularFactor(btVector3(0, 0, 0));
  body->setGravity(btVector3(0, 0, 0));
  rest_ = body->getCenterOfMassPosition()[spec.axis];
  const double mass = 1.0 / body->getInvMass();
  damping_ = 2.0 * spec.damping_ratio * std::sqrt(spec.stiffness * mass);
  // Applied with the bonds' and the bar contacts' forces, from the state at the step's start.
  hook_ = world.addPreStepHook([this](double) {
    const double u = displacement();
    const double du = body_->getLinearVelocity()[spec_.axis];
    force_ = -(spec_.stiffness * u + damping_ * du);
    btVector3 f(0, 0, 0);
    f[spec_.axis] = force_;
    body_->applyCentralForce(f);
  });
}

SpringMount::~SpringMount() {
  world_.removeHook(hook_);
}

double SpringMount::displacement() const {
  return body_->getCenterOfMassPosition()[spec_.axis] - rest_;
}

double SpringMount::storedEnergy() const {
  const double u = displacement();
  return 0.5 * spec_.stiffness * u * u;
}

double SpringMount::period() const {
  return 2.0 * std::numbers::pi * std::sqrt(1.0 / (body_->getInvMass() * spec_.stiffness));
}

}  // namespace rm

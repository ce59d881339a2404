#include "engine/soft_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "engine/bullet/convert.hpp"
#include "engine/bullet/world.hpp"
#include "engine/contact_law.hpp"
#include "engine/physics_world.hpp"

namespace rm {

SoftCapsuleContacts::SoftCapsuleContacts(PhysicsWorld& world, std::vector<Body*> capsuleBodies,
                                         Material capsuleMaterial, CapsulePath capsules)
    : world_(world),
      capsuleBodies_(std::move(capsuleBodies)),
      capsuleMaterial_(capsuleMaterial),
      capsules_(std::move(capsules)),
      readings_(capsuleBodies_.size()),
      state_(capsuleBodies_.size()),
      reach_(capsuleBodies_.size()) {
  hook_ = world_.addPreStepHook([this](double dt) { beforeStep(dt); });
}

SoftCapsuleContacts::~SoftCapsuleContacts() {
  world_.removeHook(hook_);
}

void SoftCapsuleContacts::addSphere(Body* sphere, double radius, Material material) {
  int law = -1;
  for (std::size_t k = 0; k < lawMaterial_.size(); ++k) {
    if (lawMaterial_[k] == material) law = static_cast<int>(k);
  }
  if (law < 0) {
    // The pair's law from the one contact-law module (engine/contact_law.hpp), EDEM's form:
    // F_n is not clamped at zero, so a sphere leaves a bar at e of its approach speed (with
    // the clamp it left at 0.47 for e = 0.4, notes/contact-law.md).
    const HertzMindlinLaw l =
        HertzMindlinLaw::between(material, capsuleMaterial_, world_.interactions());
    laws_.push_back(l);
    lawMaterial_.push_back(material);
    law = static_cast<int>(laws_.size()) - 1;
  }
  spheres_.push_back(sphere);
  radius_.push_back(radius);
  mass_.push_back(1.0 / sphere->getInvMass());
  law_.push_back(law);
  histories_.push_back(0);
  maxRadius_ = std::max(maxRadius_, radius);
  for (Body* c : capsuleBodies_) world_.setPairCollides(sphere, c, false);
}

void SoftCapsuleContacts::removeSphere(Body* sphere) {
  const auto it = std::find(spheres_.begin(), spheres_.end(), sphere);
  if (it == spheres_.end()) return;
  const std::size_t i = static_cast<std::size_t>(it - spheres_.begin());
  // Swap-remove; histories of the moved sphere are keyed by index, so drop both's.
  const std::size_t last = spheres_.size() - 1;
  const int nc = capsuleCount();
  for (int c = 0; c < nc; ++c) {
    history_.erase(static_cast<std::int64_t>(i) * nc + c);
    history_.erase(static_cast<std::int64_t>(last) * nc + c);
  }
  spheres_[i] = spheres_[last];
  radius_[i] = radius_[last];
  mass_[i] = mass_[last];
  law_[i] = law_[last];
  histories_[i] = 0;
  spheres_.pop_back();
  histories_.pop_back();
  radius_.pop_back();
  mass_.pop_back();
  law_.pop_back();
}

void SoftCapsuleContacts::beforeStep(double dt) {
  const double t = world_.time();
  const int nc = capsuleCount();
  for (int c = 0; c < nc; ++c) {
    state_[c] = capsules_(c, t);
    readings_[c] = SoftContactReading();
    const double grow = state_[c].radius + maxRadius_;
    reach_[c] = Eigen::AlignedBox3d(state_[c].a.cwiseMin(state_[c].b).array() - grow,
                                    state_[c].a.cwiseMax(state_[c].b).array() + grow);
  }
  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    btRigidBody* body = spheres_[i];
    const Eigen::Vector3d x = toEigen(body->getCenterOfMassPosition());
    const double r = radius_[i];
    for (int c = 0; c < nc; ++c) {
      const CapsuleState& cap = state_[c];
      const std::int64_t key = static_cast<std::int64_t>(i) * nc + c;
      // Most spheres are far from every bar: a box test rejects them before the distance,
      // and the history map is only searched for a sphere that has entries in it.
      if (!reach_[c].contains(x)) {
        if (histories_[i] > 0) histories_[i] -= static_cast<int>(history_.erase(key));
        continue;
      }
      // Closest point of the segment to the sphere's centre.
      const Eigen::Vector3d ab = cap.b - cap.a;
      const double s = std::clamp((x - cap.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const Eigen::Vector3d q = cap.a + s * ab;
      const Eigen::Vector3d d = x - q;
      const double dist = d.norm();
      const double overlap = r + cap.radius - dist;
      if (overlap <= 0 || dist <= 0) {
        if (histories_[i] > 0) histories_[i] -= static_cast<int>(history_.erase(key));
        continue;
      }
      const Eigen::Vector3d n = d / dist;                    // from the capsule to the sphere
      const Eigen::Vector3d arm = -(r - 0.5 * overlap) * n;  // centre to contact point
      const Eigen::Vector3d w = toEigen(body->getAngularVelocity());
      const Eigen::Vector3d surface = cap.velocityAt(x + arm);
      ContactPoint contact;
      contact.normal = n;
      contact.overlap = overlap;
      contact.r_star = 1.0 / (1.0 / r + 1.0 / cap.radius);
      contact.m_star = mass_[i];  // the bar moves on its path, whatever the load
      // The sphere's surface velocity over the capsule's at the contact point.
      contact.velocity = toEigen(body->getLinearVelocity()) + w.cross(arm) - surface;
      contact.angular_velocity = w - cap.angular_velocity;
      const auto [entry, added] = history_.try_emplace(key);
      if (added) ++histories_[i];
      const ContactForce f = hertzMindlin(laws_[law_[i]], contact, entry->second, dt);
      const Eigen::Vector3d& force = f.force;
      const Eigen::Vector3d rolling = -arm.norm() * f.rolling_per_radius;
      const Eigen::Vector3d torque = arm.cross(f.tangential) + rolling;
      const double fn = f.normal;
      // The capsule's power on the sphere: the contact force at the capsule's surface velocity
      // and the rolling torque at its spin (the rest of F . v_sphere goes into the contact).
      const double dw = (force.dot(surface) + rolling.dot(cap.angular_velocity)) * dt;
      work_ += dw;
      grossWork_ += std::fabs(dw);
      body->applyCentralForce(toBullet(force));
      body->applyTorque(toBullet(torque));
      SoftContactReading& rd = readings_[c];
      rd.force -= force;
      rd.normal_force += fn;
      if (fn > 0) ++rd.contacts;
    }
  }
}

}  // namespace rm

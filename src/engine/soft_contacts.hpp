// Soft, explicit Hertz-Mindlin contacts between spheres and moving capsules (the mill's bars),
// in place of Bullet's rigid ones for those pairs.
//
// Why: Bullet's contacts are rigid and impulse-based; a contact's force is its impulse over dt,
// and an impact is resolved in one or two steps, so the peak force of an impact (and the
// stress of Eq. 1) grows as 1/dt and an impact's duration is one step whatever the materials.
// Here each sphere-capsule contact is the Hertz-Mindlin law of engine/contact_law.hpp (EDEM's
// default model, the paper's code, with the damping of Tsuji et al. 1992), with R* =
// (1/r_s + 1/r_c)^-1 from the sphere's and the capsule's radii and m* the sphere's mass (a bar
// moves on its path, whatever the load). The contact's geometry is exact (the distance from
// the sphere's centre to the capsule's segment) and found without Bullet's narrowphase: a box
// around each capsule rejects the spheres far from it.
// A formula A sphere meeting a bar at 2 m/s overlaps it by ~32 um for ~58 us (12 steps of
// 4.8 us, the bond's step at factor 0.4; 17 of the mill's 3.46 us); its peak contact stiffness
// (~9e4 N/m) is that of a bond, so the bond's stable step (bond_kernel.hpp) also holds for the
// contact.
//
// The forces are computed from the state at the start of each step, before the world's step
// (a pre-step hook, as the bond kernel's) and integrated with everything else. Each
// sphere added here is filtered from Bullet's collision with every capsule.
#pragma once

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include <Eigen/Dense>

#include "engine/body.hpp"
#include "engine/contact_law.hpp"
#include "engine/materials.hpp"

namespace rm {

class PhysicsWorld;

// A capsule's state at the start of a step: its segment, radius, and the rigid motion of its
// surface (angular velocity about a pivot, plus a translation velocity).
struct CapsuleState {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  // m
  double radius = 0;                                                         // m
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();                // rad/s
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();                           // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();                        // m/s
  Eigen::Vector3d velocityAt(const Eigen::Vector3d& p) const {
    return velocity + angular_velocity.cross(p - pivot);
  }
};

// One capsule's contacts in the last step.
struct SoftContactReading {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, on the capsule from the spheres
  double normal_force = 0;                          // N, sum of the normal components
  int contacts = 0;                                 // spheres touching it
};

class SoftCapsuleContacts {
 public:
  // `capsules(i, t)` gives capsule i's state at time t. The capsules' Bullet bodies (to be
  // filtered from the spheres) and materials are given here; the contact law is the
  // sphere material's pair with the capsule material in `interactions`.
  using CapsulePath = std::function<CapsuleState(int i, double t)>;
  SoftCapsuleContacts(PhysicsWorld& world, std::vector<Body*> capsuleBodies,
                      Material capsuleMaterial, CapsulePath capsules);
  ~SoftCapsuleContacts();
  SoftCapsuleContacts(const SoftCapsuleContacts&) = delete;
  SoftCapsuleContacts& operator=(const SoftCapsuleContacts&) = delete;

  // A sphere that meets the capsules through this law from now on.
  void addSphere(Body* sphere, double radius, Material material);
  // Stops computing a sphere's contacts (e.g. it left the world); it stays filtered.
  void removeSphere(Body* sphere);

  const std::vector<SoftContactReading>& readings() const { return readings_; }
  // J, the work the moving capsules have done on the spheres since construction: per contact
  // and step, (force on the sphere . the capsule's surface velocity at the contact point +
  // rolling torque . the capsule's angular velocity) dt, from the forces this law applied.
  // `gross` sums the magnitudes of those increments (the energy that flowed either way).
  double work() const { return work_; }
  double grossWork() const { return grossWork_; }
  int capsuleCount() const { return static_cast<int>(capsuleBodies_.size()); }

 private:
  void beforeStep(double dt);

  PhysicsWorld& world_;
  std::vector<Body*> capsuleBodies_;
  Material capsuleMaterial_;
  CapsulePath capsules_;
  int hook_ = -1;
  std::vector<Body*> spheres_;
  std::vector<double> radius_, mass_;
  std::vector<int> law_;        // index into laws_, per sphere
  std::vector<int> histories_;  // per sphere: its entries in history_ (most have none)
  double maxRadius_ = 0;        // m, of the spheres added
  std::vector<HertzMindlinLaw> laws_;
  std::vector<Material> lawMaterial_;
  // Tangential spring (and a plastic law's largest overlap) per (sphere index * capsules +
  // capsule) in contact.
  std::unordered_map<std::int64_t, ContactHistory> history_;
  std::vector<SoftContactReading> readings_;
  std::vector<CapsuleState> state_;
  // Per capsule, this step: the box of sphere centres that can touch it (its segment's box
  // grown by its radius and the largest sphere radius).
  std::vector<Eigen::AlignedBox3d> reach_;
  double work_ = 0, grossWork_ = 0;  // J
};

}  // namespace rm

// Penalty contacts on Bullet's collision detection: the Hertz-Mindlin law (contact_law.hpp)
// for every contact point Bullet's narrowphase reports, in the manner of Project Chrono's
// smooth-contact system. Bullet finds the pairs and their geometry (normal, overlap, points);
// this computes the forces; the world integrates the bodies (PhysicsWorld, ContactModel::Hertz).
//
// Per manifold point with an overlap (Bullet's distance < 0), between body A (the manifold's
// body 0) and body B:
//   - the law of the two bodies' materials (BodyInfo::material) and their pair in the table;
//   - R* from each body's radius of curvature at the point: a sphere's or a capsule's radius,
//     infinite for boxes, the trough and compounds (flat or concave walls, as EDEM's meshes);
//   - m* from the inverse masses (static and kinematic bodies: infinite mass);
//   - the relative velocity of the two surfaces at the point, the midpoint of Bullet's two
//     witness points;
//   - the tangential spring carried from the previous step while the same point stays in
//     contact: points are matched by the two bodies and the shape parts Bullet names
//     (compound child, clump sphere), so a contact that opens for one step starts anew;
//   - rolling friction only on bodies with a rolling radius (spheres: BodyInfo::rolling_radius);
//   - the backing of the two bodies (BodyInfo::backing_stiffness, in series when both have one;
//     0: rigid), which the law puts in series with the Hertz contact (contact_law.hpp).
// Forces act on dynamic bodies only (applyCentralForce, applyTorque, before the integration).
// Each point's force times dt is written into the point as Bullet's solver would write its
// impulses (m_appliedImpulse the normal part, m_lateralFrictionDir1 and
// m_appliedImpulseLateral1 the tangential part, lateral 2 zero), so ContactProbe, the energy
// audit's contact work and the shear cell's lid read these contacts as they read rigid ones.
//
// Threads: the points' forces are computed in parallel into one slot per point, then applied
// to the bodies and their springs stored in one serial pass in the manifolds' order, so the
// sums on every body, and so the results, are the same bits for any number of threads.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Dense>

#include "engine/contact_law.hpp"
#include "engine/materials.hpp"

class btCollisionObject;
class btDispatcher;
class btManifoldPoint;
class btPersistentManifold;

namespace rm {

class HertzContacts {
 public:
  explicit HertzContacts(const InteractionSpec& pairs);

  // The forces of every contact in `dispatcher`'s manifolds over the step dt (s) that starts
  // now, on `threads` workers.
  void apply(btDispatcher& dispatcher, double dt, int threads);

  // J: elastic energy of the contacts the last apply() saw (normal: 8/15 E* sqrt(R*) d^(5/2);
  // tangential: 1/2 S_t |xi|^2 with the spring after the step; a backing's F^2 / (2 k_b)).
  double storedEnergy() const { return stored_; }
  int contactCount() const { return static_cast<int>(points_.size()); }  // last apply()

 private:
  struct Key {
    const void* a;
    const void* b;
    std::int32_t parts[4];
    bool operator==(const Key& o) const;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  struct Point {
    btPersistentManifold* manifold;
    int index;  // in the manifold
    Key key;    // bodies in address order
    bool flip;  // the manifold's body 0 is the key's b: springs are stored negated
  };
  struct Result {
    Eigen::Vector3d force;               // N, on A at `at`
    Eigen::Vector3d tangential;          // N, its part in the tangent plane
    Eigen::Vector3d at;                  // m, the contact point
    Eigen::Vector3d torque_a, torque_b;  // N m, rolling torques
    ContactHistory history;              // the spring after the step (A's view), d_m, F_m
    double normal;                       // N, signed
    double energy;                       // J
  };

  void compute(const Point& p, double dt, Result& out) const;

  std::vector<HertzMindlinLaw> laws_;  // by InteractionSpec::slot
  std::vector<Point> points_;
  std::vector<Result> results_;
  std::unordered_map<Key, ContactHistory, KeyHash> springs_, next_;  // by contact
  double stored_ = 0;                                                // J
};

}  // namespace rm

// The Bullet adapter: owns a btDiscreteDynamicsWorld set up for millimetre spheres.
//
// This is the one place where Bullet's absolute thresholds (tuned for metre-sized bodies) are
// set for our scale, and the one place that turns our SI contact laws into Bullet's
// coefficients. Everything above this file works in SI units and never touches a threshold.
#pragma once

#include <deque>
#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "engine/body_tag.hpp"
#include "engine/materials.hpp"

namespace rm {

// Attached to every body (btCollisionObject user pointer).
struct BodyInfo {
  const InteractionSpec* interactions = nullptr;
  Material material = Material::Steel;
  BodyTag tag = kUntagged;
  int index = -1;               // ribbon id, bar number, ... within its tag (-1: none)
  double rolling_radius = 0.0;  // m: radius of the rolling sphere(s) of this body; 0 for steel
};

const BodyInfo& bodyInfo(const btCollisionObject* object);

struct SolverSpec {
  double time_step = 1e-4;  // s. Ribbons reach 4 m/s: 0.4 mm per step, under a quarter of a
                            // 1.8 mm sphere. At 2e-4 s sphere centres ended inside the bars.
  int iterations = 10;      // sequential-impulse iterations per step
  bool direct_clump_contacts = true;  // clump-trough and clump-bar contacts per sphere
                                      // (clump_collision.hpp) instead of Bullet's generic
                                      // compound algorithm; same contacts, 2-3x faster
  // m. 0: Bullet's dynamic-tree broadphase (btDbvtBroadphase). It fattens every proxy by a
  // fixed 5 cm (DBVT_BP_MARGIN, not settable), so every pair of mm spheres within 5 cm is
  // an overlapping pair: a 308-sphere bonded ribbon had all 47,000 pairs in the cache and
  // spent most of each step on empty manifolds. > 0: sweep-and-prune on exact AABBs
  // (btAxisSweep3) over the cube [-h, h]^3, for compact scenes (16-bit quantisation: 2h/65536
  // per level, 3 um for h = 0.1 m; at most 16384 bodies; bodies outside still work, slowly).
  double broadphase_half_extent = 0;
};

class PhysicsWorld {
 public:
  PhysicsWorld(const InteractionSpec& interactions, const SolverSpec& solver,
               const btVector3& gravity = btVector3(0, 0, -9.81));
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // A body that never moves.
  btRigidBody* addStatic(btCollisionShape* shape, const btTransform& pose, const BodyInfo& info);
  // A body moved by prescribed poses (setKinematicPose before each step). Contacts see the
  // velocity Bullet derives from consecutive poses, i.e. the true surface velocity.
  btRigidBody* addKinematic(btCollisionShape* shape, const btTransform& pose, const BodyInfo& info);
  // A free body. `principalInertia` is the diagonal inertia in the body frame, which must be
  // the principal frame with its origin at the centre of mass.
  btRigidBody* addDynamic(btCollisionShape* shape, double mass, const btVector3& principalInertia,
                          const btTransform& pose, const BodyInfo& info);
  void removeBody(btRigidBody* body);

  // Pose a kinematic body will have at the end of the next step.
  static void setKinematicPose(btRigidBody* body, const btTransform& pose);

  // Advances exactly one fixed step of timeStep() (no interpolation, no sub-stepping).
  void step();

  double timeStep() const { return solver_.time_step; }
  btDiscreteDynamicsWorld& bullet() { return *world_; }
  const btDiscreteDynamicsWorld& bullet() const { return *world_; }
  const InteractionSpec& interactions() const { return interactions_; }

 private:
  btRigidBody* add(btCollisionShape* shape, double mass, const btVector3& inertia,
                   const btTransform& pose, const BodyInfo& info, bool kinematic);

  InteractionSpec interactions_;
  SolverSpec solver_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> constraintSolver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::unique_ptr<btDefaultMotionState>> motionStates_;
  std::deque<BodyInfo> infos_;  // stable addresses: bodies point at them
};

}  // namespace rm

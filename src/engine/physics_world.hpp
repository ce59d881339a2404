// The Bullet adapter: owns a btDiscreteDynamicsWorld set up for millimetre spheres.
//
// This is the one place where Bullet's absolute thresholds (tuned for metre-sized bodies) are
// set for our scale, and the one place that turns our SI contact laws into Bullet's
// coefficients. Everything above this file works in SI units and never touches a threshold.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <unordered_set>
#include <utility>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <Eigen/Geometry>

#include "engine/body_tag.hpp"
#include "engine/materials.hpp"
#include "engine/solver_spec.hpp"

namespace rm {

class HertzContacts;

// Attached to every body (btCollisionObject user pointer).
struct BodyInfo {
  const InteractionSpec* interactions = nullptr;
  Material material = Material::Steel;
  BodyTag tag = kUntagged;
  int index = -1;               // ribbon id, bar number, ... within its tag (-1: none)
  double rolling_radius = 0.0;  // m: radius of the rolling sphere(s) of this body; 0 for steel
  // N/m, per contact: the stiffness of a massless backing behind this body's surface, in series
  // with each of its Hertz contacts (contact_law.hpp; the mill's sieve mesh, which gives under
  // load). 0: a rigid backing. ContactModel::Hertz only: Bullet's rigid contacts ignore it.
  double backing_stiffness = 0.0;
};

const BodyInfo& bodyInfo(const btCollisionObject* object);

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
  // Takes a body out of the simulation for good (no contacts, no integration) but keeps it,
  // so whoever holds it (a bond network, a ribbon) can still read its last state: a fragment
  // that left the mill. removeBody still deletes it.
  void freeze(btRigidBody* body);
  bool frozen(const btRigidBody* body) const { return frozen_.count(body) != 0; }

  // The same in SI and Eigen, for scenes (which never see Bullet's types): a pose is the body
  // frame in the world; Bullet takes its rotation as the pose's quaternion. A dynamic body
  // starts with the given centre-of-mass and angular velocities.
  btRigidBody* addStatic(btCollisionShape* shape, const Eigen::Isometry3d& pose,
                         const BodyInfo& info);
  btRigidBody* addKinematic(btCollisionShape* shape, const Eigen::Isometry3d& pose,
                            const BodyInfo& info);
  btRigidBody* addDynamic(btCollisionShape* shape, double mass,
                          const Eigen::Vector3d& principalInertia, const Eigen::Isometry3d& pose,
                          const BodyInfo& info,
                          const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(),
                          const Eigen::Vector3d& angularVelocity = Eigen::Vector3d::Zero());
  static void setKinematicPose(btRigidBody* body, const Eigen::Isometry3d& pose);

  // Shapes owned by the world (they live as long as it; bodies may share one), in m.
  btCollisionShape* sphereShape(double radius);
  // A cylinder with hemispherical caps, its axis along the body's y; `height` is the length
  // of the axis segment between the two caps' centres. Contacts with spheres are exact (a
  // segment plus a radius, no margin).
  btCollisionShape* capsuleShape(double radius, double height);
  // A box of half extents `half` whose edges are rounded by `margin` (Bullet's default margin,
  // 4 cm, would round a millimetre box away).
  btCollisionShape* boxShape(const Eigen::Vector3d& half, double margin);

  // Pose a kinematic body will have at the end of the next step.
  static void setKinematicPose(btRigidBody* body, const btTransform& pose);

  // Advances exactly one fixed step of timeStep() (no interpolation, no sub-stepping):
  // pre-step hooks (in the order added) -> the contact model's step -> post-step hooks.
  // Rigid: Bullet's stepSimulation. Hertz: kinematic velocities for the step -> Bullet's
  // collision detection at the start-of-step poses -> Hertz-Mindlin forces (HertzContacts) ->
  // symplectic Euler for the dynamic bodies -> kinematic bodies to their end-of-step poses.
  void step();

  // Hooks around each step, e.g. explicit bond forces applied before it. Forces and torques a
  // pre-step hook applies are integrated by Bullet in that step, before its contact solver
  // (btSequentialImpulseConstraintSolver turns each body's total force into an external
  // impulse the contact rows see) and are cleared after it. The returned id removes the hook.
  using StepHook = std::function<void(double dt)>;
  int addPreStepHook(StepHook hook);
  int addPostStepHook(StepHook hook);
  void removeHook(int id);

  // Whether Bullet tests two bodies for contact (default: yes). Off, the pair is filtered in
  // the broadphase (an overlap filter: it never enters the pair cache, no per-step cost);
  // turned on again, the pair enters the cache at once if the two AABBs overlap.
  void setPairCollides(const btCollisionObject* a, const btCollisionObject* b, bool collides);
  bool pairCollides(const btCollisionObject* a, const btCollisionObject* b) const;

  double time() const { return time_; }  // s, simulated time: steps taken * timeStep()
  double timeStep() const { return solver_.time_step; }
  ContactModel contactModel() const { return solver_.contact_model; }
  // Worker threads the world's loops use (SolverSpec::threads, 0 resolved to every core).
  int threads() const { return threads_; }
  // J, elastic energy held in the Hertz contacts (normal and tangential springs) in the state
  // the last step started from; 0 for rigid contacts.
  double contactEnergy() const { return contactEnergy_; }
  btDiscreteDynamicsWorld& bullet() { return *world_; }
  const btDiscreteDynamicsWorld& bullet() const { return *world_; }
  const InteractionSpec& interactions() const { return interactions_; }

 private:
  btRigidBody* add(btCollisionShape* shape, double mass, const btVector3& inertia,
                   const btTransform& pose, const BodyInfo& info, bool kinematic);
  void stepHertz(double dt);
  void updateAabbsWithSkin();
  void refreshBodyLists();

  // Bullet's default group/mask test, and no pair in `excluded`.
  struct PairFilter : btOverlapFilterCallback {
    using Key = std::pair<const void*, const void*>;  // smaller address first
    struct KeyHash {
      std::size_t operator()(const Key& k) const {
        const auto a = reinterpret_cast<std::uintptr_t>(k.first);
        const auto b = reinterpret_cast<std::uintptr_t>(k.second);
        return std::hash<std::uintptr_t>()(a * 0x9E3779B97F4A7C15ull ^ b);
      }
    };
    std::unordered_set<Key, KeyHash> excluded;
    static Key key(const void* a, const void* b) { return a < b ? Key(a, b) : Key(b, a); }
    bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override;
  };
  struct Hook {
    int id;
    StepHook fn;
  };

  InteractionSpec interactions_;
  SolverSpec solver_;
  double time_ = 0;
  int threads_ = 1;
  double contactEnergy_ = 0;  // J
  int nextHookId_ = 0;
  std::vector<Hook> preHooks_, postHooks_;
  PairFilter pairFilter_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> constraintSolver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;  // before bodies_: outlives them
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::unique_ptr<btDefaultMotionState>> motionStates_;
  std::unordered_set<const btRigidBody*> frozen_;
  std::unique_ptr<HertzContacts> hertz_;  // ContactModel::Hertz only
  // Hertz: the bodies the world integrates and those it moves on their paths, in the world's
  // order, rebuilt when a body is added, removed or frozen.
  std::vector<btRigidBody*> dynamic_, kinematic_;
  std::vector<btTransform> kinematicEnd_;  // this step's end pose of each kinematic body
  bool bodyListsStale_ = true;
  std::deque<BodyInfo> infos_;  // stable addresses: bodies point at them
};

}  // namespace rm

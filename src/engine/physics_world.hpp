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

#include <Eigen/Geometry>

#include "engine/body.hpp"
#include "engine/body_tag.hpp"
#include "engine/materials.hpp"
#include "engine/solver_spec.hpp"

// Bullet's types appear only in the private members below, as declarations: the public API is
// our handles (engine/body.hpp) and Eigen. The engine's own files reach Bullet through
// engine/bullet/world.hpp.
class btBroadphaseInterface;
class btCollisionDispatcher;
class btDefaultCollisionConfiguration;
class btDefaultMotionState;
class btDiscreteDynamicsWorld;
class btCollisionShape;
class btRigidBody;
class btSequentialImpulseConstraintSolver;
class btTransform;
class btVector3;

namespace rm {

class HertzContacts;

// Attached to every body (Bullet's user pointer).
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

const BodyInfo& bodyInfo(const Body* body);

class PhysicsWorld {
 public:
  PhysicsWorld(const InteractionSpec& interactions, const SolverSpec& solver,
               const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81));
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Bodies, in SI and Eigen: a pose is the body frame in the world; Bullet takes its rotation
  // as the pose's quaternion. The world owns every body; the handle stays valid until
  // removeBody or the world's end.
  // A body that never moves.
  Body* addStatic(Shape* shape, const Eigen::Isometry3d& pose, const BodyInfo& info);
  // A body moved by prescribed poses (setKinematicPose before each step). Contacts see the
  // velocity Bullet derives from consecutive poses, i.e. the true surface velocity.
  Body* addKinematic(Shape* shape, const Eigen::Isometry3d& pose, const BodyInfo& info);
  // A free body. `principalInertia` is the diagonal inertia in the body frame, which must be
  // the principal frame with its origin at the centre of mass. It starts with the given
  // centre-of-mass and angular velocities.
  Body* addDynamic(Shape* shape, double mass, const Eigen::Vector3d& principalInertia,
                   const Eigen::Isometry3d& pose, const BodyInfo& info,
                   const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(),
                   const Eigen::Vector3d& angularVelocity = Eigen::Vector3d::Zero());
  void removeBody(Body* body);
  // Takes a body out of the simulation for good (no contacts, no integration) but keeps it,
  // so whoever holds it (a bond network, a ribbon) can still read its last state: a fragment
  // that left the mill. removeBody still deletes it.
  void freeze(Body* body);
  bool frozen(const Body* body) const;
  // Pose a kinematic body will have at the end of the next step.
  static void setKinematicPose(Body* body, const Eigen::Isometry3d& pose);

  // Shapes owned by the world (they live as long as it; bodies may share one), in m.
  Shape* sphereShape(double radius);
  // A cylinder with hemispherical caps, its axis along the body's y; `height` is the length
  // of the axis segment between the two caps' centres. Contacts with spheres are exact (a
  // segment plus a radius, no margin).
  Shape* capsuleShape(double radius, double height);
  // A box of half extents `half` whose edges are rounded by `margin` (Bullet's default margin,
  // 4 cm, would round a millimetre box away).
  Shape* boxShape(const Eigen::Vector3d& half, double margin);
  // The infinite plane n.x = offset (n a unit normal), solid below. Its AABB overlaps every
  // body: for benchmarks and tests, not for scenes.
  Shape* planeShape(const Eigen::Vector3d& normal, double offset);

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
  void setPairCollides(const Body* a, const Body* b, bool collides);
  bool pairCollides(const Body* a, const Body* b) const;
  // The contact points between two bodies that the last step's collision detection kept:
  // where they touch or nearly do (within the contact-breaking distance, physics_world.cpp),
  // whether or not a force acts there. 0: the pair is apart, or filtered (setPairCollides).
  int contactPoints(const Body* a, const Body* b) const;

  double time() const { return time_; }  // s, simulated time: steps taken * timeStep()
  double timeStep() const { return solver_.time_step; }
  ContactModel contactModel() const { return solver_.contact_model; }
  // Worker threads the world's loops use (SolverSpec::threads, 0 resolved to every core).
  int threads() const { return threads_; }
  // J, elastic energy held in the Hertz contacts (normal and tangential springs) in the state
  // the last step started from; 0 for rigid contacts.
  double contactEnergy() const { return contactEnergy_; }
  const InteractionSpec& interactions() const { return interactions_; }

 private:
  Body* add(btCollisionShape* shape, double mass, const btVector3& inertia, const btTransform& pose,
            const BodyInfo& info, bool kinematic);
  void stepHertz(double dt);
  void updateAabbsWithSkin();
  void refreshBodyLists();

  // Bullet's default group/mask test, and no pair excluded by setPairCollides.
  struct PairFilter;
  friend struct BulletAccess;  // engine/bullet/world.hpp
  struct Hook {
    int id;
    StepHook fn;
  };

  InteractionSpec interactions_;
  SolverSpec solver_;
  double time_ = 0;
  long long steps_ = 0;  // steps taken (the series' reorthonormalisation, .cpp)
  int threads_ = 1;
  double contactEnergy_ = 0;  // J
  int nextHookId_ = 0;
  std::vector<Hook> preHooks_, postHooks_;
  std::unique_ptr<PairFilter> pairFilter_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> constraintSolver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;  // before bodies_: outlives them
  std::vector<std::unique_ptr<Body>> bodies_;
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

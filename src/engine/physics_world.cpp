#include "engine/physics_world.hpp"

#include "engine/bullet/clump_collision.hpp"
#include "engine/bullet/convert.hpp"
#include "engine/bullet/hertz_contacts.hpp"
#include "engine/bullet/trough_shape.hpp"
#include "engine/bullet/world.hpp"

#include <algorithm>

#include <omp.h>
#include <stdexcept>

namespace rm {
namespace {

const ContactPairSpec& pairOf(const btCollisionObject* a, const btCollisionObject* b) {
  const BodyInfo& ia = bodyInfo(a);
  const BodyInfo& ib = bodyInfo(b);
  return ia.interactions->pair(ia.material, ib.material);
}

// Bullet's default rules multiply per-body coefficients (restitution e_a*e_b, friction
// mu_a*mu_b). The paper gives values per material pair (Table 3), so the pair table decides.
btScalar combinedRestitution(const btCollisionObject* a, const btCollisionObject* b) {
  return pairOf(a, b).restitution;
}
btScalar combinedFriction(const btCollisionObject* a, const btCollisionObject* b) {
  return pairOf(a, b).sliding_friction;
}
// Bullet limits the rolling-resistance torque to (coefficient * normal impulse), so its
// coefficient is a length. EDEM's model is torque = mu_r * R * F_n with R the distance from the
// contact to the centre of the rolling sphere; so Bullet's value is mu_r * R. For a contact
// between two spheres we take the smaller radius.
btScalar combinedRollingFriction(const btCollisionObject* a, const btCollisionObject* b) {
  const double ra = bodyInfo(a).rolling_radius;
  const double rb = bodyInfo(b).rolling_radius;
  double r = std::max(ra, rb);
  if (ra > 0 && rb > 0) r = std::min(ra, rb);
  return pairOf(a, b).rolling_friction * r;
}
btScalar noSpinningFriction(const btCollisionObject*, const btCollisionObject*) {
  return 0;
}

// Bullet's near callback with the test its sphere-sphere algorithm ends on made first. A
// ribbon's spheres each have four diagonal neighbours whose boxes overlap but which never
// touch while their bonds hold, and Bullet dispatches every such pair every step: the pair
// test, two object wrappers, a manifold result and a virtual call, to find len > r0 + r1 and
// refresh an empty manifold, which does nothing. That chain was a sixth of the bonded mill's
// step. Here a pair of spheres with an algorithm already made, farther apart than r0 + r1
// (computed as btSphereSphereCollisionAlgorithm computes it, so the same comparison to the
// bit), whose manifold holds no point, is skipped; every other pair goes to Bullet's callback.
// The result is the same: Bullet's algorithm would have returned at that test having changed
// nothing (btManifoldResult::refreshContactPoints returns at once on an empty manifold).
void nearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                  const btDispatcherInfo& info) {
  if (pair.m_algorithm != nullptr) {
    const auto* o0 = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
    const auto* o1 = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
    const btCollisionShape* s0 = o0->getCollisionShape();
    const btCollisionShape* s1 = o1->getCollisionShape();
    if (s0->getShapeType() == SPHERE_SHAPE_PROXYTYPE &&
        s1->getShapeType() == SPHERE_SHAPE_PROXYTYPE) {
      const btVector3 diff =
          o0->getWorldTransform().getOrigin() - o1->getWorldTransform().getOrigin();
      const btScalar len = diff.length();
      const btScalar reach = static_cast<const btSphereShape*>(s0)->getRadius() +
                             static_cast<const btSphereShape*>(s1)->getRadius();
      if (len > reach) {
        // One array per thread, reused: the dispatch is serial today, but nothing here
        // should depend on it.
        thread_local btManifoldArray manifolds;
        manifolds.resize(0);
        pair.m_algorithm->getAllContactManifolds(manifolds);
        bool empty = true;
        for (int i = 0; i < manifolds.size(); ++i)
          empty = empty && manifolds[i]->getNumContacts() == 0;
        if (empty) return;
      }
    }
  }
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

// Bullet's absolute thresholds, set for bodies of 0.45-0.9 mm in metre units. Each default is
// meant for bodies of 0.1-10 m; the effects measured at our scale are listed in docs/numerics.md
// ("Numerics: Bullet at millimetre scale") and re-measured by tests/test_contact_laws.cpp.
void tuneForMillimetreBodies(btDiscreteDynamicsWorld& world) {
  // Contact breaking/processing distance, and the AABB padding of every body. The default
  // 0.02 m creates speculative contacts ~25 um before touching; the solver then removes the
  // approach speed over that gap, the sphere arrives at ~0.01 m/s, below the restitution
  // threshold, and no bounce happens at dt <= 1e-5. Scaled by 1/1000 (relative to each shape's
  // size, CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD), contacts start at touching, and the
  // restitution law sees the true approach speed.
  gContactBreakingThreshold = 2e-5;

  btContactSolverInfo& info = world.getSolverInfo();
  // Always use split impulse for penetration recovery (threshold 0 instead of -0.04 m, which
  // no mm-scale overlap ever reaches). Baumgarte correction adds erp*depth/dt of velocity: it
  // made e = 0.44 of a set 0.40, and a sphere struck by a kinematic bar (which is placed at its
  // end-of-step pose, inside the sphere) left at 1.5x the bar speed instead of (1+e)x.
  info.m_splitImpulse = 1;
  info.m_splitImpulsePenetrationThreshold = 0;
  // Approach speeds below this get no restitution (default 0.2 m/s, a sizeable fraction of
  // our bar speeds). 0.2 mm/s keeps resting contacts quiet without touching real impacts.
  info.m_restitutionVelocityThreshold = 2e-4;
  // CCD is not enabled (motion per step is under a sphere radius at our time step; tested);
  // if it is, its allowed penetration must be mm-scale too, not the default 40 mm.
  world.getDispatchInfo().m_allowedCcdPenetration = 4e-5;
}

// Bullet's btTransformUtil::integrateTransform, with its sin(h)/|w| and cos(h) (h = |w| dt/2,
// half the rotation angle) from their Taylor series: the first omitted terms, h^8/9! and
// h^10/10!, are under 1e-17 for h < 0.02.
//
// The turn is applied to the basis as a matrix, R' = Q(t) R, Q(t) the rotation of the unit
// quaternion t = (w sin(h)/|w|, cos(h)). Bullet's way, R -> quaternion -> t q, normalised ->
// matrix, costs two square roots and three divisions a body and step (15 % of a bend-test
// step, measured); the product costs 27 multiplications. Q(t) is orthonormal to rounding,
// but the product's rounding is not a random walk when the turn repeats (a
// steady spin rounds the same way every step): R^T R - I then grows linearly, by 1e-16 a step
// (measured: 1e-10 after 10^6 steps). Every kReorthonormalise-th step (`reorthonormalise`)
// the basis goes once through Bullet's way, which makes it orthonormal to rounding again, so
// the error stays below 3e-14 (test_integration spins a sphere for 10^6 steps).
constexpr long long kReorthonormalise = 256;

void integrateBySeries(btRigidBody* body, double dt, bool reorthonormalise) {
  const btTransform& now = body->getWorldTransform();
  const btVector3& v = body->getLinearVelocity();
  const btVector3& w = body->getAngularVelocity();
  const double h2 = 0.25 * w.length2() * dt * dt;
  btTransform next;
  if (h2 > 0.02 * 0.02) {
    btTransformUtil::integrateTransform(now, v, w, dt, next);
    body->proceedToTransform(next);
    return;
  }
  next.setOrigin(now.getOrigin() + v * dt);
  const double sinc = 0.5 * dt * (1 - h2 / 6 * (1 - h2 / 20 * (1 - h2 / 42)));
  const double c = 1 - h2 / 2 * (1 - h2 / 12 * (1 - h2 / 30 * (1 - h2 / 56)));
  const double x = w.x() * sinc, y = w.y() * sinc, z = w.z() * sinc;
  // Q(t) = I + 2 c [u]x + 2 [u]x^2, u = (x, y, z), for |t| = 1. The series' rounding leaves |t|
  // off 1 by ~1e-16 at most (dividing by |t|^2, as btMatrix3x3::setRotation does, changed no bit
  // of the million-step test below); what drift that and the product leave, the periodic
  // reorthonormalisation removes.
  const double xs = 2 * x, ys = 2 * y, zs = 2 * z;
  const double cx = c * xs, cy = c * ys, cz = c * zs;
  const double xx = x * xs, xy = x * ys, xz = x * zs, yy = y * ys, yz = y * zs, zz = z * zs;
  const btMatrix3x3 turn(1 - (yy + zz), xy - cz, xz + cy,  //
                         xy + cz, 1 - (xx + zz), yz - cx,  //
                         xz - cy, yz + cx, 1 - (xx + yy));
  next.setBasis(turn * now.getBasis());
  if (reorthonormalise) {
    btQuaternion q;
    next.getBasis().getRotation(q);
    next.setRotation(q.normalized());
  }
  const btVector3& inv = body->getInvInertiaDiagLocal();
  if (inv.x() != inv.y() || inv.y() != inv.z()) {
    body->proceedToTransform(next);
    return;
  }
  // proceedToTransform without its inertia update (R diag(s) R^T = s I for any rotation R).
  body->setInterpolationWorldTransform(next);
  body->setInterpolationLinearVelocity(v);
  body->setInterpolationAngularVelocity(w);
  body->setWorldTransform(next);
}

// Bullet's world, with the one-step-ahead pose prediction optional (SolverSpec::swept_aabbs)
// and the orientation update by series optional (SolverSpec::series_integration).
class DynamicsWorld : public btDiscreteDynamicsWorld {
 public:
  DynamicsWorld(btDispatcher* d, btBroadphaseInterface* b, btConstraintSolver* s,
                btCollisionConfiguration* c, bool predict, bool series, const long long& steps)
      : btDiscreteDynamicsWorld(d, b, s, c), predict_(predict), series_(series), steps_(steps) {}

 protected:
  void predictUnconstraintMotion(btScalar timeStep) override {
    if (predict_) {
      btDiscreteDynamicsWorld::predictUnconstraintMotion(timeStep);
      return;
    }
    // What the base does except predicting the pose (its damping; velocities are integrated
    // in the constraint solver). The interpolation pose stays the current one, which
    // integrateTransforms sets after each step. Undamped bodies (all of ours) are skipped:
    // their damping factors are pow(1, dt) = 1 exactly, two pow calls per body and step (no
    // body here uses Bullet's additional damping).
    for (int i = 0; i < m_nonStaticRigidBodies.size(); i++) {
      btRigidBody* body = m_nonStaticRigidBodies[i];
      if (body->isStaticOrKinematicObject()) continue;
      if (body->getLinearDamping() == 0 && body->getAngularDamping() == 0) continue;
      body->applyDamping(timeStep);
    }
  }

  void integrateTransforms(btScalar timeStep) override {
    // The base's loop is this one with Bullet's update per body; CCD (which needs the base)
    // is never enabled with the series (m_useContinuous is off without swept AABBs).
    if (!series_ || getDispatchInfo().m_useContinuous) {
      btDiscreteDynamicsWorld::integrateTransforms(timeStep);
      return;
    }
    for (int i = 0; i < m_nonStaticRigidBodies.size(); i++) {
      btRigidBody* body = m_nonStaticRigidBodies[i];
      body->setHitFraction(1);
      if (body->isActive() && !body->isStaticOrKinematicObject()) {
        integrateBySeries(body, timeStep, steps_ % kReorthonormalise == 0);
      }
    }
  }

 private:
  bool predict_;
  bool series_;
  const long long& steps_;  // PhysicsWorld's steps taken before this one
};

}  // namespace

struct PhysicsWorld::PairFilter : btOverlapFilterCallback {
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

bool PhysicsWorld::PairFilter::needBroadphaseCollision(btBroadphaseProxy* p0,
                                                       btBroadphaseProxy* p1) const {
  const bool groups = (p0->m_collisionFilterGroup & p1->m_collisionFilterMask) != 0 &&
                      (p1->m_collisionFilterGroup & p0->m_collisionFilterMask) != 0;
  if (!groups) return false;
  return excluded.empty() || !excluded.contains(key(p0->m_clientObject, p1->m_clientObject));
}

const BodyInfo& bodyInfo(const Body* body) {
  return bodyInfo(static_cast<const btCollisionObject*>(body));
}

PhysicsWorld::PhysicsWorld(const InteractionSpec& interactions, const SolverSpec& solver,
                           const Eigen::Vector3d& gravity)
    : interactions_(interactions), solver_(solver), pairFilter_(std::make_unique<PairFilter>()) {
  if (!(solver.time_step > 0)) throw std::invalid_argument("time step must be positive");
  if (solver.threads < 0) throw std::invalid_argument("threads must be >= 0 (0: every core)");
  // A plastic contact is a penalty law: Bullet's rigid impulses have no overlap to yield.
  for (Material a : {Material::Ribbon, Material::Steel}) {
    for (Material b : {Material::Ribbon, Material::Steel}) {
      if (interactions.pair(a, b).yield_pressure > 0 &&
          solver.contact_model != ContactModel::Hertz) {
        throw std::invalid_argument(std::string("contact.") + materialName(a) + "_" +
                                    materialName(b) +
                                    ".yield_pressure needs contact.model hertz (rigid contacts "
                                    "have no overlap to yield; 0 is elastic)");
      }
    }
  }
  // 0: OpenMP's default team, every core unless OMP_NUM_THREADS says otherwise (the campaign
  // and the chain share the cores among the runs they start at once that way).
  threads_ = solver.threads > 0 ? solver.threads : std::max(1, omp_get_max_threads());
  configuration_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(configuration_.get());
  dispatcher_->setNearCallback(&nearCallback);
  registerTroughAlgorithms(*dispatcher_);
  if (solver.direct_clump_contacts) registerClumpAlgorithms(*dispatcher_, *configuration_);
  if (solver.broadphase_half_extent > 0) {
    const double h = solver.broadphase_half_extent;
    // No ray-cast accelerator (a dynamic tree Bullet would otherwise update on every AABB
    // change, 2-3 % of a bonded step): nothing here casts rays.
    broadphase_ = std::make_unique<btAxisSweep3>(btVector3(-h, -h, -h), btVector3(h, h, h), 16384,
                                                 nullptr, true);
  } else {
    broadphase_ = std::make_unique<btDbvtBroadphase>();
  }
  constraintSolver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  world_ = std::make_unique<DynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                           constraintSolver_.get(), configuration_.get(),
                                           solver.swept_aabbs, solver.series_integration, steps_);
  // Without the prediction the swept AABB would be the current one twice.
  if (!solver.swept_aabbs) world_->getDispatchInfo().m_useContinuous = false;
  broadphase_->getOverlappingPairCache()->setOverlapFilterCallback(pairFilter_.get());
  world_->setGravity(toBullet(gravity));
  world_->getSolverInfo().m_numIterations = solver.iterations;
  tuneForMillimetreBodies(*world_);
  // Process-wide hooks (Bullet has no per-world ones); they are stateless and look up the pair
  // table through each body's BodyInfo, so concurrent worlds are unaffected by each other.
  gCalculateCombinedRestitutionCallback = &combinedRestitution;
  gCalculateCombinedFrictionCallback = &combinedFriction;
  gCalculateCombinedRollingFrictionCallback = &combinedRollingFriction;
  gCalculateCombinedSpinningFrictionCallback = &noSpinningFriction;
  if (solver.contact_model == ContactModel::Hertz) {
    hertz_ = std::make_unique<HertzContacts>(interactions_);
    // No swept AABBs: nothing predicts poses here, and no CCD.
    world_->getDispatchInfo().m_useContinuous = false;
  }
}

PhysicsWorld::~PhysicsWorld() {
  for (auto& body : bodies_) {
    if (body) world_->removeRigidBody(body.get());
  }
}

Body* PhysicsWorld::add(btCollisionShape* shape, double mass, const btVector3& inertia,
                        const btTransform& pose, const BodyInfo& info, bool kinematic) {
  infos_.push_back(info);
  infos_.back().interactions = &interactions_;
  // Only kinematic bodies get a motion state (it is how their poses are prescribed). Dynamic
  // bodies are read through getWorldTransform(): with a variable step Bullet's motion states
  // are extrapolated by one step, which is not the simulated state.
  std::unique_ptr<btDefaultMotionState> motion;
  if (kinematic) motion = std::make_unique<btDefaultMotionState>(pose);
  btRigidBody::btRigidBodyConstructionInfo ci(mass, motion.get(), shape, inertia);
  ci.m_startWorldTransform = pose;
  // The per-body coefficients are unused (the pair table decides) but Bullet only adds
  // rolling-friction rows when a body's own coefficient is non-zero.
  ci.m_rollingFriction = 1.0;
  auto body = std::make_unique<Body>(ci);
  body->setUserPointer(&infos_.back());
  // Sleeping thresholds are absolute speeds (0.8 m/s default): a sphere sliding at 0.5 m/s
  // was put to sleep and stopped dead. Nothing in our scenes may sleep.
  body->setActivationState(DISABLE_DEACTIVATION);
  // With isotropic inertia (a sphere) the gyroscopic torque w x (I w) is zero: Bullet's
  // implicit gyroscopic update (on by default) only costs time there.
  if (inertia.x() == inertia.y() && inertia.y() == inertia.z()) {
    body->setFlags(body->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  }
  // Flagged before it enters the world, so the broadphase files it with the static objects
  // (static-kinematic pairs are never tested).
  if (kinematic) {
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  }
  Body* raw = body.get();
  world_->addRigidBody(raw);
  bodyListsStale_ = true;
  bodies_.push_back(std::move(body));
  if (motion) motionStates_.push_back(std::move(motion));
  return raw;
}

// The Bullet-typed calls (engine/bullet/world.hpp), through the world's private parts.
struct BulletAccess {
  static Body* add(PhysicsWorld& world, btCollisionShape* shape, double mass,
                   const btVector3& inertia, const btTransform& pose, const BodyInfo& info,
                   bool kinematic) {
    return world.add(shape, mass, inertia, pose, info, kinematic);
  }
  static btDiscreteDynamicsWorld& bullet(const PhysicsWorld& world) { return *world.world_; }
};

btDiscreteDynamicsWorld& bulletWorld(PhysicsWorld& world) {
  return BulletAccess::bullet(world);
}
const btDiscreteDynamicsWorld& bulletWorld(const PhysicsWorld& world) {
  return BulletAccess::bullet(world);
}

Body* addStatic(PhysicsWorld& world, btCollisionShape* shape, const btTransform& pose,
                const BodyInfo& info) {
  return BulletAccess::add(world, shape, 0.0, btVector3(0, 0, 0), pose, info, false);
}

Body* addKinematic(PhysicsWorld& world, btCollisionShape* shape, const btTransform& pose,
                   const BodyInfo& info) {
  return BulletAccess::add(world, shape, 0.0, btVector3(0, 0, 0), pose, info, true);
}

Body* addDynamic(PhysicsWorld& world, btCollisionShape* shape, double mass,
                 const btVector3& principalInertia, const btTransform& pose, const BodyInfo& info) {
  if (!(mass > 0)) throw std::invalid_argument("dynamic body needs a positive mass");
  return BulletAccess::add(world, shape, mass, principalInertia, pose, info, false);
}

void setKinematicPose(Body* body, const btTransform& pose) {
  body->getMotionState()->setWorldTransform(pose);
}

namespace {
// The rotation as Bullet builds it from a quaternion (btTransform::setRotation), the form the
// scenes' poses always took.
btTransform bulletPose(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  btTransform t;
  t.setOrigin(toBullet(Eigen::Vector3d(pose.translation())));
  t.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
  return t;
}
}  // namespace

Body* PhysicsWorld::addStatic(Shape* shape, const Eigen::Isometry3d& pose, const BodyInfo& info) {
  return rm::addStatic(*this, bulletShape(shape), bulletPose(pose), info);
}

Body* PhysicsWorld::addKinematic(Shape* shape, const Eigen::Isometry3d& pose,
                                 const BodyInfo& info) {
  return rm::addKinematic(*this, bulletShape(shape), bulletPose(pose), info);
}

Body* PhysicsWorld::addDynamic(Shape* shape, double mass, const Eigen::Vector3d& principalInertia,
                               const Eigen::Isometry3d& pose, const BodyInfo& info,
                               const Eigen::Vector3d& velocity,
                               const Eigen::Vector3d& angularVelocity) {
  Body* body = rm::addDynamic(*this, bulletShape(shape), mass, toBullet(principalInertia),
                              bulletPose(pose), info);
  body->setLinearVelocity(toBullet(velocity));
  body->setAngularVelocity(toBullet(angularVelocity));
  return body;
}

void PhysicsWorld::setKinematicPose(Body* body, const Eigen::Isometry3d& pose) {
  rm::setKinematicPose(body, bulletPose(pose));
}

Shape* PhysicsWorld::sphereShape(double radius) {
  shapes_.push_back(std::make_unique<btSphereShape>(radius));
  return shapeHandle(shapes_.back().get());
}

Shape* PhysicsWorld::capsuleShape(double radius, double height) {
  shapes_.push_back(std::make_unique<btCapsuleShape>(radius, height));
  return shapeHandle(shapes_.back().get());
}

Shape* PhysicsWorld::boxShape(const Eigen::Vector3d& half, double margin) {
  auto box = std::make_unique<btBoxShape>(toBullet(half));
  box->setMargin(margin);
  shapes_.push_back(std::move(box));
  return shapeHandle(shapes_.back().get());
}

Shape* PhysicsWorld::planeShape(const Eigen::Vector3d& normal, double offset) {
  shapes_.push_back(std::make_unique<btStaticPlaneShape>(toBullet(normal), offset));
  return shapeHandle(shapes_.back().get());
}

bool PhysicsWorld::frozen(const Body* body) const {
  return frozen_.count(body) != 0;
}

void PhysicsWorld::freeze(Body* body) {
  if (frozen_.count(body) != 0) return;
  world_->removeRigidBody(body);
  frozen_.insert(body);
  bodyListsStale_ = true;
}

void PhysicsWorld::removeBody(Body* body) {
  auto it = std::find_if(bodies_.begin(), bodies_.end(),
                         [body](const auto& b) { return b.get() == body; });
  if (it == bodies_.end()) throw std::logic_error("removeBody: not a body of this world");
  if (frozen_.erase(body) == 0) world_->removeRigidBody(body);
  bodyListsStale_ = true;
  if (!pairFilter_->excluded.empty()) {
    std::erase_if(pairFilter_->excluded,
                  [body](const PairFilter::Key& k) { return k.first == body || k.second == body; });
  }
  btMotionState* motion = body->getMotionState();
  bodies_.erase(it);
  if (motion != nullptr) {
    std::erase_if(motionStates_, [motion](const auto& m) { return m.get() == motion; });
  }
}

void PhysicsWorld::step() {
  for (const Hook& h : preHooks_) h.fn(solver_.time_step);
  if (hertz_) {
    stepHertz(solver_.time_step);
  } else {
    // maxSubSteps = 0: exactly one step of time_step, and bodies' world transforms are the
    // simulated state (no interpolated motion states).
    world_->stepSimulation(solver_.time_step, 0);
  }
  time_ += solver_.time_step;
  ++steps_;
  for (const Hook& h : postHooks_) h.fn(solver_.time_step);
}

void PhysicsWorld::refreshBodyLists() {
  dynamic_.clear();
  kinematic_.clear();
  const btCollisionObjectArray& objects = world_->getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    btRigidBody* body = btRigidBody::upcast(objects[i]);
    if (body == nullptr) continue;
    if (body->isKinematicObject()) {
      kinematic_.push_back(body);
    } else if (!body->isStaticObject()) {
      dynamic_.push_back(body);
    }
  }
  bodyListsStale_ = false;
}

void PhysicsWorld::stepHertz(double dt) {
  // Bullet's constraints need its solver, which this model does not run.
  if (world_->getNumConstraints() > 0) {
    throw std::logic_error(
        "the Hertz contact model does not solve Bullet constraints: constraint bonds "
        "(bond.backend: constraint) need contact.model: rigid");
  }
  if (bodyListsStale_) refreshBodyLists();
  const int nk = static_cast<int>(kinematic_.size());
  const int nd = static_cast<int>(dynamic_.size());

  // 1. Each kinematic body's velocity over the step, from its pose now to the one set for the
  //    step's end (setKinematicPose): the surface velocity its contacts see this step.
  std::vector<btTransform>& end = kinematicEnd_;
  end.resize(nk);
  for (int i = 0; i < nk; ++i) {
    btRigidBody* body = kinematic_[i];
    body->getMotionState()->getWorldTransform(end[i]);
    btVector3 v, w;
    btTransformUtil::calculateVelocity(body->getWorldTransform(), end[i], dt, v, w);
    body->setLinearVelocity(v);
    body->setAngularVelocity(w);
  }

  // 2. Bullet's collision detection (AABBs, broadphase, narrowphase) at the start-of-step
  //    poses, and 3. the Hertz-Mindlin forces of its contacts, with whatever the pre-step
  //    hooks applied (bonds, bar contacts) already on the bodies.
  if (solver_.aabb_skin > 0) {
    updateAabbsWithSkin();
  } else {
    world_->updateAabbs();
  }
  world_->computeOverlappingPairs();
  dispatcher_->dispatchAllCollisionPairs(broadphase_->getOverlappingPairCache(),
                                         world_->getDispatchInfo(), dispatcher_.get());
  hertz_->apply(*dispatcher_, dt, threads_);
  contactEnergy_ = hertz_->storedEnergy();

  // 4. Symplectic Euler: v += (F/m + g) dt, w += I^-1 T dt, then the pose from the new
  //    velocities (integrateBySeries, or Bullet's exponential map). Bullet's linear and angular
  //    factors hold as in its solver (a body's applied forces already carry them). No
  //    gyroscopic term: every dynamic body here is a sphere (isotropic inertia) except the
  //    shear cell's lid, which cannot rotate (angular factor 0).
  const bool series = solver_.series_integration;
  const bool reorthonormalise = steps_ % kReorthonormalise == 0;
  // On the calling thread, whatever threads_ says. The loop is cheap per body (~40 ns) but
  // writes most of each btRigidBody (~0.6 kB); split over two threads, the bodies' cache lines
  // then sit modified in the other core, and every serial pass of the next step (AABBs,
  // narrowphase, contact and bond forces) fetches them from there. Measured on the bonded mill
  // (8 ribbons, 2 threads): the threaded loop took 0.83-0.96 ms a step against 0.67 ms on the
  // calling thread, the narrowphase's needsCollision alone 3x slower.
  for (int i = 0; i < nd; ++i) {
    btRigidBody* body = dynamic_[i];
    if (body->getLinearDamping() != 0 || body->getAngularDamping() != 0) body->applyDamping(dt);
    const btVector3 v = body->getLinearVelocity() +
                        body->getTotalForce() * (body->getInvMass() * dt) +
                        body->getLinearFactor() * body->getGravity() * dt;
    const btVector3 w =
        body->getAngularVelocity() + body->getInvInertiaTensorWorld() * body->getTotalTorque() * dt;
    body->setLinearVelocity(v);
    body->setAngularVelocity(w);
    if (series) {
      integrateBySeries(body, dt, reorthonormalise);
    } else {
      btTransform next;
      btTransformUtil::integrateTransform(body->getWorldTransform(), v, w, dt, next);
      body->proceedToTransform(next);
    }
    body->clearForces();
  }

  // 5. Kinematic bodies to their end-of-step poses.
  for (int i = 0; i < nk; ++i) {
    btRigidBody* body = kinematic_[i];
    body->setWorldTransform(end[i]);
    body->setInterpolationWorldTransform(end[i]);
    body->setInterpolationLinearVelocity(body->getLinearVelocity());
    body->setInterpolationAngularVelocity(body->getAngularVelocity());
  }
}

void PhysicsWorld::updateAabbsWithSkin() {
  // A body's exact box, padded by the contact threshold as Bullet pads it; the broadphase keeps
  // the box it was last given (the proxy's m_aabbMin/Max), so a body whose exact box is still
  // inside it needs nothing. Every pair whose exact boxes overlap then overlaps in the
  // broadphase, so no contact is missed.
  const btVector3 pad(gContactBreakingThreshold, gContactBreakingThreshold,
                      gContactBreakingThreshold);
  const btScalar s = solver_.aabb_skin;
  const btVector3 skin(s, s, s);
  const btCollisionObjectArray& objects = world_->getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    btCollisionObject* o = objects[i];
    btBroadphaseProxy* proxy = o->getBroadphaseHandle();
    btVector3 lo, hi;
    o->getCollisionShape()->getAabb(o->getWorldTransform(), lo, hi);
    lo -= pad;
    hi += pad;
    const btVector3& plo = proxy->m_aabbMin;
    const btVector3& phi = proxy->m_aabbMax;
    if (lo.x() >= plo.x() && lo.y() >= plo.y() && lo.z() >= plo.z() && hi.x() <= phi.x() &&
        hi.y() <= phi.y() && hi.z() <= phi.z()) {
      continue;
    }
    broadphase_->setAabb(proxy, lo - skin, hi + skin, dispatcher_.get());
  }
}

int PhysicsWorld::addPreStepHook(StepHook hook) {
  preHooks_.push_back({nextHookId_, std::move(hook)});
  return nextHookId_++;
}

int PhysicsWorld::addPostStepHook(StepHook hook) {
  postHooks_.push_back({nextHookId_, std::move(hook)});
  return nextHookId_++;
}

void PhysicsWorld::removeHook(int id) {
  std::erase_if(preHooks_, [id](const Hook& h) { return h.id == id; });
  std::erase_if(postHooks_, [id](const Hook& h) { return h.id == id; });
}

void PhysicsWorld::setPairCollides(const Body* a, const Body* b, bool collides) {
  const PairFilter::Key k = PairFilter::key(static_cast<const btCollisionObject*>(a),
                                            static_cast<const btCollisionObject*>(b));
  btBroadphaseProxy* pa = const_cast<Body*>(a)->getBroadphaseHandle();
  btBroadphaseProxy* pb = const_cast<Body*>(b)->getBroadphaseHandle();
  btOverlappingPairCache* cache = broadphase_->getOverlappingPairCache();
  if (!collides) {
    if (!pairFilter_->excluded.insert(k).second) return;
    // The broadphase only offers a pair when its AABBs start to overlap; one already in the
    // cache (bodies created touching) is removed here, with its contact manifold.
    if (pa != nullptr && pb != nullptr) cache->removeOverlappingPair(pa, pb, dispatcher_.get());
    return;
  }
  if (pairFilter_->excluded.erase(k) == 0) return;
  // Nor does it offer again a pair that already overlaps: add it now if the AABBs overlap
  // (the broadphase removes it as usual once they separate).
  if (pa != nullptr && pb != nullptr &&
      TestAabbAgainstAabb2(pa->m_aabbMin, pa->m_aabbMax, pb->m_aabbMin, pb->m_aabbMax)) {
    cache->addOverlappingPair(pa, pb);
  }
}

bool PhysicsWorld::pairCollides(const Body* a, const Body* b) const {
  return !pairFilter_->excluded.contains(PairFilter::key(static_cast<const btCollisionObject*>(a),
                                                         static_cast<const btCollisionObject*>(b)));
}

int PhysicsWorld::contactPoints(const Body* a, const Body* b) const {
  const btCollisionObject* oa = a;
  const btCollisionObject* ob = b;
  int n = 0;
  // Bullet's dispatcher has no const access to its manifolds; this only reads them.
  btDispatcher* dispatcher = const_cast<btDispatcher*>(world_->getDispatcher());
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* b0 = manifold->getBody0();
    const btCollisionObject* b1 = manifold->getBody1();
    if ((b0 == oa && b1 == ob) || (b0 == ob && b1 == oa)) n += manifold->getNumContacts();
  }
  return n;
}

}  // namespace rm

// Inside the engine only: the Bullet side of PhysicsWorld and of its handles.
//
// A Body is Bullet's rigid body under our name (the world creates only Bodies, so every
// btRigidBody of a world is one), and converts to btRigidBody* for free. A Shape is never
// defined: a Shape* is the address of a btCollisionShape, converted by shapeHandle and
// bulletShape. The Bullet-typed forms of the world's calls are here for the engine's own
// assemblies, which build Bullet's poses and shapes themselves.
#pragma once

#include <btBulletDynamicsCommon.h>

#include "engine/body.hpp"
#include "engine/physics_world.hpp"

namespace rm {

class Body final : public btRigidBody {
 public:
  using btRigidBody::btRigidBody;
};

// The Body of one of a world's collision objects (nullptr: not a rigid body).
inline Body* asBody(btCollisionObject* object) {
  return static_cast<Body*>(btRigidBody::upcast(object));
}
inline const Body* asBody(const btCollisionObject* object) {
  return static_cast<const Body*>(btRigidBody::upcast(object));
}

inline btCollisionShape* bulletShape(Shape* shape) {
  return reinterpret_cast<btCollisionShape*>(shape);
}
inline Shape* shapeHandle(btCollisionShape* shape) {
  return reinterpret_cast<Shape*>(shape);
}

// Inline: the contact loops ask it of both bodies of every manifold, every step (a call
// across files was 2 % of a bend-test step).
inline const BodyInfo& bodyInfo(const btCollisionObject* object) {
  return *static_cast<const BodyInfo*>(object->getUserPointer());
}

btDiscreteDynamicsWorld& bulletWorld(PhysicsWorld& world);
const btDiscreteDynamicsWorld& bulletWorld(const PhysicsWorld& world);

// PhysicsWorld's calls with Bullet's poses (taken as they are, not through a quaternion).
Body* addStatic(PhysicsWorld& world, btCollisionShape* shape, const btTransform& pose,
                const BodyInfo& info);
Body* addKinematic(PhysicsWorld& world, btCollisionShape* shape, const btTransform& pose,
                   const BodyInfo& info);
Body* addDynamic(PhysicsWorld& world, btCollisionShape* shape, double mass,
                 const btVector3& principalInertia, const btTransform& pose, const BodyInfo& info);
void setKinematicPose(Body* body, const btTransform& pose);

}  // namespace rm

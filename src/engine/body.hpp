// The handles of a PhysicsWorld's bodies and shapes, opaque above the engine.
//
// A Body is a rigid body the world owns (PhysicsWorld::addStatic, addKinematic, addDynamic);
// code above the engine holds it, compares it and passes it back to the engine, and reads its
// state through engine/body_state.hpp. A Shape is a collision shape (the world's sphereShape,
// capsuleShape, boxShape, or an engine assembly's own). Both are defined only inside the engine
// (engine/bullet/world.hpp), so no header above it needs Bullet.
#pragma once

namespace rm {

class Body;
class Shape;

}  // namespace rm
